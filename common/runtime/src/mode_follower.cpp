#include "heli/runtime/mode_follower.hpp"

#include "heli/dds/conversions.hpp"
#include "heli/dds/topics.hpp"
#include "heli/runtime/options.hpp"
#include "heli/util/enum_names.hpp"

namespace heli::runtime {

constexpr auto kModeNames = util::enum_names<dds::Mode>("idle", "arm", "run", "hold", "stop");
// A wire code added to heli/dds/codes.hpp without a name here fails to compile.
static_assert(sizeof(kModeNames.names) / sizeof(kModeNames.names[0]) == dds::kModeMax + 1U);

const char* to_string(dds::Mode m) noexcept {
  return util::name_of(kModeNames, m);
}

void acknowledge_arm(const ModeFollower& mode, HeartbeatPublisher& hb,
                     bool inputs_matched) noexcept {
  if (inputs_matched && hb.state() == dds::ServiceState::kReady && mode.received() &&
      mode.mode() == dds::Mode::kArm) {
    hb.set_state(dds::ServiceState::kArmed);
    hb.publish_now();
  }
}

ModeFollower::ModeFollower(dds::Participant& p, dds::WaitSet& ws, std::uint32_t run_id)
    : reader_(std::make_unique<ModeReader>(p, dds::kTopicModeCommand, dds::kQosLatched)),
      supervisor_(std::make_unique<HeartbeatReader>(p, heartbeat_topic(dds::ServiceId::kSupervisor),
                                                    dds::kQosHeartbeat)),
      run_id_(run_id) {
  // Not attached to the wait-set: each service's loop wakes at least every heartbeat period
  // (0.1 s) and polls the watch then, far inside the 0.5 s lease.
  ws.attach(*reader_);
  single_writer_ = {{dds::kTopicModeCommand, &reader_->counters()},
                    {heartbeat_topic(dds::ServiceId::kSupervisor), &supervisor_->counters()}};
}

void ModeFollower::guard_single_writer(const std::vector<SingleWriterTopic>& topics) {
  single_writer_.insert(single_writer_.end(), topics.begin(), topics.end());
}

bool ModeFollower::supervisor_lost() noexcept {
  if (*lost_reason_ != '\0') return true;
  const std::int64_t now_ns = dds::steady_now_ns();
  while (supervisor_->take_next(heartbeat_scratch_)) {
    if (!dds::validate(heartbeat_scratch_).ok() ||
        heartbeat_scratch_.service() != static_cast<std::uint8_t>(dds::ServiceId::kSupervisor)) {
      continue;
    }
    if (!supervisor_seen_) supervisor_not_alive_ = supervisor_->liveliness_not_alive();
    supervisor_seen_ = true;
    supervisor_last_ns_ = now_ns;
  }
  // Armed by the first heartbeat: the services start before the supervisor.
  if (!supervisor_seen_) return false;
  const double silent_s = static_cast<double>(now_ns - supervisor_last_ns_) * 1e-9;
  // A liveliness loss counts once no heartbeat came for a lease either: on a starved 2-core
  // machine a lockstep run once saw the lease lapse although heartbeats still arrived, and a
  // real loss meets both within the same 0.5 s.
  if (supervisor_->liveliness_not_alive() > supervisor_not_alive_ && silent_s > kSupervisorLeaseS) {
    lost_reason_ = "supervisor heartbeat liveliness lost (0.5 s lease)";
  } else if (silent_s > kSupervisorSilenceS) {
    lost_reason_ = "no supervisor heartbeat for 1 s";
  }
  return *lost_reason_ != '\0';
}

int ModeFollower::exit_code(int rc) const noexcept {
  if (rc != kExitOk) return rc;
  if (second_writer_) return kExitFailsafe;
  return *lost_reason_ != '\0' ? kExitSupervisorLost : kExitOk;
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
  // Before the mode: the supervisor, which sees some of the same writers, may already have sent
  // stop, and this process's own finding is what its log must say.
  if (second_writer_) return false;
  if (has_second_writer(single_writer_)) {
    second_writer_ = true;
    try {
      log.error("{}: FAILSAFE second writer in run {}: {}: stopping (exit {})", who, run_id_,
                describe_second_writers(single_writer_), kExitFailsafe);
    } catch (...) {  // the description allocates; the stop must not depend on it
      log.error("{}: FAILSAFE second writer in run {}: stopping (exit {})", who, run_id_,
                kExitFailsafe);
    }
    return false;
  }
  // The mode before the watch: a stop the supervisor sent is the reason to stop, even if its
  // heartbeat seems lost since (this process frozen and resumed finds both at once).
  if (poll()) {
    if (changed != nullptr) *changed = true;
    log.info("{}: mode {} (clock {})", who, to_string(mode_), to_string(clock_));
    if (mode_ == dds::Mode::kStop) return false;
  }
  if (supervisor_lost()) {
    log.error("{}: FAILSAFE {}: stopping on our own (exit {})", who, lost_reason_,
              kExitSupervisorLost);
    return false;
  }
  return true;
}

}  // namespace heli::runtime
