#include "linear_plant_app.hpp"

#include <algorithm>
#include <cmath>

#include "heli/dds/codes.hpp"
#include "heli/dds/conversions.hpp"
#include "heli/dds/topics.hpp"
#include "heli/runtime/pacer.hpp"

namespace heli::services {
LinearPlantApp::LinearPlantApp(dds::Participant& p, dds::WaitSet& ws,
                               const runtime::ServiceOptions& opts, const run::RunInputs& inputs,
                               const linear_hover::Params& model,
                               std::shared_ptr<spdlog::logger> log)
    : loop_(p, ws, opts, dds::ServiceId::kPlant, "plant-linear", std::move(log)),
      state_writer_(p, dds::kTopicPlantState, opts.loop_qos,
                    dds::deadline_for_rate(inputs.scenario.plant_rate_hz)),
      command_reader_(p, dds::kTopicActuatorCommand, opts.loop_qos) {
  const scenario::Scenario& sc = inputs.scenario;
  ws.attach(command_reader_);
  loop_.mode().guard_single_writer({{dds::kTopicActuatorCommand, &command_reader_.counters()}});
  timing_ = run::make_timing(sc);
  plant_.configure(model);
  plant_.reset(linear_hover::trim_state(model, sc.initial_yaw_rad));
  command_ = model.trim_command;
  if (!sc.disturbances.empty()) {
    loop_.log().warn("plant-linear: the scenario's {} disturbance(s) are not applied by this plant",
                     sc.disturbances.size());
  }
  loop_.log().info(
      "plant-linear: linear hover model, {} steps of {:.6f} s ({:.1f} s), trim roll {:.2f} deg, "
      "collective {:.3f} deg",
      timing_.total_steps, timing_.dt_s, sc.duration_s, math::rad_to_deg(model.roll_trim_rad),
      math::rad_to_deg(model.trim_command(linear_hover::kCollective)));
}

void LinearPlantApp::publish_state() noexcept {
  // Field by field, as a bridge fills it from its hardware (docs/hil-contract.md).
  const linear_hover::State& x = plant_.state();
  const math::Euler e = linear_hover::attitude(x);
  const math::Quat q = math::quat_from_euler(e);
  const math::Vec3 f = linear_hover::specific_force_body(plant_.params(), x);
  state_msg_.sim_time_s(timing_.time_s(k_));
  state_msg_.step(k_);
  state_msg_.position_ned_m({0.0, 0.0, 0.0});  // translation is not modelled (contract: zeros)
  state_msg_.velocity_body_mps({0.0, 0.0, 0.0});
  state_msg_.attitude_wxyz({q.w(), q.x(), q.y(), q.z()});
  state_msg_.rates_body_radps(
      {x(linear_hover::kRates), x(linear_hover::kRates + 1), x(linear_hover::kRates + 2)});
  // Flapping relative to the trim: the only flapping this model knows.
  state_msg_.flapping_rad({x(linear_hover::kFlap), x(linear_hover::kFlap + 1)});
  state_msg_.servo_rad({x(linear_hover::kServo), x(linear_hover::kServo + 1),
                        x(linear_hover::kServo + 2), x(linear_hover::kServo + 3)});
  state_msg_.specific_force_body_mps2({f.x(), f.y(), f.z()});
  state_msg_.euler_rad({e.roll_rad, e.pitch_rad, e.yaw_rad});
  state_msg_.disturbance_torque_body_nm({0.0, 0.0, 0.0});  // not known on real hardware
  dds::stamp(state_msg_, ++seq_);
  state_writer_.write(state_msg_);
  loop_.counters().sim_time_s = state_msg_.sim_time_s();
}

bool LinearPlantApp::take_commands(bool lockstep) noexcept {
  bool got = false;
  while (command_reader_.take_next(command_msg_)) {
    if (!dds::validate(command_msg_).ok()) {
      ++rejected_commands_;  // never flown (contract: counted and dropped)
      continue;
    }
    if (last_command_seq_ != 0 && command_msg_.seq() > last_command_seq_ + 1) {
      loop_.counters().seq_gaps += command_msg_.seq() - last_command_seq_ - 1;
    }
    last_command_seq_ = command_msg_.seq();
    if (lockstep && command_msg_.step() != k_) continue;  // an answer to a step already flown
    const auto& b = command_msg_.blade_pitch_rad();
    command_ << b[0], b[1], b[2], b[3];
    ++commands_applied_;
    got = true;
  }
  return got;
}

void LinearPlantApp::advance() noexcept {
  plant_.step(command_, timing_.dt_s);
  ++k_;
  const char* reason = plant_.finite()
                           ? run::divergence_reason(linear_hover::attitude(plant_.state()),
                                                    linear_hover::rates(plant_.state()))
                           : "plant state is not finite";
  if (reason != nullptr) {
    loop_.log().error("plant-linear diverged at step {} (t = {:.3f} s): {}", k_, timing_.time_s(k_),
                      reason);
  } else if (k_ >= timing_.total_steps) {
    loop_.log().info("plant-linear: run complete, {} steps", k_);
  } else {
    return;
  }
  done_ = true;
  loop_.set_state(dds::ServiceState::kStopping);
}

void LinearPlantApp::heartbeat() noexcept {
  loop_.heartbeat(rejected_commands_, state_writer_.offered_deadline_missed());
}

bool LinearPlantApp::lifecycle() noexcept {
  return loop_.keep_running(command_reader_.matched() >= 1);
}

int LinearPlantApp::run() {
  loop_.announce_ready();
  while (!loop_.run_commanded()) {
    loop_.wait();
    if (!lifecycle()) return stop(runtime::kExitOk);
    take_commands(false);  // nothing is flown before the run; taking keeps the wait-set idle
    heartbeat();
  }
  loop_.set_state(dds::ServiceState::kRunning);
  const bool lockstep = loop_.mode().clock() == dds::ClockMode::kLockstep;
  loop_.log().info("plant-linear: running ({})", runtime::to_string(loop_.mode().clock()));
  if (lockstep) {
    run_lockstep();
  } else {
    run_realtime();
  }
  return stop(runtime::kExitOk);
}

void LinearPlantApp::run_lockstep() {
  // A simulated plant may wait for the controller (docs/hil-contract.md); hardware cannot.
  publish_state();
  std::int64_t last_pub_ns = dds::steady_now_ns();
  for (;;) {
    loop_.wait(dds::kLockstepRetransmitS - dds::seconds_between(last_pub_ns, dds::steady_now_ns()));
    if (!lifecycle()) return;
    ++loop_.counters().loop_count;
    const bool answered = take_commands(true) && !done_;
    const std::int64_t now_ns = dds::steady_now_ns();
    if (answered) {
      loop_.periods().tick(now_ns);
      advance();
    }
    if (answered || dds::seconds_between(last_pub_ns, now_ns) >= dds::kLockstepRetransmitS) {
      publish_state();  // the next step, or this one again when its command was lost
      last_pub_ns = dds::steady_now_ns();
    }
    heartbeat();
  }
}

void LinearPlantApp::run_realtime() {
  runtime::Pacer pacer(timing_.plant_rate_hz);
  publish_state();
  pacer.start();
  for (;;) {
    pacer.wait_next();
    if (!lifecycle()) break;
    ++loop_.counters().loop_count;
    loop_.periods().tick(dds::steady_now_ns());
    take_commands(false);
    if (!done_) {
      advance();
      publish_state();
    }
    heartbeat();
  }
  loop_.log().info("plant-linear: pacer {} ticks, {} missed, max lateness {:.1f} us", pacer.ticks(),
                   pacer.missed(), static_cast<double>(pacer.max_lateness_ns()) * 1e-3);
}

int LinearPlantApp::stop(int code) noexcept {
  const runtime::PeriodSummary s = loop_.stopping();
  loop_.log().info(
      "plant-linear: stopping at step {}; commands applied {}, rejected {}, seq gaps {}, offered "
      "deadline missed {}, period p50 {:.1f} us p99 {:.1f} us max {:.1f} us",
      k_, commands_applied_, rejected_commands_, loop_.counters().seq_gaps,
      state_writer_.offered_deadline_missed(), s.p50_us, s.p99_us, s.max_us);
  return loop_.exit_code(code);
}

}  // namespace heli::services
