#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_log.hpp"
#include "heli/config/run_yaml.hpp"
#include "heli/dds/conversions.hpp"
#include "heli/dds/thread_fault.hpp"
#include "heli/dds/topics.hpp"
#include "heli/report/out_dir.hpp"
#include "heli/report/report.hpp"
#include "heli/runtime/logging.hpp"
#include "heli/runtime/pacer.hpp"
#include "heli/runtime/service_main.hpp"
#include "heli/runtime/stats.hpp"
#include "run_report.hpp"
#include "supervisor.hpp"

namespace heli::supervisor {
namespace {

/// DDS-Security certificate name of the supervisor (deploy/security/make_pki.sh).
constexpr const char* kIdentity = "supervisor";

/// Why the wait-set was stopped: SIGINT/SIGTERM, or a Fast DDS thread lost to a dead peer
/// (dds/thread_fault.hpp), which stops the process the same way.
std::string stop_cause() {
  if (!dds::thread_fault()) return "stop signal received";
  return std::string("a Fast DDS thread was lost (") + dds::thread_fault_what() +
         "): a peer process died holding a shared-memory lock";
}

}  // namespace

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
    report::McapOutput mcap;
    mcap.run_info = {{"tool", "heli-supervisor"},
                     {"scenario", sc.name},
                     {"scenario_file", o_.common.scenario_file},
                     {"controller_preset", inputs_.controller.preset_name()},
                     {"clock", runtime::to_string(o_.common.clock)},
                     {"run_id", std::to_string(o_.common.run_id)},
                     {"time",
                      "log time: simulation time since the run's start; publish "
                      "time: the same for rows, when taken for heartbeats"}};
    mcap.heartbeats = true;
    timeseries_ = std::make_unique<report::TimeseriesSink>(out.string(), kRowRing, mcap);
    heartbeat_log_ =
        std::make_unique<HeartbeatLog>((out / "heartbeats.csv").string(), kHeartbeatRing);
  } catch (const std::exception& e) {
    throw OutputError(e.what());
  }
  heartbeat_log_->record_to(timeseries_->mcap());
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
  service_ = std::make_unique<runtime::ServiceCore>(
      *participant_, *ws_, o_.common, dds::ServiceId::kSupervisor, "supervisor", log_);
  mode_writer_ = std::make_unique<runtime::ModeWriter>(*participant_, dds::kTopicModeCommand,
                                                       dds::kQosLatched);
  status_writer_ =
      std::make_unique<RunStatusWriter>(*participant_, dds::kTopicRunStatus, dds::kQosLatched);
  loop_ = std::make_unique<LoopEndpoints>(*participant_, *ws_, o_.common, sc);
  health_ = std::make_unique<HealthWatch>(*participant_, *ws_, *log_, *heartbeat_log_,
                                          kHeartbeatSilenceS);
  health_->add_deadline_topic(LoopTopic::kPlantState, dds::kTopicPlantState,
                              loop_->plant().counters());
  health_->add_deadline_topic(LoopTopic::kSensorSample, dds::kTopicSensorSample,
                              loop_->sensor().counters());
  health_->add_deadline_topic(LoopTopic::kActuatorCommand, dds::kTopicActuatorCommand,
                              loop_->command().counters());
  service_->set_state(dds::ServiceState::kReady);
}

void Supervisor::heartbeat_tick() {
  runtime::HeartbeatCounters& c = service_->counters();
  c.sim_time_s = timing_.time_s(recorder_->plant_step());
  c.loop_count += 1;
  std::uint64_t invalid = 0;
  for (std::size_t t = 0; t < kLoopTopicCount; ++t) {
    invalid += recorder_->timing(static_cast<LoopTopic>(t)).invalid;
  }
  // Its readers' deadline misses are the loop's, reported per topic in summary.json.
  service_->heartbeat(invalid, 0);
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
    health_->poll();
    if (done()) return true;
    if (seconds_since(start) > timeout_s) return false;
    if (service_->wait(kWaitSliceS) == dds::WaitResult::kStopped) {
      interrupted_ = true;
      return false;
    }
    drain_loop_topics();
    heartbeat_tick();
  }
}

bool Supervisor::wait_for_services() {
  if (serve_until([this] { return health_->all_seen(); }, o_.startup_timeout_s)) return true;
  if (interrupted_) return false;
  log_->error("start-up timeout after {:.1f} s: no heartbeat from {}", o_.startup_timeout_s,
              health_->not_seen());
  return false;
}

// Run is sent only after every service acknowledged arm (runtime::acknowledge_arm): a writer
// matched on our side may not yet be matched on the reader's, and a command written then is
// repaired late (a mode=run held back 2.5 s in CI made the supervisor fail safe on a healthy
// plant). A service reporting armed has received a command of this writer.
bool Supervisor::wait_for_armed() {
  const auto start = Clock::now();
  if (serve_until([this] { return health_->all_armed(); }, o_.match_timeout_s)) {
    log_->info("arm acknowledged by every service after {:.3f} s", seconds_since(start));
    return true;
  }
  if (interrupted_) return false;
  log_->error(
      "mode=arm not acknowledged after {:.1f} s by {}: a service (or hardware bridge) reports "
      "heartbeat state 5 'armed' once it has mode=arm of its run (docs/hil-contract.md)",
      o_.match_timeout_s, health_->not_armed());
  return false;
}

bool Supervisor::wait_for_matches() {
  const auto start = Clock::now();
  if (serve_until([this] { return loop_->unmatched(*mode_writer_).empty(); }, o_.match_timeout_s)) {
    log_->info("all loop topics matched after {:.3f} s", seconds_since(start));
    if (const std::string extra = loop_->second_writers(); !extra.empty()) {
      log_->error("refusing to run: a second writer on a loop topic of run {}: {}",
                  o_.common.run_id, extra);
      return false;
    }
    return true;
  }
  if (interrupted_) return false;
  for (const std::string& what : loop_->unmatched(*mode_writer_)) {
    log_->error("not matched after {:.1f} s: {}", o_.match_timeout_s, what);
  }
  log_->error("incompatible QoS seen: {}", loop_->incompatible_qos());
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
  loop_->reference().write(reference_msg_);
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
  loop_->drain(*recorder_, [this](const msg::PlantState& m, bool valid) {
    if (probe_.started()) {
      const std::int64_t now_ns = dds::steady_now_ns();
      plant_hop_->record(now_ns, now_ns - m.stamp_ns());
    }
    if (!valid) {
      recorder_->count_invalid(LoopTopic::kPlantState);
      return;
    }
    on_plant_state(m);
  });
}

std::optional<std::string> Supervisor::watch_failure() {
  std::string reasons = loop_->second_writers();
  if (!reasons.empty()) reasons = "second writer on a loop topic: " + reasons;
  if (const std::optional<std::string> services = health_->failure()) {
    reasons += (reasons.empty() ? "" : "; ") + *services;
  }
  if (reasons.empty()) return std::nullopt;
  return reasons;
}

void Supervisor::run_loop() {
  run_start_ = Clock::now();
  probe_.start_run(dds::steady_now_ns());
  health_->start_run();
  std::optional<Clock::time_point> end_seen;
  while (true) {
    if (service_->wait(kWaitSliceS) == dds::WaitResult::kStopped) {
      interrupted_ = true;
      // What has already arrived is part of the recording that write_outputs() keeps.
      drain_loop_topics();
      log_->warn("{}: stopping the run at step {}", stop_cause(), recorder_->plant_step());
      break;
    }
    probe_.iteration();
    service_->periods().tick(dds::steady_now_ns());
    drain_loop_topics();
    health_->poll();
    health_->log_deadline_misses(/*flush=*/false);
    heartbeat_tick();
    if (finished_) {
      if (!end_seen) {
        end_seen = Clock::now();
        // The writers fall silent after the last step by design: misses from here on are not
        // the run's (they would grow with the linger below).
        health_->freeze_deadlines();
      }
      if (status_ == sim::RunStatus::kDiverged || seconds_since(*end_seen) > kEndLingerS ||
          recorder_->incomplete_rows(end_step_) == 0) {
        break;
      }
      continue;
    }
    // The plant reports stopping as soon as it has taken its last step, possibly before its last
    // PlantState reaches us (and lockstep re-sends it): a grace period before calling it early.
    if (health_->plant_stopping() && !plant_stopping_seen_) {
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
      failsafe_at_ = Clock::now();
      log_->error("FAILSAFE stop at step {}: {}", recorder_->plant_step(), failsafe_reason_);
      break;
    }
  }
  wall_time_s_ = seconds_since(run_start_);
  probe_.end_run(dds::steady_now_ns());
  if (!finished_ && status_ != sim::RunStatus::kDiverged) end_step_ = recorder_->plant_step();
}

void Supervisor::survey_lost_services() {
  if (failsafe_) {
    while (seconds_since(failsafe_at_) < kFailsafeSurveyS &&
           service_->wait(kWaitSliceS) != dds::WaitResult::kStopped) {
      health_->poll();
    }
    health_->poll();
    std::string added;
    for (const std::string& name : health_->lost_liveliness()) {
      if (failsafe_reason_.find(name + ":") != std::string::npos) continue;
      added += (added.empty() ? "" : ", ") + name;
    }
    if (!added.empty()) {
      failsafe_reason_ += "; then lost: " + added;
      log_->error("FAILSAFE: heartbeat liveliness of {} lost too, after the stop was sent", added);
    }
  }
  health_->end_run(*recorder_);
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
  service_->set_state(dds::ServiceState::kStopping);
  // The stop is latched and reliable; give it the time to be acknowledged before the participant
  // goes (a deleted writer delivers nothing more).
  mode_writer_->native()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(kStopAckS));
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
  log_topic_figures(*log_, *recorder_);
  for (const std::string& line : loop_->reader_figures()) log_->info("{}", line);
  try {
    nlohmann::json j = report::summary_to_json(summary);
    if (stopped) {
      // summarise() knows completed and diverged only; a stopped run says why it stopped.
      j["status"] = "aborted";
      j["abort_reason"] = oc.divergence_reason;
    }
    nlohmann::json& timing = j["timing"];
    timing = supervisor::timing_json(*recorder_, runtime::to_string(o_.common.clock), end_step_,
                                     wall_time_s_);
    timing["heartbeats_not_logged"] = heartbeat_log_->dropped();
    timing["services"] = health_->services_json();
    j["security"] = {{"level", dds::to_string(participant_->security_level())},
                     {"run_id", o_.common.run_id},
                     {"partition", runtime::run_partition(o_.common.run_id)},
                     {"refused_participants", participant_->refused_participants()}};
    report::write_json((out / "summary.json").string(), j);
  } catch (const std::exception& e) {
    log_->error("{}", e.what());
    return runtime::kExitOutput;
  }
  tools::log_criteria(*log_, summary.criteria);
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
  service_->set_state(dds::ServiceState::kRunning);
  publish_status(dds::RunState::kRunning, dds::Failsafe::kNone);
  publish_mode(dds::Mode::kRun);
  run_loop();
  const dds::RunState rs = failsafe_ || interrupted_              ? dds::RunState::kAborted
                           : status_ == sim::RunStatus::kDiverged ? dds::RunState::kDiverged
                                                                  : dds::RunState::kCompleted;
  publish_status(rs, failsafe_ ? dds::Failsafe::kStop : dds::Failsafe::kNone);
  stop_services();
  survey_lost_services();
  return write_outputs();
}

void Supervisor::exit_after_thread_fault(int rc) {
  if (log_) runtime::exit_after_thread_fault(*log_, "heli-supervisor", rc);
  dds::exit_after_thread_fault(rc);
}

int run_supervisor(const SupervisorOptions& o) {
  Supervisor s(o);
  const int rc = s.run();
  dds::results_written(rc);  // a fault while ~Supervisor deletes the entities exits with rc
  if (dds::thread_fault()) s.exit_after_thread_fault(rc);
  return rc;
}

}  // namespace heli::supervisor
