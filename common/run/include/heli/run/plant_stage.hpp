#pragma once
// The plant role: the "true" helicopter (model::Plant) under the scenario's disturbances, from
// the hover trim at the scenario's initial yaw. One step k -> k+1 per call; the environment of
// step k is computed once (the Dryden turbulence draws from its RNG exactly once per step) and
// serves both the measurement of x_k and the integration from x_k.
#include <cstdint>
#include <vector>

#include "heli/math/rotation.hpp"
#include "heli/model/disturbance.hpp"
#include "heli/model/plant.hpp"
#include "heli/model/trim.hpp"
#include "heli/run/run_inputs.hpp"
#include "heli/run/timing.hpp"
#include "heli/sensors/sensor_suite.hpp"

namespace heli::run {

/// The one divergence rule of every run, in-process or distributed: nullptr while the attitude
/// [rad] and body rates [rad/s] are flyable, else why the run must stop (a static string).
const char* divergence_reason(const math::Euler& attitude,
                              const math::Vec3& rates_body_radps) noexcept;

/// The true plant's hover trim at the scenario's initial yaw; throws std::runtime_error when the
/// trim does not converge. The references are relative to its attitude.
model::TrimResult hover_trim(const RunInputs& inputs);

/// The scenario's disturbances as the model's disturbance set (validated: may throw).
model::DisturbanceSet make_disturbances(const std::vector<scenario::DisturbanceSpec>& specs);

class PlantStage {
 public:
  /// Trims, resets to the trim state at k = 0 and configures the disturbances. May throw.
  void configure(const RunInputs& inputs, const RunTiming& timing);

  /// x_k -> x_{k+1} under `u` with the environment of step k. Returns nullptr, or why the run
  /// diverged (non-finite state, divergence_reason()). noexcept, no allocation.
  const char* step(const model::ActuatorCommand& u) noexcept;

  std::uint64_t k() const noexcept { return k_; }
  double time_s() const noexcept { return timing_.time_s(k_); }
  const model::StateVector& state() const noexcept { return plant_.state(); }
  /// The environment (wind, disturbance torque) of step k [SI, body / NED].
  const model::Environment& environment() const noexcept { return env_; }
  /// What ideal sensors would read at x_k: body rates, specific force, Euler angles.
  sensors::SensorTruth truth() const noexcept;
  /// Accelerometer truth of x_k: specific force in the body frame [m/s^2].
  math::Vec3 specific_force_body_mps2() const noexcept;
  const model::TrimResult& trim() const noexcept { return trim_; }
  const model::HelicopterParams& params() const noexcept { return plant_.params(); }

 private:
  model::Plant plant_;
  model::TrimResult trim_;
  model::DisturbanceSet disturbances_;
  model::Environment env_{};
  RunTiming timing_{};
  std::uint64_t k_{0};
};

}  // namespace heli::run
