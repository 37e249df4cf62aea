#pragma once
// Third-order extended state observers for a channel y'' = f + b0 U, where f (the "total
// disturbance": unmodelled dynamics, coupling, wind) is estimated as the extra state z3.
//  - kNonlinear: the paper's NLESO, eqs 15 and 23, with fal(e, 0.5, delta) and fal(e, 0.25, delta).
//  - kLinear: Gao 2003's linear ESO, gains from one bandwidth omega0 (all poles at -omega0).
//  - kRateAided: the same three states, corrected by a rate measurement as well as the angle:
//    z2 and z3 form a second-order observer of the measured rate (z2' = z3 + b0 U, poles at
//    -omega0, so z3 is the disturbance seen in the gyro, one differentiation closer to it than
//    in the angle), and z1 integrates z2, pulled to the angle with gain beta1. A gyro is
//    faster and less delayed than the attitude estimate, so the observer can be faster before
//    the sensor delay destabilises it (an inner rate loop's ESO, as in cascaded ADRC).
// Both are integrated with forward Euler exactly as eq 23 writes it, so z(k+1) depends on the
// measurement y(k) and the control U(k) of the same step, and the control of step k uses z(k),
// which has not seen y(k). The current-measurement form (current_measurement = true) takes the
// same Euler prediction and corrects it with y(k) before U(k) is computed (the "current" discrete
// ESO of Miklosovic, Radke and Gao 2006): one controller period less delay in the loop.
#include <string>

#include "heli/util/enum_names.hpp"

namespace heli::control {

enum class EsoType {
  kLinear,     ///< Gao 2003: beta1 e, beta2 e, beta3 e
  kNonlinear,  ///< paper eq 15/23: beta2 fal(e, 0.5, delta), beta3 fal(e, 0.25, delta)
  kRateAided,  ///< beta1 (z1 - y), beta2 (z2 - y'), beta3 (z2 - y'): see the file comment
};
/// The names of EsoType in configuration files (`eso.type`).
inline constexpr auto kEsoTypeNames =
    util::enum_names<EsoType>("linear", "nonlinear", "rate_aided");

struct EsoParams {
  EsoType type{EsoType::kLinear};
  double beta1{0.0};  ///< [1/s]
  double beta2{0.0};  ///< [1/s^2] (nonlinear: units of y^0.5 / s^2; rate-aided: [1/s])
  double beta3{0.0};  ///< [1/s^3] (nonlinear: units of y^0.75 / s^3; rate-aided: [1/s^2])
  double delta{0.0};  ///< fal linear-zone half width [units of y]; nonlinear only
  double b0{1.0};     ///< input gain: y'' = f + b0 U [1]
  /// false: eq 23 (z(k+1) from y(k)); true: predict z(k) from z(k-1) and U(k-1), then correct
  /// it with y(k) (see the file comment).
  bool current_measurement{false};
};

/// Gao 2003 bandwidth parameterisation: (s + omega0)^3 = s^3 + 3w s^2 + 3w^2 s + w^3.
EsoParams linear_eso_from_bandwidth(double omega0_radps, double b0 = 1.0);

/// Rate-aided gains: the rate observer's poles at -omega0 (beta2 = 2 omega0, beta3 = omega0^2),
/// z1 pulled to the angle at angle_gain [1/s] (beta1).
EsoParams rate_aided_eso(double omega0_radps, double angle_gain_per_s, double b0 = 1.0);

/// Radius of the rate-aided observer's discrete error poles (predict, then correct with the
/// rate): the larger of |1 - h beta1| and the rate pair's, the eigenvalues of
/// (I - [h beta2, h^2 beta3]^T [1 0]) [[1, 1], [0, 1]] in the scaled error (e2, h e3). For
/// rate_aided_eso() gains the pair stays inside the unit circle while omega0 h < 2 sqrt 2 - 2.
double rate_aided_pole_radius(double beta1, double beta2, double beta3, double h_s);

/// Practitioners' rule for a forward-Euler linear ESO: keep omega0 * h <= ~0.5 (the observer's
/// discrete poles sit at 1 - omega0 h; beyond ~0.5 sampling dominates its behaviour).
constexpr double kPracticalMaxOmega0H = 0.5;

/// Radius of the forward-Euler linear ESO's error poles: the largest |eigenvalue| of
/// I + h [[-b1, 1, 0], [-b2, 0, 1], [-b3, 0, 0]]. < 1 means the discrete observer converges.
/// For bandwidth gains it equals |1 - omega0 h|. With current_measurement the error evolves as
/// (I - L C) A_pred instead (L = h beta, C = [1 0 0], A_pred the Euler prediction), which for
/// bandwidth gains stays < 1 only while omega0 h < 4 - 2 sqrt(3) = 0.536.
double linear_eso_pole_radius(double beta1, double beta2, double beta3, double h_s,
                              bool current_measurement = false);

/// Throws std::invalid_argument naming the field (`<path>.beta1`, `<path>.delta`, ...):
/// betas finite and > 0; b0 finite and > 0; h_s finite and > 0; nonlinear: delta finite and > 0;
/// linear: discrete pole radius < 1 (message states omega0*h and the ~0.5 rule); rate-aided:
/// its pole radius < 1 (it always corrects with the current measurements).
/// The NLESO is not stability-checked: the paper's gains are accepted although they
/// self-oscillate (defect 2 in the project notes; see the ESO unit test).
void validate(const EsoParams& p, double h_s, const std::string& path = "eso");

class ExtendedStateObserver {
 public:
  /// Takes validated parameters (not re-checked here).
  void configure(const EsoParams& p) noexcept { params_ = p; }
  /// z1 [units], z2 [units/s], z3 [units/s^2].
  void reset(double z1, double z2 = 0.0, double z3 = 0.0) noexcept {
    z1_ = z1;
    z2_ = z2;
    z3_ = z3;
  }
  /// One forward-Euler step of eq 23 with measurement y(k) and the control U(k) actually
  /// applied at step k, step h_s [s]. All right-hand sides use z(k).
  void update(double y, double u_applied, double h_s) noexcept;
  /// One step of the form the parameters choose, over h_s [s] with the applied U(k-1):
  /// eq 23 from y(k-1) = y_prev, or predict-correct with y(k) (and the rate y'(k) if
  /// rate-aided). The caller passes all three measurements; each form reads what it needs.
  void advance(double y_prev, double y, double rate, double u_applied, double h_s) noexcept;
  /// Prediction only, no measurement: z(k) from z(k-1) and U(k-1) over h_s [s] (z3 held).
  void predict(double u_applied, double h_s) noexcept;
  /// Current-measurement step: z(k) from z(k-1), the control U(k-1) applied over the step h_s [s]
  /// and the measurement y(k) taken at its end.
  void predict_correct(double y, double u_applied, double h_s) noexcept;
  /// Rate-aided step: z(k) from z(k-1) and U(k-1) over h_s [s], corrected with the angle y(k)
  /// [units] and the rate y'(k) [units/s] measured at its end.
  void predict_correct(double y, double rate, double u_applied, double h_s) noexcept;

  double z1() const noexcept { return z1_; }
  double z2() const noexcept { return z2_; }
  double z3() const noexcept { return z3_; }
  const EsoParams& params() const noexcept { return params_; }

 private:
  EsoParams params_{};
  double z1_{0.0};
  double z2_{0.0};
  double z3_{0.0};
};

}  // namespace heli::control
