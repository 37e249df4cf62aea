#pragma once
// The supervisor of one distributed run (see supervisor_app.hpp for what it does): its parts,
// each a unit of its own (LoopEndpoints, HealthWatch, Recorder, run_report), and the lifecycle
// that ties them together.
#include <spdlog/logger.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "health_watch.hpp"
#include "heartbeat_log.hpp"
#include "heli/dds/codes.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/probe/loop_probe.hpp"
#include "heli/report/stream.hpp"
#include "heli/run/reference_stage.hpp"
#include "heli/run/run_inputs.hpp"
#include "heli/run/timing.hpp"
#include "heli/runtime/mode_follower.hpp"
#include "heli/runtime/service_loop.hpp"
#include "heli/sim/summary.hpp"
#include "loop_endpoints.hpp"
#include "recorder.hpp"
#include "run_statusPubSubTypes.h"
#include "supervisor_app.hpp"

namespace heli::supervisor {

using Clock = std::chrono::steady_clock;
using RunStatusWriter = dds::Writer<msg::RunStatus, msg::RunStatusPubSubType>;

/// Wait-set slice while waiting for data [s]: bounds the reaction time of the heartbeat watch.
constexpr double kWaitSliceS = 0.01;
/// After the end marker PlantState(total_steps), samples of the last step may still be on the
/// way (realtime: the plant does not wait for them) [s].
constexpr double kEndLingerS = 0.1;
/// After the plant's heartbeat says stopping, how long its last PlantState may take [s]
/// (lockstep re-sends it every 50 ms).
constexpr double kPlantStopGraceS = 0.5;
/// How long the stop command may take to be acknowledged by the services [s]. A healthy
/// service acknowledges within a writer heartbeat (0.1 s); a dead one never does, and the whole
/// wait then delays the results: 1 s keeps every process of a run with a killed service gone
/// within 2 s of the kill (measured 1.7 s: failsafe at ~0.5 s, this wait, the summary).
constexpr double kStopAckS = 1.0;
/// How long after a failsafe the heartbeats are still watched before the report [s]: one 0.5 s
/// heartbeat lease and a margin. A killed service stalls the others' writes to its data-sharing
/// readers, so a live service's heartbeat can lapse first; within one lease the dead one's lapses
/// too, and the report names both rather than only the first seen.
constexpr double kFailsafeSurveyS = 0.6;
/// Rows that can wait for the writer thread [-]: 8 s at 1 kHz, 1.6 s of a 5 000 steps/s lockstep
/// run, against the writer's kFlushPeriodS (3.4 MB, preallocated).
constexpr std::size_t kRowRing = 8192;
/// Heartbeats that can wait for the writer thread [-] (4 services at 10 Hz: minutes).
constexpr std::size_t kHeartbeatRing = 4096;

/// The output folder cannot take the recording (exit 4, not 1).
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The recorder's rows to the writer thread's ring; a full ring (the disk does not keep up) is
/// an output failure like a write error.
struct RingRows : sim::RowSink {
  report::TimeseriesSink* sink{nullptr};
  bool overflow{false};
  void take(const sim::Row& r) noexcept override {
    if (!sink->push(r)) overflow = true;
  }
};

class Supervisor {
 public:
  explicit Supervisor(const SupervisorOptions& o) : o_(o) {}
  int run();
  /// After a lost Fast DDS thread (dds/thread_fault.hpp): says so in the log and ends the
  /// process with `rc` (results are written by then) without deleting any DDS entity.
  [[noreturn]] void exit_after_thread_fault(int rc);

 private:
  void setup();
  void heartbeat_tick();
  void publish_mode(dds::Mode m);
  void publish_status(dds::RunState s, dds::Failsafe f);
  bool wait_for_services();
  bool serve_until(const std::function<bool()>& done, double timeout_s);
  bool wait_for_matches();
  bool wait_for_armed();
  /// The run loop; returns the exit code the run deserves so far.
  void run_loop();
  void drain_loop_topics();
  void on_plant_state(const msg::PlantState& m);
  std::optional<std::string> watch_failure();
  /// True once the recording cannot be written (write error, or the ring overflowed).
  bool output_failed();
  void stop_services();
  /// After a failsafe: watches the heartbeats until kFailsafeSurveyS after it and adds to the
  /// reason every service whose liveliness was lost meanwhile.
  void survey_lost_services();
  int write_outputs();

  SupervisorOptions o_;
  std::shared_ptr<spdlog::logger> log_;
  run::RunInputs inputs_;
  run::ReferenceStage references_;
  run::RunTiming timing_;

  std::unique_ptr<dds::WaitSet> ws_;
  std::unique_ptr<dds::StopSignals> signals_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<runtime::ServiceCore> service_;  // heartbeat, loop periods, the wait
  std::unique_ptr<runtime::ModeWriter> mode_writer_;
  std::unique_ptr<RunStatusWriter> status_writer_;
  std::unique_ptr<LoopEndpoints> loop_;
  std::unique_ptr<HealthWatch> health_;
  std::unique_ptr<Recorder> recorder_;
  std::unique_ptr<HeartbeatLog> heartbeat_log_;
  std::unique_ptr<report::TimeseriesSink> timeseries_;
  RingRows ring_rows_;
  report::StreamWriter writer_;
  /// Why the recording could not be written while flying ("" while it can).
  std::string output_error_;

  msg::AttitudeReference reference_msg_{};
  std::optional<std::uint64_t> last_reference_step_;
  std::uint64_t mode_seq_{0}, status_seq_{0}, reference_seq_{0};

  // Outcome.
  sim::RunStatus status_{sim::RunStatus::kRunning};
  std::string divergence_reason_;
  double divergence_time_s_{0.0};
  std::uint64_t end_step_{0};
  bool finished_{false};
  bool failsafe_{false};
  bool interrupted_{false};
  std::string failsafe_reason_;
  Clock::time_point failsafe_at_{};
  Clock::time_point run_start_{};
  std::optional<Clock::time_point> plant_stopping_seen_;
  double wall_time_s_{0.0};
  probe::LoopProbe probe_{"supervisor"};
  probe::Channel* plant_hop_{nullptr};  // plant_to_supervisor [ns]
};

}  // namespace heli::supervisor
