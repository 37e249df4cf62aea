#include "heli/sim/closed_loop.hpp"

#include <cmath>
#include <stdexcept>

#include "heli/model/dynamics.hpp"
#include "heli/model/state.hpp"
#include "heli/util/enum_names.hpp"

namespace heli::sim {
namespace {

Vec3a euler_array(const math::Euler& e) {
  return {e.roll_rad, e.pitch_rad, e.yaw_rad};
}

}  // namespace

constexpr auto kRunStatusNames =
    util::enum_names<RunStatus>("not_started", "running", "completed", "diverged");

const char* to_string(RunStatus s) noexcept {
  return util::name_of(kRunStatusNames, s);
}

void ClosedLoop::configure(const run::RunInputs& inputs) {
  inputs_ = inputs;
  timing_ = run::make_timing(inputs_.scenario);
  plant_.configure(inputs_, timing_);
  controller_.configure(inputs_, timing_);
  sensors_.configure(inputs_, timing_);
  references_.configure(inputs_, timing_, plant_.trim().attitude);
  oracle_moment_inverse_ = controller_.nominal_model().control_moment_nm_per_rad.inverse();
  command_ = plant_.trim().command;
  step_ = 0;
  status_ = RunStatus::kRunning;
  divergence_reason_.clear();
  divergence_reason_.reserve(128);
  rows_.clear();
  rows_.shrink_to_fit();
  // A sink takes the rows as they come (streamed to disk): nothing is held here then.
  if (sink_ == nullptr) {
    rows_.reserve(static_cast<std::size_t>(timing_.total_steps / timing_.record_every + 2));
  }
}

void ClosedLoop::diverge(const char* reason) noexcept {
  status_ = RunStatus::kDiverged;
  divergence_time_s_ = timing_.time_s(step_);
  divergence_reason_ = reason;  // capacity reserved in configure()
}

model::ActuatorCommand ClosedLoop::with_oracle(const model::ActuatorCommand& u) const noexcept {
  if (inputs_.oracle_torque_feedforward == 0.0) return u;
  // Inputs [pedal, lon, lat] whose moment cancels the torque: B du = -fraction tau.
  const math::Vec3 du = oracle_moment_inverse_ *
                        (-inputs_.oracle_torque_feedforward * plant_.environment().torque_body_nm);
  model::ActuatorCommand out = u;
  out.pedal_rad += du(0);
  out.lon_cyclic_rad += du(1);
  out.lat_cyclic_rad += du(2);
  return out;
}

bool ClosedLoop::step() noexcept {
  if (status_ != RunStatus::kRunning) return false;
  if (step_ >= timing_.total_steps) {
    status_ = RunStatus::kCompleted;
    return false;
  }
  const sensors::SensorSample sample = sensors_.sample(plant_.truth());
  last_measured_ = sample.attitude;
  const math::Euler reference = references_.at_step(step_);
  if (controller_.step(step_, reference, sample)) command_ = controller_.command();
  if (timing_.record_step(step_)) record(reference);

  const char* why = plant_.step(with_oracle(command_));
  ++step_;
  if (why != nullptr) {
    diverge(why);
    return false;
  }
  return true;
}

void ClosedLoop::record(const math::Euler& reference) noexcept {
  const model::StateVector& x = plant_.state();
  const model::Environment& env = plant_.environment();
  const control::ControllerOutput& out = controller_.output();
  Row r;
  r.t_s = timing_.time_s(step_);
  const math::Euler e = model::attitude_euler(x);
  r.reference = euler_array(reference);
  r.angle = euler_array(e);
  const math::Vec3 w = model::rates(x);
  const math::Vec3 er = math::euler_rate_matrix(e.roll_rad, e.pitch_rad) * w;
  for (std::size_t c = 0; c < 3; ++c) {
    const auto& ch = out.channel[c];
    r.ref_shaped[c] = ch.ref_shaped;
    r.ref_shaped_rate[c] = ch.ref_shaped_rate;
    r.angle_est[c] = ch.angle_est;
    r.rate_est[c] = ch.rate_est;
    r.disturbance_est[c] = ch.disturbance_est;
    r.u0[c] = ch.u0;
    r.u[c] = ch.u;
    r.euler_rate[c] = er[static_cast<Eigen::Index>(c)];
    r.body_rate[c] = w[static_cast<Eigen::Index>(c)];
    r.disturbance_torque[c] = env.torque_body_nm[static_cast<Eigen::Index>(c)];
  }
  const math::Euler m = last_measured_;
  r.measured = euler_array(m);
  r.command = {command_.collective_rad, command_.lon_cyclic_rad, command_.lat_cyclic_rad,
               command_.pedal_rad};
  for (std::size_t i = 0; i < 4; ++i) {
    r.servo[i] = x[model::kServo + static_cast<Eigen::Index>(i)];
  }
  if (sink_ != nullptr) {
    sink_->take(r);
  } else if (rows_.size() < rows_.capacity()) {
    rows_.push_back(r);  // never reallocates mid-run
  }
}

}  // namespace heli::sim
