#pragma once
// The skeleton every service shares, written once: ServiceCore (heartbeat, loop periods, the
// wait) for all five processes, and ServiceLoop, the core with the mode follower, for the four
// that follow the supervisor through the lifecycle
//   ready -> (wait, keep_running, heartbeat)* -> [armed -> running ->] stopping -> exit code.
// The service adds only its own topics and step. Every call after construction is noexcept
// and allocates nothing, so the loop's rules hold for it.
#include <spdlog/logger.h>

#include <limits>
#include <memory>

#include "heli/dds/codes.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/runtime/heartbeat.hpp"
#include "heli/runtime/loop_stats.hpp"
#include "heli/runtime/mode_follower.hpp"
#include "heli/runtime/options.hpp"

namespace heli::runtime {

/// What every service process has, the supervisor included: its heartbeat (state and counters,
/// on its own schedule), its loop periods, and a wait that never sleeps past the next heartbeat.
class ServiceCore {
 public:
  /// `name` prefixes the service's log lines ("plant", "sensors", ...; a static string).
  ServiceCore(dds::Participant& p, dds::WaitSet& ws, const ServiceOptions& o, dds::ServiceId id,
              const char* name, std::shared_ptr<spdlog::logger> log);

  /// Waits on the wait-set until data, a stop signal, `max_wait_s` [s] or the next heartbeat,
  /// whichever comes first.
  dds::WaitResult wait(double max_wait_s = std::numeric_limits<double>::infinity()) noexcept;
  /// Heartbeat state `s`, published now with the loop periods.
  void set_state(dds::ServiceState s) noexcept;
  /// The heartbeat on its own schedule, with the service's counters.
  void heartbeat(std::uint64_t rejected_inputs, std::uint64_t deadline_missed) noexcept;
  /// Heartbeat state stopping, published now; the loop periods for the service's last log line.
  PeriodSummary stopping() noexcept;

  HeartbeatPublisher& heartbeat() noexcept { return heartbeat_; }
  HeartbeatCounters& counters() noexcept { return heartbeat_.counters(); }
  LoopStats& periods() noexcept { return periods_; }
  dds::WaitSet& wait_set() noexcept { return ws_; }
  const ServiceOptions& options() const noexcept { return opts_; }
  spdlog::logger& log() noexcept { return *log_; }

 protected:
  dds::WaitSet& ws_;
  ServiceOptions opts_;
  const char* name_;
  std::shared_ptr<spdlog::logger> log_;
  HeartbeatPublisher heartbeat_;
  LoopStats periods_;
};

/// A service that follows the supervisor (plant, sensors, controller, a bridge): the core plus
/// its mode follower, with the supervisor watch and the single-writer guard.
class ServiceLoop : public ServiceCore {
 public:
  ServiceLoop(dds::Participant& p, dds::WaitSet& ws, const ServiceOptions& o, dds::ServiceId id,
              const char* name, std::shared_ptr<spdlog::logger> log);

  /// Heartbeat state ready, published now, and the log line that says where it waits.
  void announce_ready() noexcept;
  /// The lifecycle check after each wake-up: false when the service is to stop (stop signal,
  /// second writer, mode=stop, supervisor lost: ModeFollower::keep_running); acknowledges
  /// mode=arm once `inputs_matched` (the service's input readers have their writers).
  /// `changed`, if given, says whether the mode changed in this call.
  bool keep_running(bool inputs_matched, bool* changed = nullptr) noexcept;
  /// True once mode=run of this run has been received.
  bool run_commanded() const noexcept {
    return mode_.received() && mode_.mode() == dds::Mode::kRun;
  }
  /// The process exit code after the service's own result `rc` (ModeFollower::exit_code).
  int exit_code(int rc) const noexcept { return mode_.exit_code(rc); }

  ModeFollower& mode() noexcept { return mode_; }
  const ModeFollower& mode() const noexcept { return mode_; }

 private:
  ModeFollower mode_;
};

}  // namespace heli::runtime
