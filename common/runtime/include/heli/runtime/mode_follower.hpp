#pragma once
// The services' side of the run lifecycle: reads the latched ModeCommand topic and keeps the
// newest valid command of this process's run (commands with another run_id are ignored and
// counted; invalid ones are rejected and counted), and watches the supervisor's heartbeat: once
// seen, its loss (liveliness lost on the 0.5 s lease, or silent for kSupervisorSilenceS: the
// steady-clock backstop of docs/fastdds-notes.md §5) stops the service as mode=stop would,
// and the service exits kExitSupervisorLost. No service flies on without its supervisor.
// It also guards the run's single writers (heli/runtime/single_writer.hpp): a second writer on
// the mode topic, the supervisor's heartbeat or a loop topic the service reads stops the service
// (a failsafe: exit kExitFailsafe), naming the writers.
#include <spdlog/logger.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "heli/dds/codes.hpp"
#include "heli/dds/endpoint.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/runtime/heartbeat.hpp"
#include "heli/runtime/single_writer.hpp"
#include "mode_command.h"
#include "mode_commandPubSubTypes.h"

namespace heli::runtime {

using ModeReader = dds::Reader<msg::ModeCommand, msg::ModeCommandPubSubType>;
using ModeWriter = dds::Writer<msg::ModeCommand, msg::ModeCommandPubSubType>;

/// Steady-clock backstop of the supervisor watch [s]: 10 heartbeat periods, as the supervisor's
/// own kHeartbeatSilenceS.
constexpr double kSupervisorSilenceS = 1.0;
/// The heartbeat QoS's liveliness lease [s] (deploy/dds/profiles.xml, profile "heartbeat").
constexpr double kSupervisorLeaseS = 0.5;

class ModeFollower {
 public:
  /// Creates the reader (QoS "latched": a service that joins late still gets the current mode)
  /// and attaches it to `ws`.
  ModeFollower(dds::Participant& p, dds::WaitSet& ws, std::uint32_t run_id);

  /// Adds loop topics the service reads to the single-writer guard (set-up, not the loop).
  void guard_single_writer(const std::vector<SingleWriterTopic>& topics);

  /// Takes every pending command. Returns true when the accepted mode changed.
  bool poll() noexcept;

  /// The lifecycle check each service makes once per loop pass: false on a stop signal of `ws`,
  /// a second writer on a guarded topic, mode=stop or the supervisor lost (each logged as
  /// `who`), else true; polls and logs mode changes. `changed`, if given, says whether the mode
  /// changed in this call.
  bool keep_running(const dds::WaitSet& ws, spdlog::logger& log, const char* who,
                    bool* changed = nullptr) noexcept;

  /// Takes the supervisor's heartbeats; true once it is lost (stays true).
  bool supervisor_lost() noexcept;
  /// Why the supervisor counts as lost ("" while it does not).
  const char* supervisor_lost_reason() const noexcept { return lost_reason_; }
  /// The service's exit code: `rc` when not 0, else kExitFailsafe after a second writer,
  /// kExitSupervisorLost after a loss of the supervisor, else 0.
  int exit_code(int rc) const noexcept;

  dds::Mode mode() const noexcept { return mode_; }
  dds::ClockMode clock() const noexcept { return clock_; }
  /// True once a command with our run id has been accepted.
  bool received() const noexcept { return received_; }
  std::uint64_t other_run() const noexcept { return other_run_; }
  std::uint64_t rejected() const noexcept { return rejected_; }
  ModeReader& reader() noexcept { return *reader_; }

 private:
  std::unique_ptr<ModeReader> reader_;
  std::unique_ptr<HeartbeatReader>
      supervisor_;  // one reader on the topic (docs/fastdds-notes.md §5)
  msg::Heartbeat heartbeat_scratch_{};
  bool supervisor_seen_{false};
  std::int64_t supervisor_last_ns_{0};
  std::uint64_t supervisor_not_alive_{0};  // liveliness losses before the first heartbeat
  const char* lost_reason_{""};
  std::vector<SingleWriterTopic> single_writer_;
  bool second_writer_{false};
  std::uint32_t run_id_;
  msg::ModeCommand scratch_{};
  dds::Mode mode_{dds::Mode::kIdle};
  dds::ClockMode clock_{dds::ClockMode::kLockstep};
  bool received_{false};
  std::uint64_t other_run_{0};
  std::uint64_t rejected_{0};
};

const char* to_string(dds::Mode m) noexcept;

/// Acknowledges mode=arm through the heartbeat: a service in kReady whose follower has accepted
/// arm of its run moves `hb` to kArmed and publishes at once (no-op in any other case). Called
/// after every keep_running() before the run. The supervisor sends mode=run only once every
/// service reports armed: discovery matches a writer and a reader one side at a time, and a
/// run command written while the writer knew the reader but not yet the other way round was
/// held back seconds (until a reliable repair); an armed service has provably received a
/// command of that writer, so its run command arrives at once.
/// `inputs_matched`: every loop topic the service reads has matched its writer. An armed service
/// that could not hear its inputs would hold a lockstep run at step 0 forever; this way the
/// supervisor's arm wait names it (exit 2) instead.
void acknowledge_arm(const ModeFollower& mode, HeartbeatPublisher& hb,
                     bool inputs_matched) noexcept;

}  // namespace heli::runtime
