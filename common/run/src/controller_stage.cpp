#include "heli/run/controller_stage.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "heli/model/trim.hpp"

namespace heli::run {

control::NominalModel make_nominal_model(const model::HelicopterParams& nominal,
                                         const scenario::NominalMismatch& mismatch) {
  model::HelicopterParams p = nominal;
  for (int i = 0; i < 3; ++i) p.inertia_kgm2[i] *= mismatch.inertia_scale[i];
  p.mass_kg *= mismatch.mass_scale;
  model::validate(p);
  const model::TrimResult trim = model::trim_hover(p);
  if (!trim.converged) {
    throw std::runtime_error("nominal model: hover trim did not converge (residual " +
                             std::to_string(trim.max_residual) + ")");
  }
  control::NominalModel m;
  m.inertia_kgm2 = p.inertia_kgm2;
  m.control_moment_nm_per_rad =
      model::hover_control_moments(p, trim) * mismatch.control_effectiveness_scale;
  m.trim_input_rad = {trim.command.pedal_rad, trim.command.lon_cyclic_rad,
                      trim.command.lat_cyclic_rad};
  m.trim_collective_rad = trim.command.collective_rad;
  // The flap-back of the nominal rotor (Gavrilets 2001 flapping equations): steady flapping
  // [a1s, b1s] = K [lon, lat] - tau_e [q, p], so the cyclic K^-1 tau_e [q, p] cancels the rates.
  const auto& mr = p.main_rotor;
  Eigen::Matrix2d k;
  k << mr.a_lon_rad_per_rad, mr.a_lat_rad_per_rad, mr.b_lon_rad_per_rad, mr.b_lat_rad_per_rad;
  const Eigen::Matrix2d c = mr.flap_time_constant_s * k.inverse();  // [lon, lat] per [q, p]
  m.rate_to_input_rad_per_radps.setZero();
  m.rate_to_input_rad_per_radps(1, 1) = c(0, 0);  // lon from q
  m.rate_to_input_rad_per_radps(1, 0) = c(0, 1);  // lon from p
  m.rate_to_input_rad_per_radps(2, 1) = c(1, 0);  // lat from q
  m.rate_to_input_rad_per_radps(2, 0) = c(1, 1);  // lat from p
  m.rate_lead_s = p.servo.time_constant_s;
  return m;
}

control::InputLimits input_limits(const model::HelicopterParams& p) {
  control::InputLimits l;
  l.min_rad = {p.limits.pedal.min_rad, p.limits.lon_cyclic.min_rad, p.limits.lat_cyclic.min_rad};
  l.max_rad = {p.limits.pedal.max_rad, p.limits.lon_cyclic.max_rad, p.limits.lat_cyclic.max_rad};
  return l;
}

model::ActuatorCommand to_command(const control::ControllerOutput& out) noexcept {
  model::ActuatorCommand c;
  c.collective_rad = out.collective_rad;
  c.pedal_rad = out.u_rad[0];
  c.lon_cyclic_rad = out.u_rad[1];
  c.lat_cyclic_rad = out.u_rad[2];
  return c;
}

void ControllerStage::configure(const RunInputs& inputs, const RunTiming& timing) {
  timing_ = timing;
  const control::ControllerParams& preset = inputs.controller;
  const double h = timing.controller_dt_s;
  if (std::abs(preset.h_s() - h) > 1e-9 * h) {
    throw std::invalid_argument(
        "controller preset '" + preset.preset_name() + "': h_s: got " +
        std::to_string(preset.h_s()) +
        ", accepted: 1 / rates.controller_hz of the scenario = " + std::to_string(h));
  }
  // The controllers fly on the AHRS attitude, and the rotor rate compensation on the gyro: a
  // run without them would fail as a "divergence" that is really a configuration error.
  const std::string& sensors_file = inputs.scenario.sensors_file;
  if (!inputs.sensors.attitude.enabled) {
    throw std::invalid_argument(sensors_file +
                                ": attitude.enabled: got false, accepted: true (the controller "
                                "measures the attitude through the AHRS)");
  }
  if (preset.uses_body_rates() && !inputs.sensors.gyro.enabled) {
    throw std::invalid_argument(sensors_file + ": gyro.enabled: got false, accepted: true (" +
                                "preset '" + preset.preset_name() +
                                "' flies on measured body rates)");
  }
  nominal_ = make_nominal_model(inputs.nominal, inputs.scenario.mismatch);
  controller_ = control::make_controller(preset, nominal_, input_limits(inputs.nominal));
  trim_output_ = control::ControllerOutput{};
  trim_output_.u_rad = nominal_.trim_input_rad;
  trim_output_.collective_rad = nominal_.trim_collective_rad;
  trim_output_.input_valid = true;
  output_ = trim_output_;
  started_ = false;
}

bool ControllerStage::step(std::uint64_t k, const math::Euler& reference,
                           const sensors::SensorSample& measured) noexcept {
  if (!timing_.controller_step(k)) return false;
  if (!started_) {
    controller_->reset(measured.attitude);
    started_ = true;
  }
  control::ControllerInput in;
  in.reference = reference;
  in.measured = measured.attitude;
  in.measured_rates_radps = measured.gyro_radps;
  in.dt_s = timing_.controller_dt_s;
  in.attitude_age_s = measured.t_s - measured.attitude_sample_t_s;
  in.rate_age_s = measured.t_s - measured.gyro_sample_t_s;
  output_ = controller_->update(in);
  return true;
}

}  // namespace heli::run
