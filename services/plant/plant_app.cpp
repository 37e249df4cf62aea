#include "plant_app.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "heli/dds/conversions.hpp"
#include "heli/dds/topics.hpp"
#include "heli/model/dynamics.hpp"
#include "heli/model/state.hpp"
#include "heli/runtime/pacer.hpp"
#include "heli/runtime/stats.hpp"

namespace heli::services {
namespace {

// Shortest wait-set timeout [s] (WaitSet::wait needs > 0).
constexpr double kMinWaitS = 1e-4;

}  // namespace

PlantApp::PlantApp(dds::Participant& p, dds::WaitSet& ws, const runtime::ServiceOptions& opts,
                   const run::RunInputs& inputs, std::shared_ptr<spdlog::logger> log)
    : loop_(p, ws, opts, dds::ServiceId::kPlant, "plant", std::move(log)),
      state_writer_(p, dds::kTopicPlantState, opts.loop_qos,
                    dds::deadline_for_rate(inputs.scenario.plant_rate_hz)),
      command_reader_(p, dds::kTopicActuatorCommand, opts.loop_qos) {
  ws.attach(command_reader_);
  loop_.mode().guard_single_writer({{dds::kTopicActuatorCommand, &command_reader_.counters()}});
  timing_ = run::make_timing(inputs.scenario);
  plant_.configure(inputs, timing_);
  command_timeout_s_ =
      kCommandTimeoutDeadlines * dds::deadline_for_rate(inputs.scenario.controller_rate_hz);
  command_ = plant_.trim().command;  // held until the first valid command arrives
  const std::size_t cap = runtime::channel_capacity(timing_.total_steps);
  hop_ = &probe_.add_channel("controller_to_plant",
                             "ActuatorCommand stamp_ns -> taken by the plant [ns]", cap);
  e2e_ = &probe_.add_channel("sensor_to_actuator",
                             "SensorSample stamp_ns -> the command answering it taken [ns]", cap);
  round_ = &probe_.add_channel("loop_round",
                               "PlantState(k) published -> the command for step k taken [ns]", cap);
  period_ = &probe_.add_channel("plant_period", "plant step to plant step [ns]", cap);
  if (opts.clock == dds::ClockMode::kRealtime) {
    lateness_ = &probe_.add_channel("plant_tick_lateness",
                                    "wake-up after the pacer's planned tick time [ns]", cap);
  }
  loop_.log().info("plant: {} steps of {:.6f} s ({:.1f} s), hover trim collective {:.3f} deg",
                   timing_.total_steps, timing_.dt_s, inputs.scenario.duration_s,
                   math::rad_to_deg(plant_.trim().command.collective_rad));
}

void PlantApp::publish_state() noexcept {
  const std::uint64_t k = plant_.k();
  dds::PlantExtras e;
  e.sim_time_s = plant_.time_s();
  e.step = k;
  e.specific_force_body_mps2 = plant_.specific_force_body_mps2();
  e.disturbance_torque_body_nm = plant_.environment().torque_body_nm;
  dds::to_msg(plant_.state(), e, state_msg_);
  dds::stamp(state_msg_, ++seq_);
  published_ns_[k % kPublishRing] = state_msg_.stamp_ns();
  published_step_[k % kPublishRing] = k;
  state_writer_.write(state_msg_);
  loop_.counters().sim_time_s = e.sim_time_s;
}

void PlantApp::advance(const model::ActuatorCommand& u) noexcept {
  const char* reason = plant_.step(u);
  ++counters_.steps;
  if (reason != nullptr) {
    loop_.log().error("plant diverged at step {} (t = {:.3f} s): {}", plant_.k(), plant_.time_s(),
                      reason);
    done_ = true;
    loop_.set_state(dds::ServiceState::kStopping);
    return;
  }
  finish_if_done();
}

void PlantApp::finish_if_done() noexcept {
  if (plant_.k() < timing_.total_steps || done_) return;
  done_ = true;
  loop_.log().info("plant: run complete, {} steps ({:.3f} s simulated)", plant_.k(),
                   plant_.time_s());
  loop_.set_state(dds::ServiceState::kStopping);
}

void PlantApp::record_command(std::int64_t arrival_ns, bool lockstep) noexcept {
  if (!probe_.started()) return;
  hop_->record(arrival_ns, arrival_ns - command_msg_.stamp_ns());
  if (command_msg_.sensor_stamp_ns() > 0) {
    e2e_->record(arrival_ns, arrival_ns - command_msg_.sensor_stamp_ns());
  }
  const std::uint64_t s = command_msg_.step();
  // Only the first answer of a step closes its round (lockstep republishes answer it again).
  const std::uint64_t k = plant_.k();
  if (published_step_[s % kPublishRing] == s && s + kPublishRing > k && (!lockstep || s == k)) {
    round_->record(arrival_ns, arrival_ns - published_ns_[s % kPublishRing]);
  }
}

bool PlantApp::take_commands(bool lockstep, model::ActuatorCommand& out) noexcept {
  bool got = false;
  while (command_reader_.take_next(command_msg_)) {
    const std::int64_t arrival_ns = dds::steady_now_ns();
    if (!dds::validate(command_msg_).ok()) {
      ++counters_.rejected_commands;
      continue;
    }
    record_command(arrival_ns, lockstep);
    if (last_command_seq_ != 0 && command_msg_.seq() > last_command_seq_ + 1) {
      loop_.counters().seq_gaps += command_msg_.seq() - last_command_seq_ - 1;
    }
    last_command_seq_ = command_msg_.seq();
    if (lockstep && command_msg_.step() != plant_.k()) {
      ++counters_.other_step;
      continue;
    }
    out = dds::from_msg(command_msg_);
    ++counters_.commands_applied;
    last_command_ns_ = arrival_ns;
    got = true;
  }
  return got && !done_;
}

void PlantApp::tick_period(std::int64_t now_ns) noexcept {
  loop_.periods().tick(now_ns);
  if (last_period_ns_ >= 0 && probe_.started()) period_->record(now_ns, now_ns - last_period_ns_);
  last_period_ns_ = now_ns;
}

void PlantApp::heartbeat() noexcept {
  loop_.heartbeat(counters_.rejected_commands, state_writer_.offered_deadline_missed());
}

bool PlantApp::service_lifecycle() noexcept {
  return loop_.keep_running(command_reader_.matched() >= 1);
}

int PlantApp::run() {
  loop_.announce_ready();
  model::ActuatorCommand ignored;
  while (!loop_.run_commanded()) {
    loop_.wait();
    if (!service_lifecycle()) return stop();
    take_commands(false, ignored);  // nothing is flown before the run; keeps the wait-set idle
    heartbeat();
  }
  const dds::ClockMode clock = loop_.mode().clock();
  if (clock != loop_.options().clock) {
    loop_.log().warn(
        "plant: started with --mode {} but the supervisor runs {}; following the supervisor",
        loop_.options().mode, runtime::to_string(clock));
  }
  loop_.set_state(dds::ServiceState::kRunning);
  loop_.log().info("plant: running ({}), state matched by {} reader(s), commands from {} writer(s)",
                   runtime::to_string(clock), state_writer_.matched(), command_reader_.matched());
  const int rc = clock == dds::ClockMode::kLockstep ? run_lockstep() : run_realtime();
  (void)rc;
  return stop();
}

int PlantApp::run_lockstep() {
  probe_.start_run(dds::steady_now_ns());
  publish_state();
  std::int64_t last_pub_ns = dds::steady_now_ns();
  tick_period(last_pub_ns);
  model::ActuatorCommand u;
  for (;;) {
    loop_.wait(dds::kLockstepRetransmitS - dds::seconds_between(last_pub_ns, dds::steady_now_ns()));
    if (!service_lifecycle()) break;
    ++loop_.counters().loop_count;
    probe_.iteration();
    if (take_commands(true, u)) {
      advance(u);
      publish_state();
      last_pub_ns = dds::steady_now_ns();
      tick_period(last_pub_ns);
    } else if (dds::seconds_between(last_pub_ns, dds::steady_now_ns()) >=
               dds::kLockstepRetransmitS) {
      publish_state();  // lost on the way (best effort) or not yet answered: send it again
      last_pub_ns = dds::steady_now_ns();
      if (!done_) ++counters_.retransmits;
    }
    heartbeat();
  }
  return runtime::kExitOk;
}

bool PlantApp::wait_for_tick(const runtime::Pacer& pacer) noexcept {
  model::ActuatorCommand u;
  for (;;) {
    const auto left = pacer.next_deadline() - runtime::Pacer::Clock::now();
    const double left_s = std::chrono::duration<double>(left).count();
    // The last stretch is left to the pacer's sleep_until: a wait-set timeout is coarser.
    if (left_s < kMinWaitS) return true;
    loop_.wait_set().wait(left_s);
    if (!service_lifecycle()) return false;
    if (take_commands(false, u)) command_ = u;  // the newest valid command; else the last holds
  }
}

int PlantApp::run_realtime() {
  runtime::Pacer pacer(timing_.plant_rate_hz);
  probe_.start_run(dds::steady_now_ns());
  publish_state();
  pacer.start();
  model::ActuatorCommand u;
  for (;;) {
    if (!wait_for_tick(pacer)) break;
    const std::int64_t late_ns = pacer.wait_next();
    if (!service_lifecycle()) break;
    ++loop_.counters().loop_count;
    probe_.iteration();
    const std::int64_t now_ns = dds::steady_now_ns();
    if (lateness_ != nullptr) {
      lateness_->record(now_ns, late_ns);
    }
    tick_period(now_ns);
    if (take_commands(false, u)) command_ = u;  // commands that came during the last stretch
    check_command_timeout(now_ns);
    if (!done_) {
      advance(command_);
      publish_state();
    }
    heartbeat();
  }
  loop_.log().info("plant: pacer {} ticks, {} missed, max lateness {:.1f} us", pacer.ticks(),
                   pacer.missed(), static_cast<double>(pacer.max_lateness_ns()) * 1e-3);
  pacer_missed_ = pacer.missed();
  return runtime::kExitOk;
}

void PlantApp::check_command_timeout(std::int64_t now_ns) noexcept {
  if (last_command_ns_ < 0 || done_) return;
  const bool late = dds::seconds_between(last_command_ns_, now_ns) > command_timeout_s_;
  if (late && !command_failsafe_) {
    command_failsafe_ = true;
    ++counters_.command_timeouts;
    loop_.set_state(dds::ServiceState::kHolding);
    loop_.log().warn(
        "plant: FAILSAFE no valid command for {:.1f} ms ({} deadlines) at step {}: "
        "holding the last command",
        command_timeout_s_ * 1e3, kCommandTimeoutDeadlines, plant_.k());
  } else if (!late && command_failsafe_) {
    command_failsafe_ = false;
    loop_.set_state(dds::ServiceState::kRunning);
    loop_.log().info("plant: commands back at step {}, failsafe released", plant_.k());
  }
}

int PlantApp::stop() noexcept {
  probe_.end_run(dds::steady_now_ns());
  const runtime::PeriodSummary s = loop_.stopping();
  loop_.log().info(
      "plant: stopping at step {}; steps {}, retransmits {}, commands applied {}, rejected {}, "
      "other step {}, seq gaps {}, offered deadline missed {}, period p50 {:.1f} us p99 {:.1f} us "
      "max {:.1f} us",
      plant_.k(), counters_.steps, counters_.retransmits, counters_.commands_applied,
      counters_.rejected_commands, counters_.other_step, loop_.counters().seq_gaps,
      state_writer_.offered_deadline_missed(), s.p50_us, s.p99_us, s.max_us);
  try {
    probe_.set_counter("steps", counters_.steps);
    probe_.set_counter("retransmits", counters_.retransmits);
    probe_.set_counter("commands_applied", counters_.commands_applied);
    probe_.set_counter("rejected_commands", counters_.rejected_commands);
    probe_.set_counter("other_step_commands", counters_.other_step);
    probe_.set_counter("command_seq_gaps", loop_.counters().seq_gaps);
    probe_.set_counter("plant_state_offered_deadline_missed",
                       state_writer_.offered_deadline_missed());
    probe_.set_counter("pacer_missed_ticks", pacer_missed_);
    probe_.set_counter("command_timeouts", counters_.command_timeouts);
  } catch (const std::exception&) {
    return runtime::kExitOutput;  // out of memory at the very end: nothing else to save
  }
  return loop_.exit_code(runtime::write_stats(probe_, loop_.options(), loop_.log()));
}

}  // namespace heli::services
