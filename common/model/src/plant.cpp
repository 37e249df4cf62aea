#include "heli/model/plant.hpp"

#include <heli/math/rk4.hpp>

#include "heli/model/dynamics.hpp"

namespace heli::model {

void Plant::configure(const HelicopterParams& params) {
  validate(params);
  params_ = params;
  reset(zero_state());
}

void Plant::reset(const StateVector& x0) noexcept {
  state_ = x0;
  set_attitude(state_, Quat(x0(kQuat), x0(kQuat + 1), x0(kQuat + 2), x0(kQuat + 3)));
  time_s_ = 0.0;
}

void Plant::step(const ActuatorCommand& cmd, const Environment& env, double dt_s) noexcept {
  const ActuatorCommand u = clamp_to_limits(params_, cmd);
  auto f = [&](double /*t*/, const StateVector& x) { return derivative(params_, x, u, env); };
  state_ = math::rk4_step(f, time_s_, state_, dt_s);
  set_attitude(state_,
               Quat(state_(kQuat), state_(kQuat + 1), state_(kQuat + 2), state_(kQuat + 3)));
  time_s_ += dt_s;
}

}  // namespace heli::model
