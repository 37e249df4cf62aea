#pragma once
// Han's nonlinear functions (Han 2009, "From PID to Active Disturbance Rejection Control"),
// used by the tracking differentiator (paper eq 11), the NLESO (eqs 15/23) and the NLSEF (eq 18).

namespace heli::control {

/// Han's discrete time-optimal synthesis function, paper eq 12.
/// For the discrete double integrator x1(k+1) = x1 + h x2, x2(k+1) = x2 + h u with |u| <= r,
/// fhan(x1, x2, r, h) is the acceleration [units of x1 / s^2] that drives x1 to 0 fastest
/// without overshoot. r [units/s^2] is the acceleration bound, h [s] the filter step
/// (Han calls it h0; it sets the width of the linear zone near the switching curve).
/// Requires r > 0 and h > 0 (not checked here: real-time path; validate the owning struct).
double fhan(double x1, double x2, double r, double h) noexcept;

/// Han's power-law gain with a linear zone: e / delta^(1 - alpha) for |e| <= delta,
/// |e|^alpha sign(e) otherwise. Continuous at |e| = delta; for alpha < 1 it is a high
/// gain for small errors and a low gain for large ones (Han 2009, eq 3.8 form).
/// Requires delta > 0.
double fal(double e, double alpha, double delta) noexcept;

/// sign(x) with sign(0) = 0, the convention of eq 12.
constexpr double sign(double x) noexcept {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

}  // namespace heli::control
