#include "heli/runtime/mode_follower.hpp"

#include "heli/dds/conversions.hpp"
#include "heli/dds/topics.hpp"
#include "heli/runtime/options.hpp"

namespace heli::runtime {

const char* to_string(dds::Mode m) noexcept {
  switch (m) {
    case dds::Mode::kIdle:
      return "idle";
    case dds::Mode::kArm:
      return "arm";
    case dds::Mode::kRun:
      return "run";
    case dds::Mode::kHold:
      return "hold";
    case dds::Mode::kStop:
      return "stop";
  }
  return "?";
}

void acknowledge_arm(const ModeFollower& mode, HeartbeatPublisher& hb) noexcept {
  if (hb.state() == dds::ServiceState::kReady && mode.received() &&
      mode.mode() == dds::Mode::kArm) {
    hb.set_state(dds::ServiceState::kArmed);
    hb.publish_now();
  }
}

ModeFollower::ModeFollower(dds::Participant& p, dds::WaitSet& ws, std::uint32_t run_id)
    : reader_(std::make_unique<ModeReader>(p, dds::kTopicModeCommand, dds::kQosLatched)),
      run_id_(run_id) {
  ws.attach(*reader_);
}

bool ModeFollower::poll() noexcept {
  bool changed = false;
  while (reader_->take_next(scratch_)) {
    if (!dds::validate(scratch_).ok()) {
      ++rejected_;
      continue;
    }
    if (scratch_.run_id() != run_id_) {
      ++other_run_;
      continue;
    }
    const auto mode = static_cast<dds::Mode>(scratch_.mode());
    const auto clock = static_cast<dds::ClockMode>(scratch_.clock());
    if (!received_ || mode != mode_ || clock != clock_) changed = true;
    mode_ = mode;
    clock_ = clock;
    received_ = true;
  }
  return changed;
}

bool ModeFollower::keep_running(const dds::WaitSet& ws, spdlog::logger& log, const char* who,
                                bool* changed) noexcept {
  if (changed != nullptr) *changed = false;
  if (ws.stop_requested()) {
    log.info("{}: stop signal received", who);
    return false;
  }
  if (!poll()) return true;
  if (changed != nullptr) *changed = true;
  log.info("{}: mode {} (clock {})", who, to_string(mode_), to_string(clock_));
  return mode_ != dds::Mode::kStop;
}

}  // namespace heli::runtime
