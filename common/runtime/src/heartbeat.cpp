#include "heli/runtime/heartbeat.hpp"

#include <algorithm>

#include "heli/dds/conversions.hpp"
#include "heli/dds/topics.hpp"
#include "heli/util/enum_names.hpp"

namespace heli::runtime {

const char* heartbeat_topic(dds::ServiceId id) noexcept {
  switch (id) {
    case dds::ServiceId::kPlant:
      return dds::kTopicHeartbeatPlant;
    case dds::ServiceId::kSensors:
      return dds::kTopicHeartbeatSensors;
    case dds::ServiceId::kController:
      return dds::kTopicHeartbeatController;
    case dds::ServiceId::kSupervisor:
      return dds::kTopicHeartbeatSupervisor;
  }
  return dds::kTopicHeartbeatSupervisor;
}

constexpr auto kServiceIdNames =
    util::enum_names<dds::ServiceId>("plant", "sensors", "controller", "supervisor");
// A wire code added to heli/dds/codes.hpp without a name here fails to compile.
static_assert(sizeof(kServiceIdNames.names) / sizeof(kServiceIdNames.names[0]) ==
              dds::kServiceIdMax + 1U);

const char* to_string(dds::ServiceId id) noexcept {
  return util::name_of(kServiceIdNames, id);
}

constexpr auto kServiceStateNames = util::enum_names<dds::ServiceState>(
    "starting", "ready", "running", "holding", "stopping", "armed");
// A wire code added to heli/dds/codes.hpp without a name here fails to compile.
static_assert(sizeof(kServiceStateNames.names) / sizeof(kServiceStateNames.names[0]) ==
              dds::kServiceStateMax + 1U);

const char* to_string(dds::ServiceState s) noexcept {
  return util::name_of(kServiceStateNames, s);
}

HeartbeatPublisher::HeartbeatPublisher(dds::Participant& p, dds::ServiceId id)
    : writer_(std::make_unique<HeartbeatWriter>(p, heartbeat_topic(id), dds::kQosHeartbeat)),
      id_(id) {}

bool HeartbeatPublisher::publish_if_due(std::int64_t now_ns, const LoopStats* periods) noexcept {
  if (last_ns_ >= 0 && now_ns - last_ns_ < kPeriodNs) return false;
  publish_now(periods);
  return true;
}

void HeartbeatPublisher::publish_now(const LoopStats* periods) noexcept {
  msg_.sim_time_s(counters_.sim_time_s);
  msg_.service(static_cast<std::uint8_t>(id_));
  msg_.state(static_cast<std::uint8_t>(state_));
  msg_.loop_count(counters_.loop_count);
  msg_.deadline_missed(counters_.deadline_missed);
  msg_.rejected_inputs(counters_.rejected_inputs);
  msg_.seq_gaps(counters_.seq_gaps);
  if (periods != nullptr) {
    const PeriodSummary s = periods->summary();
    msg_.period_p50_us(s.p50_us);
    msg_.period_p99_us(s.p99_us);
    msg_.period_max_us(s.max_us);
  }
  dds::stamp(msg_, ++seq_);
  last_ns_ = msg_.stamp_ns();
  writer_->write(msg_);
}

double HeartbeatPublisher::seconds_until_due(std::int64_t now_ns) const noexcept {
  if (last_ns_ < 0) return 0.0;
  return static_cast<double>(std::max<std::int64_t>(0, last_ns_ + kPeriodNs - now_ns)) * 1e-9;
}

}  // namespace heli::runtime
