#include "heli/runtime/service_loop.hpp"

#include <algorithm>
#include <utility>

#include "heli/dds/conversions.hpp"

namespace heli::runtime {
namespace {
constexpr double kMinWaitS = 1e-4;  // WaitSet::wait needs a timeout > 0 [s]
}  // namespace

ServiceCore::ServiceCore(dds::Participant& p, dds::WaitSet& ws, const ServiceOptions& o,
                         dds::ServiceId id, const char* name, std::shared_ptr<spdlog::logger> log)
    : ws_(ws), opts_(o), name_(name), log_(std::move(log)), heartbeat_(p, id) {}

ServiceLoop::ServiceLoop(dds::Participant& p, dds::WaitSet& ws, const ServiceOptions& o,
                         dds::ServiceId id, const char* name, std::shared_ptr<spdlog::logger> log)
    : ServiceCore(p, ws, o, id, name, std::move(log)), mode_(p, ws, o.run_id) {}

void ServiceLoop::announce_ready() noexcept {
  heartbeat_.set_state(dds::ServiceState::kReady);
  heartbeat_.publish_now();
  log_->info("{}: ready on domain {} ({}), waiting for mode=run of run {}", name_, opts_.domain_id,
             opts_.profile, opts_.run_id);
}

dds::WaitResult ServiceCore::wait(double max_wait_s) noexcept {
  const double until_heartbeat_s = heartbeat_.seconds_until_due(dds::steady_now_ns());
  return ws_.wait(std::max(kMinWaitS, std::min(max_wait_s, until_heartbeat_s)));
}

bool ServiceLoop::keep_running(bool inputs_matched, bool* changed) noexcept {
  if (!mode_.keep_running(ws_, *log_, name_, changed)) return false;
  acknowledge_arm(mode_, heartbeat_, inputs_matched);
  return true;
}

void ServiceCore::set_state(dds::ServiceState s) noexcept {
  heartbeat_.set_state(s);
  heartbeat_.publish_now(&periods_);
}

void ServiceCore::heartbeat(std::uint64_t rejected_inputs, std::uint64_t deadline_missed) noexcept {
  heartbeat_.counters().rejected_inputs = rejected_inputs;
  heartbeat_.counters().deadline_missed = deadline_missed;
  heartbeat_.publish_if_due(dds::steady_now_ns(), &periods_);
}

PeriodSummary ServiceCore::stopping() noexcept {
  set_state(dds::ServiceState::kStopping);
  return periods_.summary();
}

}  // namespace heli::runtime
