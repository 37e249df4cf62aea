#include "heli/run/plant_stage.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "heli/model/dynamics.hpp"
#include "heli/model/state.hpp"

namespace heli::run {
namespace {

// A helicopter beyond 90 deg of roll or pitch has lost attitude control; the run stops there
// instead of integrating a tumbling (and, for Euler angles, singular) state.
constexpr double kDivergenceAngleRad = 90.0 * math::kRadPerDeg;
// Body rates above ~20 rad/s (1150 deg/s) are far outside this airframe's envelope.
constexpr double kDivergenceRateRadps = 20.0;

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

model::TrimResult hover_trim(const RunInputs& inputs) {
  const model::TrimResult trim = model::trim_hover(inputs.plant, inputs.scenario.initial_yaw_rad);
  if (!trim.converged) {
    throw std::runtime_error("plant: hover trim did not converge (residual " +
                             std::to_string(trim.max_residual) + ")");
  }
  return trim;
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

void PlantStage::configure(const RunInputs& inputs, const RunTiming& timing) {
  timing_ = timing;
  plant_.configure(inputs.plant);
  trim_ = hover_trim(inputs);
  plant_.reset(trim_.state);
  disturbances_ = make_disturbances(inputs.scenario.disturbances);
  disturbances_.reset();
  k_ = 0;
  env_ = disturbances_.at(timing_.time_s(0), timing_.dt_s);
}

const char* PlantStage::step(const model::ActuatorCommand& u) noexcept {
  plant_.step(u, env_, timing_.dt_s);
  ++k_;
  if (!plant_.finite()) return "plant state is not finite";
  const model::StateVector& x = plant_.state();
  if (const char* why = divergence_reason(model::attitude_euler(x), model::rates(x))) return why;
  env_ = disturbances_.at(timing_.time_s(k_), timing_.dt_s);
  return nullptr;
}

math::Vec3 PlantStage::specific_force_body_mps2() const noexcept {
  return model::specific_force_body(plant_.params(), plant_.state(), env_);
}

sensors::SensorTruth PlantStage::truth() const noexcept {
  const model::StateVector& x = plant_.state();
  sensors::SensorTruth t;
  t.t_s = time_s();
  t.rates_body_radps = model::rates(x);
  t.specific_force_body_mps2 = specific_force_body_mps2();
  t.euler = model::attitude_euler(x);
  return t;
}

}  // namespace heli::run
