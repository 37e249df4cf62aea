#pragma once
// The heartbeat of one service: its own topic (heli/heartbeat/<service>), QoS "heartbeat"
// (MANUAL_BY_TOPIC liveliness, 0.5 s lease: every write renews it), written at
// dds::kHeartbeatRateHz from the service's own loop, so that a stalled loop also stops the
// heartbeat (docs/fastdds-notes.md §5).
#include <cstdint>
#include <memory>

#include "heartbeat.h"
#include "heartbeatPubSubTypes.h"
#include "heli/dds/codes.hpp"
#include "heli/dds/endpoint.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/topics.hpp"
#include "heli/runtime/loop_stats.hpp"

namespace heli::runtime {

/// The heartbeat topic of a service (dds::kTopicHeartbeat*).
const char* heartbeat_topic(dds::ServiceId id) noexcept;
/// "plant", "sensors", "controller", "supervisor".
const char* to_string(dds::ServiceId id) noexcept;
const char* to_string(dds::ServiceState s) noexcept;

/// The counters a heartbeat reports; the service updates them in its loop.
struct HeartbeatCounters {
  double sim_time_s{0.0};            ///< latest simulation time of the service [s]
  std::uint64_t loop_count{0};       ///< loop iterations since start [-]
  std::uint64_t deadline_missed{0};  ///< deadline-missed events seen [-]
  std::uint64_t rejected_inputs{0};  ///< input samples refused by validation [-]
  std::uint64_t seq_gaps{0};         ///< samples missing from input sequence numbers [-]
};

using HeartbeatWriter = dds::Writer<msg::Heartbeat, msg::HeartbeatPubSubType>;
using HeartbeatReader = dds::Reader<msg::Heartbeat, msg::HeartbeatPubSubType>;

class HeartbeatPublisher {
 public:
  /// Period between heartbeats [ns] (1 / dds::kHeartbeatRateHz).
  static constexpr std::int64_t kPeriodNs = static_cast<std::int64_t>(1e9 / dds::kHeartbeatRateHz);

  /// Creates the writer on heartbeat_topic(id). State starts at kStarting.
  HeartbeatPublisher(dds::Participant& p, dds::ServiceId id);

  void set_state(dds::ServiceState s) noexcept { state_ = s; }
  dds::ServiceState state() const noexcept { return state_; }
  HeartbeatCounters& counters() noexcept { return counters_; }
  const HeartbeatCounters& counters() const noexcept { return counters_; }

  /// Publishes when a period has passed since the last one (or never published). Returns true
  /// if it published. `periods` (optional) fills the period fields.
  bool publish_if_due(std::int64_t now_ns, const LoopStats* periods = nullptr) noexcept;
  /// Publishes now regardless of the schedule (state changes).
  void publish_now(const LoopStats* periods = nullptr) noexcept;
  /// Steady time [ns] at which the next heartbeat is due.
  std::int64_t next_due_ns() const noexcept { return last_ns_ < 0 ? 0 : last_ns_ + kPeriodNs; }
  /// Seconds until the next heartbeat is due (>= 0), for wait-set timeouts.
  double seconds_until_due(std::int64_t now_ns) const noexcept;

  HeartbeatWriter& writer() noexcept { return *writer_; }
  std::uint64_t published() const noexcept { return seq_; }

 private:
  std::unique_ptr<HeartbeatWriter> writer_;
  dds::ServiceId id_;
  dds::ServiceState state_{dds::ServiceState::kStarting};
  HeartbeatCounters counters_{};
  msg::Heartbeat msg_{};
  std::uint64_t seq_{0};
  std::int64_t last_ns_{-1};
};

}  // namespace heli::runtime
