#include "supervisor_app.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "actuator_commandPubSubTypes.h"
#include "attitude_referencePubSubTypes.h"
#include "controller_telemetryPubSubTypes.h"
#include "heartbeat_log.hpp"
#include "heli/config/run_yaml.hpp"
#include "heli/dds/codes.hpp"
#include "heli/dds/conversions.hpp"
#include "heli/dds/endpoint.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/thread_fault.hpp"
#include "heli/dds/topics.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/report/out_dir.hpp"
#include "heli/report/report.hpp"
#include "heli/report/stream.hpp"
#include "heli/run/reference_stage.hpp"
#include "heli/run/timing.hpp"
#include "heli/runtime/heartbeat.hpp"
#include "heli/runtime/logging.hpp"
#include "heli/runtime/mode_follower.hpp"
#include "heli/runtime/pacer.hpp"
#include "heli/runtime/service_main.hpp"
#include "heli/runtime/single_writer.hpp"
#include "heli/runtime/stats.hpp"
#include "heli/sim/summary.hpp"
#include "plant_statePubSubTypes.h"
#include "recorder.hpp"
#include "run_statusPubSubTypes.h"
#include "sensor_samplePubSubTypes.h"

namespace heli::supervisor {
namespace {

/// DDS-Security certificate name of the supervisor (deploy/security/make_pki.sh).
constexpr const char* kIdentity = "supervisor";

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

using PlantReader = dds::Reader<msg::PlantState, msg::PlantStatePubSubType>;
using SensorReader = dds::Reader<msg::SensorSample, msg::SensorSamplePubSubType>;
using CommandReader = dds::Reader<msg::ActuatorCommand, msg::ActuatorCommandPubSubType>;
using TelemetryReader = dds::Reader<msg::ControllerTelemetry, msg::ControllerTelemetryPubSubType>;
using ReferenceWriter = dds::Writer<msg::AttitudeReference, msg::AttitudeReferencePubSubType>;
using RunStatusWriter = dds::Writer<msg::RunStatus, msg::RunStatusPubSubType>;

/// The supervisor's reader QoS for the loop topics, defined in the profiles file only
/// (deploy/dds/profiles.xml says why: best effort with a history of 64 and data-sharing).
constexpr const char* kQosRecord = "heli_supervisor_record";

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
/// Rows that can wait for the writer thread [-]: 8 s at 1 kHz, 1.6 s of a 5 000 steps/s lockstep
/// run, against the writer's kFlushPeriodS (3.4 MB, preallocated).
constexpr std::size_t kRowRing = 8192;
/// Heartbeats that can wait for the writer thread [-] (4 services at 10 Hz: minutes).
constexpr std::size_t kHeartbeatRing = 4096;
/// Shortest gap between two deadline-missed log lines of one topic [s]: a stalled 1 kHz stream
/// misses its 5 ms deadline 200 times a second, one line each would drown the log.
constexpr double kDeadlineLogIntervalS = 1.0;

/// The loop topics whose readers request a deadline (see setup()): telemetry is written in
/// the command's step and carries none.
constexpr bool deadline_monitored(LoopTopic t) {
  return t != LoopTopic::kControllerTelemetry;
}

constexpr std::array<dds::ServiceId, 3> kWatched{dds::ServiceId::kPlant, dds::ServiceId::kSensors,
                                                 dds::ServiceId::kController};

/// Why the wait-set was stopped: SIGINT/SIGTERM, or a Fast DDS thread lost to a dead peer
/// (dds/thread_fault.hpp), which stops the process the same way.
std::string stop_cause() {
  if (!dds::thread_fault()) return "stop signal received";
  return std::string("a Fast DDS thread was lost (") + dds::thread_fault_what() +
         "): a peer process died holding a shared-memory lock";
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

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

struct Watch {
  dds::ServiceId id{};
  std::unique_ptr<runtime::HeartbeatReader> reader;
  bool seen{false};
  Clock::time_point last{};
  msg::Heartbeat last_msg{};
  std::uint64_t rejected{0};
  // Liveliness changes as poll_heartbeats() last saw (and logged) them: the failsafe acts on
  // these, so that every liveliness stop is preceded by its log line.
  std::uint64_t alive_seen{0};
  std::uint64_t not_alive_seen{0};
  std::uint64_t not_alive_baseline{0};  ///< not_alive_seen at run start
  std::uint64_t not_alive_at_end{0};    ///< not_alive_seen at run end
};

/// The requested-deadline-missed total of one loop topic's reader, as last logged.
struct DeadlineLog {
  DeadlineLog() = default;
  DeadlineLog(LoopTopic t, const char* name, const dds::ReaderCounters& c)
      : topic(t), dds_topic(name), counters(&c) {}
  LoopTopic topic{};
  const char* dds_topic{""};
  const dds::ReaderCounters* counters{nullptr};
  std::uint64_t logged{0};
  std::optional<Clock::time_point> logged_at;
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
  void poll_heartbeats();
  void log_liveliness(Watch& w);
  /// Logs the loop topics whose deadline-missed total grew; `flush` ignores the rate limit.
  void log_deadline_misses(bool flush);
  void heartbeat_tick();
  void publish_mode(dds::Mode m);
  void publish_status(dds::RunState s, dds::Failsafe f);
  bool wait_for_services();
  bool serve_until(const std::function<bool()>& done, double timeout_s);
  /// "topic: N writers (GUIDs)" for every loop topic with more than its one writer (a stale
  /// process of this run id, or an intruder), "" when there is none.
  std::string second_writers() const;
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
  int write_outputs();
  nlohmann::json timing_json() const;

  SupervisorOptions o_;
  std::shared_ptr<spdlog::logger> log_;
  run::RunInputs inputs_;
  run::ReferenceStage references_;
  run::RunTiming timing_;

  std::unique_ptr<dds::WaitSet> ws_;
  std::unique_ptr<dds::StopSignals> signals_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<runtime::HeartbeatPublisher> heartbeat_;
  std::unique_ptr<runtime::ModeWriter> mode_writer_;
  std::unique_ptr<RunStatusWriter> status_writer_;
  std::unique_ptr<ReferenceWriter> reference_writer_;
  std::unique_ptr<PlantReader> plant_reader_;
  std::unique_ptr<SensorReader> sensor_reader_;
  std::unique_ptr<CommandReader> command_reader_;
  std::unique_ptr<TelemetryReader> telemetry_reader_;
  std::vector<runtime::SingleWriterTopic> single_writer_;  // the loop topics recorded
  std::array<Watch, 3> watches_{};
  // plant state, sensor samples, commands: the loop topics with a deadline (see setup())
  std::array<DeadlineLog, 3> deadline_logs_{};
  std::unique_ptr<Recorder> recorder_;
  std::unique_ptr<HeartbeatLog> heartbeat_log_;
  std::unique_ptr<report::TimeseriesSink> timeseries_;
  RingRows ring_rows_;
  report::StreamWriter writer_;
  /// Why the recording could not be written while flying ("" while it can).
  std::string output_error_;

  msg::PlantState plant_msg_{};
  msg::SensorSample sensor_msg_{};
  msg::ActuatorCommand command_msg_{};
  msg::ControllerTelemetry telemetry_msg_{};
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
  Clock::time_point run_start_{};
  std::optional<Clock::time_point> plant_stopping_seen_;
  double wall_time_s_{0.0};
  bool deadlines_frozen_{false};  // the run's last step was recorded: counts are final
  probe::LoopProbe probe_{"supervisor"};
  probe::Channel* plant_hop_{nullptr};  // plant_to_supervisor [ns]
};

void Supervisor::setup() {
  const std::filesystem::path out(o_.common.out_dir);
  log_ = runtime::make_logger("heli-supervisor", o_.common.log_level,
                              (out / "supervisor.log").string());
  inputs_ = runtime::load_inputs(o_.common);
  const scenario::Scenario& sc = inputs_.scenario;
  timing_ = run::make_timing(sc);
  references_.configure(inputs_, timing_);
  // The recording is streamed to OUT while the run flies: the files exist before anything
  // flies (a folder that cannot take them stops the run before it starts, exit 4).
  try {
    timeseries_ = std::make_unique<report::TimeseriesSink>(out.string(), kRowRing);
    heartbeat_log_ =
        std::make_unique<HeartbeatLog>((out / "heartbeats.csv").string(), kHeartbeatRing);
  } catch (const std::exception& e) {
    throw OutputError(e.what());
  }
  ring_rows_.sink = timeseries_.get();
  writer_.add(*timeseries_);
  writer_.add(*heartbeat_log_);
  recorder_ = std::make_unique<Recorder>(timing_, ring_rows_);
  plant_hop_ = &probe_.add_channel("plant_to_supervisor",
                                   "PlantState stamp_ns -> taken by the supervisor [ns]",
                                   runtime::channel_capacity(timing_.total_steps));
  log_->info("scenario '{}' ({}): {:.1f} s = {} plant steps at {:.0f} Hz, clock {}, run id {}",
             sc.name, o_.common.scenario_file, sc.duration_s, timing_.total_steps, sc.plant_rate_hz,
             runtime::to_string(o_.common.clock), o_.common.run_id);
  log_->info("controller preset '{}' ({}{})", inputs_.controller.preset_name(),
             inputs_.scenario.controller_file, o_.common.preset.empty() ? "" : ", from --preset");

  if (!runtime::set_timer_slack()) log_->warn("timer slack not lowered (prctl refused)");
  runtime::set_rt_priority(o_.common.rt_priority);  // throws naming --rt-priority
  ws_ = std::make_unique<dds::WaitSet>();
  signals_ = std::make_unique<dds::StopSignals>(*ws_);  // before the participant (wait_set.hpp)
  // After StopSignals: the writer thread inherits the blocked SIGINT/SIGTERM (a stop signal
  // delivered to it would otherwise end the process unhandled).
  writer_.start();
  dds::ParticipantOptions popts = runtime::participant_options(o_.common);
  if (popts.security.identity.empty()) popts.security.identity = kIdentity;
  popts.on_refused = [log = log_](const std::string& guid) {
    log->warn("DDS-Security refused participant {} (failed authentication or access control)",
              guid);
  };
  if (o_.common.security_level == dds::SecurityLevel::kOff) {
    log_->warn("{}", runtime::security_off_warning());
  }
  participant_ = std::make_unique<dds::Participant>(popts);
  log_->info(
      "DDS participant: domain {}, profile '{}' ({}), partition {}, DDS-Security {} "
      "(identity '{}', {})",
      participant_->domain_id(), participant_->profile(), o_.common.profiles_file, popts.partition,
      dds::to_string(participant_->security_level()), popts.security.identity, popts.security.dir);
  if (!dds::reader_profile_exists(kQosRecord)) {
    throw std::invalid_argument(o_.common.profiles_file + ": data_reader profile '" + kQosRecord +
                                "': missing, accepted: a profiles file that defines it (as "
                                "deploy/dds/profiles.xml and make_lan_profiles.sh's output do)");
  }
  heartbeat_ =
      std::make_unique<runtime::HeartbeatPublisher>(*participant_, dds::ServiceId::kSupervisor);
  mode_writer_ = std::make_unique<runtime::ModeWriter>(*participant_, dds::kTopicModeCommand,
                                                       dds::kQosLatched);
  status_writer_ =
      std::make_unique<RunStatusWriter>(*participant_, dds::kTopicRunStatus, dds::kQosLatched);
  // Deadline QoS on the three topics that time the loop (plant state, sensor samples, commands)
  // only: in 2.9 every sample of a deadline-monitored endpoint wakes the participant's event
  // thread twice (timer cancel + restart, ~2 % of a core per 1 kHz endpoint). The reference is
  // this process's own output, and telemetry is written in the command's step.
  reference_writer_ = std::make_unique<ReferenceWriter>(*participant_, dds::kTopicAttitudeReference,
                                                        o_.common.loop_qos);
  // Reader deadlines only in realtime: lockstep is not paced, its gaps are not misses.
  const bool rt = o_.common.clock == dds::ClockMode::kRealtime;
  auto dl = [rt](double rate) {
    return rt ? std::optional<double>(dds::deadline_for_rate(rate)) : std::nullopt;
  };
  plant_reader_ = std::make_unique<PlantReader>(*participant_, dds::kTopicPlantState, kQosRecord,
                                                dl(sc.plant_rate_hz));
  sensor_reader_ = std::make_unique<SensorReader>(*participant_, dds::kTopicSensorSample,
                                                  kQosRecord, dl(sc.plant_rate_hz));
  command_reader_ = std::make_unique<CommandReader>(*participant_, dds::kTopicActuatorCommand,
                                                    kQosRecord, dl(sc.controller_rate_hz));
  telemetry_reader_ =
      std::make_unique<TelemetryReader>(*participant_, dds::kTopicControllerTelemetry, kQosRecord);
  single_writer_ = {{dds::kTopicPlantState, &plant_reader_->counters()},
                    {dds::kTopicSensorSample, &sensor_reader_->counters()},
                    {dds::kTopicActuatorCommand, &command_reader_->counters()},
                    {dds::kTopicControllerTelemetry, &telemetry_reader_->counters()}};
  // Only the plant state wakes the loop (it publishes the next reference); the other three
  // are drained at each wake-up from their kRecordDepth-deep histories, which saves three
  // thread wake-ups per step at 1 kHz.
  ws_->attach(*plant_reader_);
  deadline_logs_ = {
      DeadlineLog(LoopTopic::kPlantState, dds::kTopicPlantState, plant_reader_->counters()),
      DeadlineLog(LoopTopic::kSensorSample, dds::kTopicSensorSample, sensor_reader_->counters()),
      DeadlineLog(LoopTopic::kActuatorCommand, dds::kTopicActuatorCommand,
                  command_reader_->counters())};
  for (std::size_t i = 0; i < kWatched.size(); ++i) {
    watches_[i].id = kWatched[i];
    // One reader per heartbeat topic (notes/fastdds-2.9.md, pitfall 5).
    watches_[i].reader = std::make_unique<runtime::HeartbeatReader>(
        *participant_, runtime::heartbeat_topic(kWatched[i]), dds::kQosHeartbeat);
    ws_->attach(*watches_[i].reader);
  }
  heartbeat_->set_state(dds::ServiceState::kReady);
  heartbeat_->publish_now();
}

void Supervisor::log_liveliness(Watch& w) {
  const std::uint64_t alive = w.reader->liveliness_alive();
  const std::uint64_t not_alive = w.reader->liveliness_not_alive();
  if (not_alive > w.not_alive_seen) {
    log_->error("heartbeat of {}: liveliness lost ({} time(s) since start)",
                runtime::to_string(w.id), not_alive);
  }
  // The first alive change is the service coming up; only one after a loss is a regain.
  if (alive > w.alive_seen && w.not_alive_seen > 0) {
    log_->info("heartbeat of {}: liveliness regained", runtime::to_string(w.id));
  }
  w.alive_seen = alive;
  w.not_alive_seen = not_alive;
}

void Supervisor::log_deadline_misses(bool flush) {
  if (deadlines_frozen_) return;
  const Clock::time_point now = Clock::now();
  const auto interval = std::chrono::duration<double>(kDeadlineLogIntervalS);
  for (DeadlineLog& d : deadline_logs_) {
    const std::uint64_t total = d.counters->requested_deadline_missed.load();
    if (total <= d.logged) continue;
    if (!flush && d.logged_at && now - *d.logged_at < interval) continue;
    log_->warn("deadline missed on {}: {} total", d.dds_topic, total);
    d.logged = total;
    d.logged_at = now;
  }
}

void Supervisor::poll_heartbeats() {
  msg::Heartbeat hb;
  for (Watch& w : watches_) {
    log_liveliness(w);
    while (w.reader->take_next(hb)) {
      if (!dds::validate(hb).ok() || hb.service() != static_cast<std::uint8_t>(w.id)) {
        ++w.rejected;
        continue;
      }
      if (!w.seen) log_->info("heartbeat of {} received", runtime::to_string(w.id));
      w.seen = true;
      w.last = Clock::now();
      w.last_msg = hb;
      heartbeat_log_->add(runtime::to_string(w.id), hb, dds::steady_now_ns());  // full: dropped
    }
  }
}

void Supervisor::heartbeat_tick() {
  runtime::HeartbeatCounters& c = heartbeat_->counters();
  c.sim_time_s = timing_.time_s(recorder_->plant_step());
  c.loop_count += 1;
  heartbeat_->publish_if_due(dds::steady_now_ns());
}

void Supervisor::publish_mode(dds::Mode m) {
  msg::ModeCommand cmd;
  cmd.sim_time_s(timing_.time_s(recorder_->plant_step()));
  cmd.mode(static_cast<std::uint8_t>(m));
  cmd.clock(static_cast<std::uint8_t>(o_.common.clock));
  cmd.run_id(o_.common.run_id);
  dds::stamp(cmd, ++mode_seq_);
  mode_writer_->write(cmd);
  log_->info("mode -> {} (clock {}, run id {})", runtime::to_string(m),
             runtime::to_string(o_.common.clock), o_.common.run_id);
}

void Supervisor::publish_status(dds::RunState s, dds::Failsafe f) {
  msg::RunStatus st;
  st.sim_time_s(timing_.time_s(recorder_->plant_step()));
  st.state(static_cast<std::uint8_t>(s));
  st.failsafe(static_cast<std::uint8_t>(f));
  st.steps(recorder_->plant_step());
  dds::stamp(st, ++status_seq_);
  status_writer_->write(st);
}

// The pre-run loop: heartbeats taken and sent, loop topics drained (nothing should flow yet;
// keeps the wait-set from spinning) until `done` holds (true), `timeout_s` [s] passes or a stop
// signal arrives (false; interrupted_ says which).
bool Supervisor::serve_until(const std::function<bool()>& done, double timeout_s) {
  const auto start = Clock::now();
  while (true) {
    poll_heartbeats();
    if (done()) return true;
    if (seconds_since(start) > timeout_s) return false;
    if (ws_->wait(kWaitSliceS) == dds::WaitResult::kStopped) {
      interrupted_ = true;
      return false;
    }
    drain_loop_topics();
    heartbeat_tick();
  }
}

bool Supervisor::wait_for_services() {
  const auto seen = [this] {
    return std::all_of(watches_.begin(), watches_.end(), [](const Watch& w) { return w.seen; });
  };
  if (serve_until(seen, o_.startup_timeout_s)) return true;
  if (interrupted_) return false;
  std::string missing;
  for (const Watch& w : watches_) {
    if (!w.seen) missing += std::string(missing.empty() ? "" : ", ") + runtime::to_string(w.id);
  }
  log_->error("start-up timeout after {:.1f} s: no heartbeat from {}", o_.startup_timeout_s,
              missing);
  return false;
}

// Run is sent only after every service acknowledged arm (runtime::acknowledge_arm): a writer
// matched on our side may not yet be matched on the reader's, and a command written then is
// repaired late (a mode=run held back 2.5 s in CI made the supervisor fail safe on a healthy
// plant). A service reporting armed has received a command of this writer.
bool Supervisor::wait_for_armed() {
  auto armed = [](const Watch& w) {
    const auto s = static_cast<dds::ServiceState>(w.last_msg.state());
    return w.seen && (s == dds::ServiceState::kArmed || s == dds::ServiceState::kRunning);
  };
  const auto start = Clock::now();
  if (serve_until([&] { return std::all_of(watches_.begin(), watches_.end(), armed); },
                  o_.match_timeout_s)) {
    log_->info("arm acknowledged by every service after {:.3f} s", seconds_since(start));
    return true;
  }
  if (interrupted_) return false;
  std::string missing;
  for (const Watch& w : watches_) {
    if (armed(w)) continue;
    missing += std::string(missing.empty() ? "" : ", ") + runtime::to_string(w.id) + " (state " +
               runtime::to_string(static_cast<dds::ServiceState>(w.last_msg.state())) + ")";
  }
  log_->error(
      "mode=arm not acknowledged after {:.1f} s by {}: a service (or hardware bridge) reports "
      "heartbeat state 5 'armed' once it has mode=arm of its run (docs/hil-contract.md)",
      o_.match_timeout_s, missing);
  return false;
}

bool Supervisor::wait_for_matches() {
  struct Need {
    const char* what;
    std::function<bool()> ok;
  };
  const std::vector<Need> needs{
      {"mode_command writer (3 services)", [this] { return mode_writer_->matched() >= 3; }},
      {"attitude_reference writer (controller)",
       [this] { return reference_writer_->matched() >= 1; }},
      {"plant_state reader (plant)", [this] { return plant_reader_->matched() >= 1; }},
      {"sensor_sample reader (sensors)", [this] { return sensor_reader_->matched() >= 1; }},
      {"actuator_command reader (controller)", [this] { return command_reader_->matched() >= 1; }},
      {"controller_telemetry reader (controller)",
       [this] { return telemetry_reader_->matched() >= 1; }},
  };
  const auto start = Clock::now();
  const auto all = [&] {
    return std::all_of(needs.begin(), needs.end(), [](const Need& n) { return n.ok(); });
  };
  if (serve_until(all, o_.match_timeout_s)) {
    log_->info("all loop topics matched after {:.3f} s", seconds_since(start));
    if (const std::string extra = second_writers(); !extra.empty()) {
      log_->error("refusing to run: a second writer on a loop topic of run {}: {}",
                  o_.common.run_id, extra);
      return false;
    }
    return true;
  }
  if (interrupted_) return false;
  for (const Need& n : needs) {
    if (!n.ok()) log_->error("not matched after {:.1f} s: {}", o_.match_timeout_s, n.what);
  }
  log_->error(
      "incompatible QoS seen: plant_state {}, sensor_sample {}, actuator_command {}, "
      "controller_telemetry {}, attitude_reference {}",
      plant_reader_->counters().incompatible_qos.load(),
      sensor_reader_->counters().incompatible_qos.load(),
      command_reader_->counters().incompatible_qos.load(),
      telemetry_reader_->counters().incompatible_qos.load(),
      reference_writer_->counters().incompatible_qos.load());
  return false;
}

void Supervisor::on_plant_state(const msg::PlantState& m) {
  const std::uint64_t k = m.step();
  const bool fresh = recorder_->on_plant_state(m);
  if (k > timing_.total_steps) return;
  // Idempotent: a retransmitted PlantState(k) gets the cached reference of step k again. The
  // message also carries step k + 1's reference (look-ahead), so the controller has it a loop
  // round early and the supervisor is not on the loop's critical path; ref(k) itself
  // is then only needed when the previous message was lost.
  if (!last_reference_step_ || *last_reference_step_ != k) {
    const math::Euler ref = references_.at_step(k);
    dds::to_msg(ref, timing_.time_s(k), reference_msg_);
    dds::set_next(references_.at_step(k + 1), reference_msg_);
    reference_msg_.step(k);
    recorder_->on_reference(k, ref);
    last_reference_step_ = k;
  }
  dds::stamp(reference_msg_, ++reference_seq_);
  reference_writer_->write(reference_msg_);
  if (!fresh) return;
  const math::Vec3 w(m.rates_body_radps()[0], m.rates_body_radps()[1], m.rates_body_radps()[2]);
  const math::Euler e{m.euler_rad()[0], m.euler_rad()[1], m.euler_rad()[2]};
  if (const char* why = run::divergence_reason(e, w)) {
    status_ = sim::RunStatus::kDiverged;
    divergence_reason_ = why;
  }
  if (status_ == sim::RunStatus::kDiverged) {
    divergence_time_s_ = timing_.time_s(k);
    end_step_ = k;
    finished_ = true;
    log_->error("run diverged at t = {:.3f} s: {}", divergence_time_s_, divergence_reason_);
  } else if (k == timing_.total_steps) {
    end_step_ = k;
    finished_ = true;
  }
}

void Supervisor::drain_loop_topics() {
  // Sensors, commands and telemetry first: taking the plant state publishes the next reference,
  // which lets the loop run on.
  while (sensor_reader_->take_next(sensor_msg_)) {
    dds::validate(sensor_msg_).ok() ? static_cast<void>(recorder_->on_sensor(sensor_msg_))
                                    : recorder_->count_invalid(LoopTopic::kSensorSample);
  }
  while (command_reader_->take_next(command_msg_)) {
    dds::validate(command_msg_).ok() ? static_cast<void>(recorder_->on_command(command_msg_))
                                     : recorder_->count_invalid(LoopTopic::kActuatorCommand);
  }
  while (telemetry_reader_->take_next(telemetry_msg_)) {
    dds::validate(telemetry_msg_).ok() ? static_cast<void>(recorder_->on_telemetry(telemetry_msg_))
                                       : recorder_->count_invalid(LoopTopic::kControllerTelemetry);
  }
  while (plant_reader_->take_next(plant_msg_)) {
    if (probe_.started()) {
      const std::int64_t now_ns = dds::steady_now_ns();
      plant_hop_->record(now_ns, now_ns - plant_msg_.stamp_ns());
    }
    if (!dds::validate(plant_msg_).ok()) {
      recorder_->count_invalid(LoopTopic::kPlantState);
      continue;
    }
    on_plant_state(plant_msg_);
  }
}

std::string Supervisor::second_writers() const {
  if (!runtime::has_second_writer(single_writer_)) return std::string();
  return runtime::describe_second_writers(single_writer_);
}

// Every watched service that failed, not only the first: a dead controller stalls the
// sensors' writes to its readers (a data-sharing lock the dead reader held times out after 1 s
// per write, WriterCore::write), so both heartbeats can lapse in the same poll and the first in
// kWatched order need not be the cause.
std::optional<std::string> Supervisor::watch_failure() {
  std::string reasons = second_writers();
  if (!reasons.empty()) reasons = "second writer on a loop topic: " + reasons;
  for (const Watch& w : watches_) {
    std::string why;
    if (w.not_alive_seen > w.not_alive_baseline) {
      why = "heartbeat liveliness lost";
    } else if (const double silent = seconds_since(w.last); silent > kHeartbeatSilenceS) {
      why = "no heartbeat for " + std::to_string(silent) + " s";
    } else {
      continue;
    }
    if (!reasons.empty()) reasons += "; ";
    reasons += std::string(runtime::to_string(w.id)) + ": " + why;
  }
  if (reasons.empty()) return std::nullopt;
  return reasons;
}

void Supervisor::run_loop() {
  run_start_ = Clock::now();
  probe_.start_run(dds::steady_now_ns());
  poll_heartbeats();
  for (Watch& w : watches_) w.not_alive_baseline = w.not_alive_seen;
  // Misses before the run (deadlines start with the first sample) are not the run's.
  for (DeadlineLog& d : deadline_logs_) d.logged = d.counters->requested_deadline_missed.load();
  std::optional<Clock::time_point> end_seen;
  while (true) {
    if (ws_->wait(kWaitSliceS) == dds::WaitResult::kStopped) {
      interrupted_ = true;
      // What has already arrived is part of the recording that write_outputs() keeps.
      drain_loop_topics();
      log_->warn("{}: stopping the run at step {}", stop_cause(), recorder_->plant_step());
      break;
    }
    probe_.iteration();
    drain_loop_topics();
    poll_heartbeats();
    log_deadline_misses(/*flush=*/false);
    heartbeat_tick();
    if (finished_) {
      if (!end_seen) {
        end_seen = Clock::now();
        // The writers fall silent after the last step by design: misses from here on are not
        // the run's (they would grow with the linger below).
        log_deadline_misses(/*flush=*/true);
        deadlines_frozen_ = true;
      }
      if (status_ == sim::RunStatus::kDiverged || seconds_since(*end_seen) > kEndLingerS ||
          recorder_->incomplete_rows(end_step_) == 0) {
        break;
      }
      continue;
    }
    const Watch& plant = watches_[0];
    // The plant reports stopping as soon as it has taken its last step, possibly before its last
    // PlantState reaches us (and lockstep re-sends it): a grace period before calling it early.
    if (plant.last_msg.state() == static_cast<std::uint8_t>(dds::ServiceState::kStopping) &&
        !plant_stopping_seen_) {
      plant_stopping_seen_ = Clock::now();
    }
    if (plant_stopping_seen_ && seconds_since(*plant_stopping_seen_) > kPlantStopGraceS) {
      log_->error("the plant stopped at step {} before the end ({})", recorder_->plant_step(),
                  timing_.total_steps);
      status_ = sim::RunStatus::kDiverged;
      divergence_reason_ = "the plant service stopped before the end of the run";
      end_step_ = recorder_->plant_step();
      divergence_time_s_ = timing_.time_s(end_step_);
      break;
    }
    if (output_failed()) {
      log_->error("recording stopped at step {}: {}; the run stops (exit {})",
                  recorder_->plant_step(), output_error_, runtime::kExitOutput);
      break;
    }
    if (auto why = watch_failure()) {
      failsafe_ = true;
      failsafe_reason_ = *why;
      log_->error("FAILSAFE stop at step {}: {}", recorder_->plant_step(), failsafe_reason_);
      break;
    }
  }
  wall_time_s_ = seconds_since(run_start_);
  probe_.end_run(dds::steady_now_ns());
  if (!finished_ && status_ != sim::RunStatus::kDiverged) end_step_ = recorder_->plant_step();
  // The rate limit may have held back the last growth: the log ends on the final totals.
  log_deadline_misses(/*flush=*/true);
  for (const DeadlineLog& d : deadline_logs_) {
    recorder_->set_deadline_missed(d.topic, d.logged);
  }
  for (Watch& w : watches_) w.not_alive_at_end = w.not_alive_seen;
}

bool Supervisor::output_failed() {
  if (!output_error_.empty()) return true;
  if (writer_.failed()) {
    output_error_ = writer_.error();
  } else if (ring_rows_.overflow) {
    output_error_ = "timeseries.csv: the writer fell " + std::to_string(kRowRing) +
                    " rows behind (disk too slow)";
  }
  return !output_error_.empty();
}

void Supervisor::stop_services() {
  publish_mode(dds::Mode::kStop);
  heartbeat_->set_state(dds::ServiceState::kStopping);
  heartbeat_->publish_now();
  // The stop is latched and reliable; give it the time to be acknowledged before the participant
  // goes (a deleted writer delivers nothing more).
  mode_writer_->native()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(kStopAckS));
}

nlohmann::json Supervisor::timing_json() const {
  nlohmann::json j;
  j["clock"] = runtime::to_string(o_.common.clock);
  j["wall_time_s"] = wall_time_s_;
  j["steps"] = end_step_;
  j["steps_per_wall_s"] = wall_time_s_ > 0 ? static_cast<double>(end_step_) / wall_time_s_ : 0.0;
  j["incomplete_rows"] = recorder_->incomplete_rows(end_step_);
  j["heartbeats_not_logged"] = heartbeat_log_->dropped();
  nlohmann::json topics = nlohmann::json::object();
  for (LoopTopic t : {LoopTopic::kPlantState, LoopTopic::kSensorSample, LoopTopic::kActuatorCommand,
                      LoopTopic::kControllerTelemetry}) {
    const TopicTiming& tt = recorder_->timing(t);
    const PeriodFigures f = period_figures(tt);
    // null: no deadline monitored on that topic
    const nlohmann::json missed =
        deadline_monitored(t) ? nlohmann::json(tt.deadline_missed) : nlohmann::json(nullptr);
    topics[to_string(t)] = {{"samples", tt.samples},
                            {"duplicates", tt.duplicates},
                            {"invalid", tt.invalid},
                            {"out_of_range", tt.out_of_range},
                            {"seq_gaps", tt.seq_gaps},
                            {"late", tt.late},
                            {"requested_deadline_missed", missed},
                            {"period_p50_us", f.p50_us},
                            {"period_p99_us", f.p99_us},
                            {"period_max_us", f.max_us}};
  }
  j["topics"] = topics;
  nlohmann::json services = nlohmann::json::object();
  for (const Watch& w : watches_) {
    const msg::Heartbeat& h = w.last_msg;
    services[runtime::to_string(w.id)] = {
        {"loop_count", h.loop_count()},
        {"deadline_missed", h.deadline_missed()},
        {"rejected_inputs", h.rejected_inputs()},
        {"seq_gaps", h.seq_gaps()},
        {"period_p50_us", h.period_p50_us()},
        {"period_p99_us", h.period_p99_us()},
        {"period_max_us", h.period_max_us()},
        {"heartbeats_rejected", w.rejected},
        {"liveliness_lost", w.not_alive_at_end - w.not_alive_baseline}};
  }
  j["services"] = services;
  return j;
}

int Supervisor::write_outputs() {
  const std::filesystem::path out(o_.common.out_dir);
  recorder_->finish(end_step_);
  if (const std::string err = writer_.finish(); !err.empty() && output_error_.empty()) {
    output_error_ = err;
  }
  output_failed();
  const bool stopped = failsafe_ || interrupted_ || !finished_ || !output_error_.empty();
  sim::RunOutcome oc;
  oc.status = (status_ == sim::RunStatus::kDiverged) ? sim::RunStatus::kDiverged
              : finished_                            ? sim::RunStatus::kCompleted
                                                     : sim::RunStatus::kRunning;
  oc.divergence_reason = !output_error_.empty() ? "results could not be written: " + output_error_
                         : failsafe_            ? "failsafe: " + failsafe_reason_
                         : interrupted_         ? "interrupted: " + stop_cause()
                                                : divergence_reason_;
  oc.divergence_time_s = failsafe_ || interrupted_ || !output_error_.empty()
                             ? timing_.time_s(end_step_)
                             : divergence_time_s_;
  oc.steps = end_step_;
  oc.rejected_controller_inputs = recorder_->rejected_controller_inputs();
  oc.sensor_dropouts = recorder_->sensor_dropouts();
  oc.wall_time_s = wall_time_s_;
  sim::RunSummary summary;
  try {
    summary = sim::summarise(inputs_.scenario, inputs_.controller.preset_name(),
                             timeseries_->series(), oc);
  } catch (const std::exception& e) {
    log_->error("{}", e.what());
    return runtime::kExitOutput;
  }
  const std::uint64_t incomplete = recorder_->incomplete_rows(end_step_);
  const std::uint64_t rows = recorder_->rows_out();
  log_->info(
      "recorded {} complete rows, {} incomplete (left out), {} plant steps in {:.3f} s "
      "wall",
      rows, incomplete, end_step_, wall_time_s_);
  for (LoopTopic t : {LoopTopic::kPlantState, LoopTopic::kSensorSample, LoopTopic::kActuatorCommand,
                      LoopTopic::kControllerTelemetry}) {
    const TopicTiming& tt = recorder_->timing(t);
    const PeriodFigures f = period_figures(tt);
    const std::string missed = deadline_monitored(t)
                                   ? std::to_string(tt.deadline_missed) + " deadline missed"
                                   : std::string("no deadline");
    log_->info(
        "{}: {} samples, {} duplicates, {} invalid, {} seq gaps, {}, period p50 {:.1f} us p99 "
        "{:.1f} us max {:.1f} us",
        to_string(t), tt.samples, tt.duplicates, tt.invalid, tt.seq_gaps, missed, f.p50_us,
        f.p99_us, f.max_us);
  }
  try {
    nlohmann::json j = report::summary_to_json(summary);
    if (stopped) {
      // summarise() knows completed and diverged only; a stopped run says why it stopped.
      j["status"] = "aborted";
      j["abort_reason"] = oc.divergence_reason;
    }
    j["timing"] = timing_json();
    j["security"] = {{"level", dds::to_string(participant_->security_level())},
                     {"run_id", o_.common.run_id},
                     {"partition", runtime::run_partition(o_.common.run_id)},
                     {"refused_participants", participant_->refused_participants()}};
    report::write_json((out / "summary.json").string(), j);
  } catch (const std::exception& e) {
    log_->error("{}", e.what());
    return runtime::kExitOutput;
  }
  for (const auto& cr : summary.criteria) {
    (cr.pass ? log_->info("criterion {}.{} <= {}: {:.4g} pass", cr.criterion.channel,
                          cr.criterion.metric, cr.criterion.max, cr.value)
             : log_->warn("criterion {}.{} <= {}: {:.4g} FAIL", cr.criterion.channel,
                          cr.criterion.metric, cr.criterion.max, cr.value));
  }
  if (!output_error_.empty()) {
    log_->error("results incomplete: {}; timeseries.csv holds the {} rows written before",
                output_error_, timeseries_->rows_written());
    return runtime::kExitOutput;
  }
  if (!o_.no_plots && rows > 0) {
    std::string err;
    if (report::write_plots(out.string(), err) != 0) log_->warn("plots not written: {}", err);
  }
  log_->info("results in {}/ ({}, supervisor.log)", out.string(),
             report::existing_files(out.string(), report::run_result_files()));
  probe_.set_counter("plant_steps_recorded", end_step_);
  probe_.set_counter("incomplete_rows", incomplete);
  if (runtime::write_stats(probe_, o_.common, *log_) != runtime::kExitOk) {
    return runtime::kExitOutput;
  }
  if (stopped) return runtime::kExitFailsafe;
  return summary.pass ? runtime::kExitOk : runtime::kExitFailsafe;
}

int Supervisor::run() {
  // Before any DDS entity exists: a run whose results could not be written is not started,
  // and an earlier run's results in the folder go (a run that fails leaves none of them).
  const char* option = "--out";
  try {
    std::vector<std::string> owned = report::run_result_files();
    owned.emplace_back("supervisor.log");
    report::prepare_out_dir(o_.common.out_dir, owned);
    option = "--stats";
    runtime::prepare_stats_file(o_.common);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heli-supervisor: %s: %s\n", option, e.what());
    return runtime::kExitOutput;
  }
  try {
    setup();
  } catch (const spdlog::spdlog_ex& e) {  // supervisor.log could not be opened
    std::fprintf(stderr, "heli-supervisor: --out: %s\n", e.what());
    return runtime::kExitOutput;
  } catch (const OutputError& e) {
    log_->error("{}", e.what());
    return runtime::kExitOutput;
  } catch (const std::exception& e) {
    if (log_) {
      log_->error("{}", e.what());
    } else {
      std::fprintf(stderr, "heli-supervisor: %s\n", e.what());
    }
    return runtime::kExitConfig;
  }
  if (!wait_for_services()) {
    stop_services();
    publish_status(dds::RunState::kAborted, dds::Failsafe::kStop);
    return interrupted_ ? runtime::kExitFailsafe : runtime::kExitRuntime;
  }
  publish_mode(dds::Mode::kArm);
  if (!wait_for_matches() || !wait_for_armed()) {
    stop_services();
    publish_status(dds::RunState::kAborted, dds::Failsafe::kStop);
    return interrupted_ ? runtime::kExitFailsafe : runtime::kExitRuntime;
  }
  heartbeat_->set_state(dds::ServiceState::kRunning);
  heartbeat_->publish_now();
  publish_status(dds::RunState::kRunning, dds::Failsafe::kNone);
  publish_mode(dds::Mode::kRun);
  run_loop();
  const dds::RunState rs = failsafe_ || interrupted_              ? dds::RunState::kAborted
                           : status_ == sim::RunStatus::kDiverged ? dds::RunState::kDiverged
                                                                  : dds::RunState::kCompleted;
  publish_status(rs, failsafe_ ? dds::Failsafe::kStop : dds::Failsafe::kNone);
  stop_services();
  return write_outputs();
}

void Supervisor::exit_after_thread_fault(int rc) {
  if (log_) runtime::exit_after_thread_fault(*log_, "heli-supervisor", rc);
  dds::exit_after_thread_fault(rc);
}

}  // namespace

void validate(const SupervisorOptions& o) {
  if (!std::isfinite(o.startup_timeout_s) || o.startup_timeout_s <= 0.0) {
    throw std::invalid_argument("--startup-timeout: got " + std::to_string(o.startup_timeout_s) +
                                ", accepted: > 0 [s]");
  }
  if (!std::isfinite(o.match_timeout_s) || o.match_timeout_s <= 0.0) {
    throw std::invalid_argument("--match-timeout: got " + std::to_string(o.match_timeout_s) +
                                ", accepted: > 0 [s]");
  }
  if (o.common.out_dir.empty()) {
    throw std::invalid_argument("--out: got '', accepted: a folder path");
  }
}

int run_supervisor(const SupervisorOptions& o) {
  Supervisor s(o);
  const int rc = s.run();
  dds::results_written(rc);  // a fault while ~Supervisor deletes the entities exits with rc
  if (dds::thread_fault()) s.exit_after_thread_fault(rc);
  return rc;
}

}  // namespace heli::supervisor
