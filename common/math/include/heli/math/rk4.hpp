#pragma once
// Fixed-step classical Runge-Kutta (RK4) for x_dot = f(t, x). Separate from every model
// (Drake's rule: the plant computes x_dot, the integrator and the time loop live elsewhere).
#include <Eigen/Core>

namespace heli::math {

/// One RK4 step of size h [s] for a fixed-size state. `f(t, x)` returns x_dot.
/// No allocation: all stages are fixed-size Eigen objects on the stack.
template <int N, typename F>
Eigen::Matrix<double, N, 1> rk4_step(F&& f, double t, const Eigen::Matrix<double, N, 1>& x,
                                     double h) {
  using V = Eigen::Matrix<double, N, 1>;
  const V k1 = f(t, x);
  const V k2 = f(t + 0.5 * h, V(x + 0.5 * h * k1));
  const V k3 = f(t + 0.5 * h, V(x + 0.5 * h * k2));
  const V k4 = f(t + h, V(x + h * k3));
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace heli::math
