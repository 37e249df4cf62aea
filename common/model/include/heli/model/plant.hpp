#pragma once
// The plant: owns the state and advances it with math::rk4_step. The time loop lives outside.
#include <heli/model/params.hpp>
#include <heli/model/state.hpp>

namespace heli::model {

class Plant {
 public:
  /// Validates (throws std::invalid_argument naming the field) and stores the parameters;
  /// resets to zero_state().
  void configure(const HelicopterParams& params);
  /// New initial state; time back to 0. The quaternion is normalised.
  void reset(const StateVector& x0) noexcept;
  /// One RK4 step of dt_s [s] with the command clamped to the limits and the environment held
  /// constant over the step; renormalises the quaternion afterwards. No allocation.
  void step(const ActuatorCommand& cmd, const Environment& env, double dt_s) noexcept;

  const StateVector& state() const { return state_; }
  double time_s() const { return time_s_; }
  /// True while every state entry is finite.
  bool finite() const { return state_.allFinite(); }
  const HelicopterParams& params() const { return params_; }

 private:
  HelicopterParams params_{};
  StateVector state_{zero_state()};
  double time_s_{0.0};
};

}  // namespace heli::model
