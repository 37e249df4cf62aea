#pragma once
// Tracking differentiator, paper eq 11 (Han 2009): a second-order filter whose output v1
// reaches a step reference as fast as the acceleration bound r allows, without overshoot,
// and whose v2 is a usable derivative of the reference.
#include <string>

namespace heli::control {

struct TdParams {
  double r{1.0};      ///< speed factor: bound on v1's acceleration [units/s^2] (paper r0)
  double h_s{0.001};  ///< fhan filter step [s]; the paper uses the controller step h
};

/// Throws std::invalid_argument naming `<path>.r` / `<path>.h_s` unless both are finite and > 0.
void validate(const TdParams& p, const std::string& path = "td");

class TrackingDifferentiator {
 public:
  /// Takes validated parameters (call validate() first; not re-checked here).
  void configure(const TdParams& p) noexcept { params_ = p; }
  /// Sets the filter state: v1 [units], v2 [units/s].
  void reset(double v1, double v2 = 0.0) noexcept {
    v1_ = v1;
    v2_ = v2;
  }
  /// One forward-Euler step of eq 11 towards the reference v0, step h_s [s]. Both states
  /// advance from their values at k (v2 is updated after v1 uses the old v2).
  void update(double v0, double h_s) noexcept;
  /// The same step with acceleration(v0) already computed by the caller (saves one fhan).
  void advance(double accel, double h_s) noexcept;
  /// The acceleration [units/s^2] update(v0, ...) would apply from the current state: the
  /// TD's estimate of the reference's second derivative.
  double acceleration(double v0) const noexcept;

  double v1() const noexcept { return v1_; }
  double v2() const noexcept { return v2_; }
  const TdParams& params() const noexcept { return params_; }

 private:
  TdParams params_{};
  double v1_{0.0};
  double v2_{0.0};
};

}  // namespace heli::control
