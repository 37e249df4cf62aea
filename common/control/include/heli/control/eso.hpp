#pragma once
// Third-order extended state observers for a channel y'' = f + b0 U, where f (the "total
// disturbance": unmodelled dynamics, coupling, wind) is estimated as the extra state z3.
//  - kNonlinear: the paper's NLESO, eqs 15 and 23, with fal(e, 0.5, delta) and fal(e, 0.25, delta).
//  - kLinear: Gao 2003's linear ESO, gains from one bandwidth omega0 (all poles at -omega0).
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
};
/// The names of EsoType in configuration files (`eso.type`).
inline constexpr auto kEsoTypeNames = util::enum_names<EsoType>("linear", "nonlinear");

struct EsoParams {
  EsoType type{EsoType::kLinear};
  double beta1{0.0};  ///< [1/s]
  double beta2{0.0};  ///< [1/s^2] (nonlinear: units of y^0.5 / s^2)
  double beta3{0.0};  ///< [1/s^3] (nonlinear: units of y^0.75 / s^3)
  double delta{0.0};  ///< fal linear-zone half width [units of y]; nonlinear only
  double b0{1.0};     ///< input gain: y'' = f + b0 U [1]
  /// false: eq 23 (z(k+1) from y(k)); true: predict z(k) from z(k-1) and U(k-1), then correct
  /// it with y(k) (see the file comment).
  bool current_measurement{false};
};

/// Gao 2003 bandwidth parameterisation: (s + omega0)^3 = s^3 + 3w s^2 + 3w^2 s + w^3.
EsoParams linear_eso_from_bandwidth(double omega0_radps, double b0 = 1.0);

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
/// linear: discrete pole radius < 1 (message states omega0*h and the ~0.5 rule).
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
  /// Current-measurement step: z(k) from z(k-1), the control U(k-1) applied over the step h_s [s]
  /// and the measurement y(k) taken at its end.
  void predict_correct(double y, double u_applied, double h_s) noexcept;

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
