#include "heli/sim/closed_loop.hpp"

#include <cmath>
#include <stdexcept>

#include "heli/model/dynamics.hpp"
#include "heli/model/state.hpp"

namespace heli::sim {
namespace {

// A helicopter beyond 90 deg of roll or pitch has lost attitude control; the run stops there
// instead of integrating a tumbling (and, for Euler angles, singular) state.
constexpr double kDivergenceAngleRad = 90.0 * math::kRadPerDeg;
// Body rates above ~20 rad/s (1150 deg/s) are far outside this airframe's envelope.
constexpr double kDivergenceRateRadps = 20.0;

bool whole_ratio(double base, double rate, std::uint64_t& ratio) {
  const double r = base / rate;
  const double rounded = std::round(r);
  if (rounded < 1.0 || std::abs(r - rounded) > 1e-9 * r) return false;
  ratio = static_cast<std::uint64_t>(rounded);
  return true;
}

Vec3a euler_array(const math::Euler& e) {
  return {e.roll_rad, e.pitch_rad, e.yaw_rad};
}

}  // namespace

const char* divergence_reason(const math::Euler& attitude,
                              const math::Vec3& rates_body_radps) noexcept {
  if (std::abs(attitude.roll_rad) > kDivergenceAngleRad ||
      std::abs(attitude.pitch_rad) > kDivergenceAngleRad) {
    return "roll or pitch beyond 90 deg";
  }
  if (rates_body_radps.cwiseAbs().maxCoeff() > kDivergenceRateRadps) {
    return "body rate beyond 20 rad/s";
  }
  return nullptr;
}

const char* to_string(RunStatus s) noexcept {
  switch (s) {
    case RunStatus::kNotStarted:
      return "not_started";
    case RunStatus::kRunning:
      return "running";
    case RunStatus::kCompleted:
      return "completed";
    case RunStatus::kDiverged:
      return "diverged";
  }
  return "?";
}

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

model::DisturbanceSet make_disturbances(const std::vector<scenario::DisturbanceSpec>& specs) {
  model::DisturbanceConfig cfg;
  for (const auto& d : specs) {
    switch (d.kind) {
      case scenario::DisturbanceKind::kTorque:
        cfg.torque_steps.push_back({d.t_start_s, d.duration_s, d.vector});
        break;
      case scenario::DisturbanceKind::kForce:
        cfg.force_steps.push_back({d.t_start_s, d.duration_s, d.vector});
        break;
      case scenario::DisturbanceKind::kGust1Cos:
        cfg.gusts.push_back({d.t_start_s, d.duration_s, d.vector});
        break;
      case scenario::DisturbanceKind::kDryden: {
        model::DrydenTurbulence t;
        t.t_start_s = d.t_start_s;
        t.duration_s = d.duration_s;
        t.sigma_mps = d.vector;
        t.seed = d.seed;
        cfg.turbulence.push_back(t);
        break;
      }
    }
  }
  model::validate(cfg);
  model::DisturbanceSet set;
  set.configure(cfg);
  return set;
}

control::InputLimits input_limits(const model::HelicopterParams& p) {
  control::InputLimits l;
  l.min_rad = {p.limits.pedal.min_rad, p.limits.lon_cyclic.min_rad, p.limits.lat_cyclic.min_rad};
  l.max_rad = {p.limits.pedal.max_rad, p.limits.lon_cyclic.max_rad, p.limits.lat_cyclic.max_rad};
  return l;
}

sensors::SensorConfig scale_noise(sensors::SensorConfig cfg, double scale) {
  for (sensors::ChannelConfig* c : {&cfg.gyro, &cfg.accel, &cfg.attitude}) {
    c->noise.white_noise_std *= scale;
    c->noise.bias_initial_std *= scale;
    c->noise.bias_random_walk_std *= scale;
  }
  return cfg;
}

void ClosedLoop::configure(const RunInputs& inputs) {
  inputs_ = inputs;
  const scenario::Scenario& sc = inputs_.scenario;
  scenario::validate(sc);
  dt_s_ = 1.0 / sc.plant_rate_hz;
  if (!whole_ratio(sc.plant_rate_hz, sc.controller_rate_hz, controller_every_) ||
      !whole_ratio(sc.plant_rate_hz, sc.record_rate_hz, record_every_)) {
    throw std::invalid_argument("rates: controller and record rates must divide the plant rate");
  }
  const double h = 1.0 / sc.controller_rate_hz;
  if (std::abs(inputs_.controller.h_s() - h) > 1e-9 * h) {
    throw std::invalid_argument("controller preset '" + inputs_.controller.preset_name() +
                                "' is for h = " + std::to_string(inputs_.controller.h_s()) +
                                " s, the scenario runs the controller at h = " + std::to_string(h) +
                                " s");
  }

  // The ADRC flies on the AHRS attitude, and the rotor rate compensation on the gyro: a run
  // without them would fail as a "divergence" that is really a configuration error.
  if (!inputs_.sensors.attitude.enabled) {
    throw std::invalid_argument(sc.sensors_file +
                                ": attitude.enabled: got false, accepted: true (the ADRC "
                                "measures the attitude through the AHRS)");
  }
  if (inputs_.controller.uses_body_rates() && !inputs_.sensors.gyro.enabled) {
    throw std::invalid_argument(sc.sensors_file + ": gyro.enabled: got false, accepted: true (" +
                                "preset '" + inputs_.controller.preset_name() +
                                "' flies on measured body rates)");
  }
  plant_.configure(inputs_.plant);
  plant_trim_ = model::trim_hover(inputs_.plant, sc.initial_yaw_rad);
  if (!plant_trim_.converged) {
    throw std::runtime_error("plant: hover trim did not converge (residual " +
                             std::to_string(plant_trim_.max_residual) + ")");
  }
  plant_.reset(plant_trim_.state);

  nominal_ = make_nominal_model(inputs_.nominal, sc.mismatch);
  controller_ =
      control::make_controller(inputs_.controller, nominal_, input_limits(inputs_.nominal));

  sensor_suite_.configure(scale_noise(inputs_.sensors, sc.sensor_noise_scale), sc.plant_rate_hz);
  sensor_suite_.reset();

  disturbances_ = make_disturbances(sc.disturbances);
  disturbances_.reset();

  references_ = scenario::ReferenceGenerator(sc.references, plant_trim_.attitude);
  command_ = plant_trim_.command;

  total_steps_ = static_cast<std::uint64_t>(std::llround(sc.duration_s * sc.plant_rate_hz));
  step_ = 0;
  status_ = RunStatus::kRunning;
  divergence_reason_.clear();
  divergence_reason_.reserve(128);
  rows_.clear();
  rows_.shrink_to_fit();
  // A sink takes the rows as they come (streamed to disk): nothing is held here then.
  if (sink_ == nullptr) rows_.reserve(static_cast<std::size_t>(total_steps_ / record_every_ + 2));
  last_output_ = control::ControllerOutput{};
}

void ClosedLoop::diverge(const char* reason) noexcept {
  status_ = RunStatus::kDiverged;
  divergence_time_s_ = static_cast<double>(step_) * dt_s_;
  divergence_reason_ = reason;  // capacity reserved in configure()
}

bool ClosedLoop::step() noexcept {
  if (status_ != RunStatus::kRunning) return false;
  if (step_ >= total_steps_) {
    status_ = RunStatus::kCompleted;
    return false;
  }
  const double t = static_cast<double>(step_) * dt_s_;
  const model::StateVector& x = plant_.state();
  const math::Euler truth_euler = math::euler_from_quat(model::attitude(x));
  const model::Environment env = disturbances_.at(t, dt_s_);

  sensors::SensorTruth truth;
  truth.t_s = t;
  truth.rates_body_radps = model::rates(x);
  truth.specific_force_body_mps2 = model::specific_force_body(inputs_.plant, x, env);
  truth.euler = truth_euler;
  const sensors::SensorSample sample = sensor_suite_.update(truth);
  last_measured_ = sample.attitude;

  if (step_ % controller_every_ == 0) {
    // The controller starts from its first measurement, not from the plant's true trim: it
    // cannot know the latter, and the DDS controller service does the same.
    if (step_ == 0) controller_->reset(sample.attitude);
    control::ControllerInput in;
    in.reference = references_.at(t);
    in.measured = sample.attitude;
    in.measured_rates_radps = sample.gyro_radps;
    in.dt_s = dt_s_ * static_cast<double>(controller_every_);
    last_output_ = controller_->update(in);
    command_.collective_rad = last_output_.collective_rad;
    command_.pedal_rad = last_output_.u_rad[0];
    command_.lon_cyclic_rad = last_output_.u_rad[1];
    command_.lat_cyclic_rad = last_output_.u_rad[2];
  }
  if (step_ % record_every_ == 0) record(env);

  plant_.step(command_, env, dt_s_);
  ++step_;

  const model::StateVector& xn = plant_.state();
  if (!plant_.finite()) {
    diverge("plant state is not finite");
    return false;
  }
  if (const char* why =
          sim::divergence_reason(math::euler_from_quat(model::attitude(xn)), model::rates(xn))) {
    diverge(why);
    return false;
  }
  return true;
}

void ClosedLoop::record(const model::Environment& env) noexcept {
  const model::StateVector& x = plant_.state();
  Row r;
  r.t_s = static_cast<double>(step_) * dt_s_;
  const math::Euler e = math::euler_from_quat(model::attitude(x));
  r.reference = euler_array(references_.at(r.t_s));
  r.angle = euler_array(e);
  const math::Vec3 w = model::rates(x);
  const math::Vec3 er = math::euler_rate_matrix(e.roll_rad, e.pitch_rad) * w;
  for (std::size_t c = 0; c < 3; ++c) {
    const auto& ch = last_output_.channel[c];
    r.td_v1[c] = ch.v1;
    r.td_v2[c] = ch.v2;
    r.z1[c] = ch.z1;
    r.z2[c] = ch.z2;
    r.z3[c] = ch.z3;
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
