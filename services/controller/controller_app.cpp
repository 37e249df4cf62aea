#include "controller_app.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "heli/dds/conversions.hpp"
#include "heli/dds/topics.hpp"
#include "heli/runtime/stats.hpp"

namespace heli::services {
ControllerApp::ControllerApp(dds::Participant& p, dds::WaitSet& ws,
                             const runtime::ServiceOptions& opts, const run::RunInputs& inputs,
                             std::shared_ptr<spdlog::logger> log)
    : loop_(p, ws, opts, dds::ServiceId::kController, "controller", std::move(log)),
      sample_reader_(p, dds::kTopicSensorSample, opts.loop_qos),
      reference_reader_(p, dds::kTopicAttitudeReference, opts.loop_qos),
      command_writer_(p, dds::kTopicActuatorCommand, opts.loop_qos,
                      dds::deadline_for_rate(inputs.scenario.controller_rate_hz)),
      // No deadline on telemetry: it is written in the same step as the command, whose deadline
      // already times this loop, and in 2.9 each write to a deadline-monitored writer wakes the
      // participant's event thread twice (timer cancel + restart), ~2 % of a core at 1 kHz.
      telemetry_writer_(p, dds::kTopicControllerTelemetry, opts.loop_qos) {
  ws.attach(sample_reader_);
  ws.attach(reference_reader_);
  loop_.mode().guard_single_writer({{dds::kTopicSensorSample, &sample_reader_.counters()},
                                    {dds::kTopicAttitudeReference, &reference_reader_.counters()}});
  const scenario::Scenario& sc = inputs.scenario;
  const run::RunTiming timing = run::make_timing(sc);
  controller_.configure(inputs, timing);
  deadline_s_ = dds::deadline_for_rate(sc.plant_rate_hz);
  last_step_ = timing.total_steps;
  const std::size_t cap = runtime::channel_capacity(last_step_);
  sample_hop_ = &probe_.add_channel("sensors_to_controller",
                                    "SensorSample stamp_ns -> taken by the controller [ns]", cap);
  reference_hop_ =
      &probe_.add_channel("supervisor_to_controller",
                          "AttitudeReference stamp_ns -> taken by the controller [ns]", cap);
  compute_ = &probe_.add_channel("controller_update", "one AttitudeController::update() [ns]", cap);
  loop_.log().info(
      "controller: {} preset '{}', every {} plant step(s) (h = {} s), failsafe after {:.1f} ms",
      control::to_string(inputs.controller.type), inputs.controller.preset_name(),
      timing.controller_every, timing.controller_dt_s, kFailsafeDeadlines * deadline_s_ * 1e3);
}

void ControllerApp::answer(std::uint64_t k) noexcept {
  if (have_reference_) {
    const sensors::SensorSample s = dds::from_msg(sample_);
    const math::Euler* by_step = reference_for(k);
    const bool first = !controller_.started();
    const std::int64_t t0 = dds::steady_now_ns();
    const bool updated =
        controller_.step(k, by_step != nullptr ? *by_step : dds::from_msg(reference_), s);
    const std::int64_t t1 = dds::steady_now_ns();
    if (updated) {
      compute_->record(t1, t1 - t0);
      ++counters_.updates;
      if (first) loop_.log().info("controller: reset to the first measured attitude at step {}", k);
    }
  }
  const control::ControllerOutput& output = controller_.output();
  dds::to_msg(run::to_command(output), k, dds::command_flags(output), command_msg_);
  command_msg_.sim_time_s(sample_.sim_time_s());
  command_msg_.sensor_stamp_ns(sample_.stamp_ns());  // the plant's sensor -> actuator latency
  dds::stamp(command_msg_, ++command_seq_);
  command_writer_.write(command_msg_);
  dds::to_msg(output, sample_.sim_time_s(), telemetry_msg_);
  telemetry_msg_.step(k);
  dds::stamp(telemetry_msg_, ++telemetry_seq_);
  telemetry_writer_.write(telemetry_msg_);
  answered_step_ = k;
  have_answer_ = true;
  ++counters_.commands;
  loop_.periods().tick(command_msg_.stamp_ns());
  loop_.counters().sim_time_s = sample_.sim_time_s();
}

void ControllerApp::republish() noexcept {
  dds::stamp(command_msg_, ++command_seq_);
  command_writer_.write(command_msg_);
  dds::stamp(telemetry_msg_, ++telemetry_seq_);
  telemetry_writer_.write(telemetry_msg_);
  ++counters_.republished;
}

void ControllerApp::publish_hold() noexcept {
  const model::ActuatorCommand trim = run::to_command(controller_.trim_output());
  msg::ActuatorCommand m;
  dds::to_msg(trim, answered_step_, dds::kCommandFlagFailsafeHold, m);
  m.sim_time_s(have_sample_ ? sample_.sim_time_s() : 0.0);
  dds::stamp(m, ++command_seq_);
  command_writer_.write(m);
  ++counters_.failsafe_commands;
}

void ControllerApp::try_answer_lockstep(bool new_sample) noexcept {
  if (!have_sample_) return;
  if (reference_for(sample_.step()) == nullptr) {
    // The look-ahead did not come (lost, or a supervisor without it): wake on references again.
    if (!references_wake_) {
      loop_.wait_set().set_wakes(reference_reader_, true);
      references_wake_ = true;
    }
    return;
  }
  const std::uint64_t k = sample_.step();
  if (have_answer_ && k == answered_step_) {
    // The plant asked again for step k (its sample came again): same answer, the ADRC does not
    // run twice. A reference arriving for an answered step (the look-ahead already served it)
    // asks for nothing.
    if (new_sample) republish();
  } else if (!have_answer_ || k > answered_step_) {
    answer(k);
  }
}

void ControllerApp::on_sample(bool lockstep) noexcept {
  if (!dds::validate(scratch_sample_).ok()) {
    ++counters_.rejected_samples;  // never flown
    return;
  }
  if (last_sample_seq_ != 0 && scratch_sample_.seq() > last_sample_seq_ + 1) {
    loop_.counters().seq_gaps += scratch_sample_.seq() - last_sample_seq_ - 1;
  }
  last_sample_seq_ = scratch_sample_.seq();
  sample_ = scratch_sample_;
  have_sample_ = true;
  if (lockstep) {
    try_answer_lockstep(/*new_sample=*/true);
    return;
  }
  last_valid_sample_ns_ = dds::steady_now_ns();
  if (holding_) {
    holding_ = false;
    loop_.set_state(dds::ServiceState::kRunning);
    loop_.log().info("controller: sensor data back at step {}, failsafe hold released",
                     sample_.step());
  }
  if (!have_answer_ || sample_.step() != answered_step_) answer(sample_.step());
}

void ControllerApp::on_reference(bool lockstep) noexcept {
  if (!dds::validate(scratch_reference_).ok()) {
    ++counters_.rejected_references;
    return;
  }
  reference_ = scratch_reference_;
  have_reference_ = true;
  store_reference(reference_.step(), dds::from_msg(reference_));
  if ((reference_.flags() & dds::kReferenceFlagNext) != 0U) {
    store_reference(reference_.step() + 1, dds::next_from_msg(reference_));
    if (have_answer_ && references_wake_) {
      // The look-ahead gives each step's reference a loop round early: from the first answer
      // on, only sensor samples wake the loop (references are taken first at each wake-up),
      // one thread wake-up per step less.
      loop_.wait_set().set_wakes(reference_reader_, false);
      references_wake_ = false;
    }
  }
  if (lockstep) try_answer_lockstep(/*new_sample=*/false);
}

const math::Euler* ControllerApp::reference_for(std::uint64_t k) const noexcept {
  const StepReference& r = references_by_step_[k % kReferenceRing];
  return r.valid && r.step == k ? &r.euler : nullptr;
}

void ControllerApp::store_reference(std::uint64_t k, const math::Euler& e) noexcept {
  references_by_step_[k % kReferenceRing] = StepReference{k, e, true};
}

void ControllerApp::check_failsafe(std::int64_t now_ns) noexcept {
  const double silent_s = static_cast<double>(now_ns - last_valid_sample_ns_) * 1e-9;
  if (silent_s <= kFailsafeDeadlines * deadline_s_) return;
  // After the run's last step the plant stops publishing by design: silence is the end of the
  // run, not a lost sensor stream.
  if (have_answer_ && answered_step_ >= last_step_) return;
  if (!holding_) {
    holding_ = true;
    ++counters_.failsafe_entries;
    loop_.set_state(dds::ServiceState::kHolding);
    loop_.log().warn(
        "controller: FAILSAFE no valid sensor sample for {:.1f} ms: holding nominal trim",
        silent_s * 1e3);
  }
  publish_hold();
}

bool ControllerApp::lifecycle() noexcept {
  bool changed = false;
  if (!loop_.keep_running(sample_reader_.matched() >= 1 && reference_reader_.matched() >= 1,
                          &changed)) {
    return false;
  }
  if (changed && loop_.run_commanded() && !running_) {
    running_ = true;
    last_valid_sample_ns_ = dds::steady_now_ns();  // the failsafe clock starts with the run
    probe_.start_run(last_valid_sample_ns_);
    loop_.set_state(dds::ServiceState::kRunning);
    loop_.log().info(
        "controller: running; samples from {} writer(s), references from {}, commands to {} "
        "reader(s), telemetry to {}",
        sample_reader_.matched(), reference_reader_.matched(), command_writer_.matched(),
        telemetry_writer_.matched());
  }
  return true;
}

int ControllerApp::run() {
  loop_.announce_ready();
  for (;;) {
    const bool realtime = running_ && loop_.mode().clock() == dds::ClockMode::kRealtime;
    loop_.wait(realtime ? deadline_s_ : std::numeric_limits<double>::infinity());
    if (!lifecycle()) break;
    ++loop_.counters().loop_count;
    const bool lockstep = loop_.mode().clock() == dds::ClockMode::kLockstep;
    // References first: in lockstep the pair of step k is then complete when its sample is seen.
    if (running_) probe_.iteration();
    while (reference_reader_.take_next(scratch_reference_)) {
      if (!running_) continue;
      const std::int64_t now_ns = dds::steady_now_ns();
      reference_hop_->record(now_ns, now_ns - scratch_reference_.stamp_ns());
      on_reference(lockstep);
    }
    while (sample_reader_.take_next(scratch_sample_)) {
      if (running_) {
        const std::int64_t now_ns = dds::steady_now_ns();
        sample_hop_->record(now_ns, now_ns - scratch_sample_.stamp_ns());
        on_sample(lockstep);
      } else {
        ++counters_.before_run;
      }
    }
    // Armed by the first valid sample: before it the loop is still filling (the plant holds its
    // trim until the first command), and a sensor service that never starts is the
    // supervisor's start-up timeout to report.
    if (running_ && !lockstep && have_sample_) check_failsafe(dds::steady_now_ns());
    loop_.heartbeat(
        counters_.rejected_samples + counters_.rejected_references + controller_.rejected_inputs(),
        command_writer_.offered_deadline_missed());
  }
  probe_.end_run(dds::steady_now_ns());
  if (running_ && loop_.mode().supervisor_lost()) {
    // Nobody supervises the run any more: the last word to the plant is the failsafe hold
    // (nominal trim), which it keeps flying until it stops on its own.
    loop_.set_state(dds::ServiceState::kHolding);
    publish_hold();
  }
  const runtime::PeriodSummary s = loop_.stopping();
  loop_.log().info(
      "controller: stopping at step {}; updates {}, commands {}, republished {}, rejected "
      "samples {} references {} by the controller {}, failsafe entries {} hold commands {}, "
      "before run {}, "
      "seq gaps {}, period p50 {:.1f} us p99 {:.1f} us max {:.1f} us",
      answered_step_, counters_.updates, counters_.commands, counters_.republished,
      counters_.rejected_samples, counters_.rejected_references, controller_.rejected_inputs(),
      counters_.failsafe_entries, counters_.failsafe_commands, counters_.before_run,
      loop_.counters().seq_gaps, s.p50_us, s.p99_us, s.max_us);
  probe_.set_counter("controller_updates", counters_.updates);
  probe_.set_counter("commands", counters_.commands);
  probe_.set_counter("republished", counters_.republished);
  probe_.set_counter("rejected_samples", counters_.rejected_samples);
  probe_.set_counter("rejected_references", counters_.rejected_references);
  probe_.set_counter("rejected_by_controller", controller_.rejected_inputs());
  probe_.set_counter("failsafe_entries", counters_.failsafe_entries);
  probe_.set_counter("sample_seq_gaps", loop_.counters().seq_gaps);
  probe_.set_counter("command_offered_deadline_missed", command_writer_.offered_deadline_missed());
  return loop_.exit_code(runtime::write_stats(probe_, loop_.options(), loop_.log()));
}

}  // namespace heli::services
