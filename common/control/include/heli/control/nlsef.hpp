#pragma once
// State error feedback, paper eq 18 (three forms), producing U0 for the compensated channel
// e1'' ~= U0 (eq 23: U = U0 - z3).
//
// Error convention: e1 = v1 - z1, e2 = v2 - z2 (reference minus estimate), so that a positive
// U0 pushes z towards v. The paper (eq 23) writes e = z - v together with U0 = -fhan(e1, e2, r1,
// h1) and U0 = beta1 e1 + beta2 e2: with that error sign all three forms are positive feedback
// and the loop diverges (defect 1 in the project notes). This code uses the stabilising sign;
// literal_paper_sign = true reproduces the paper literally, only to demonstrate the divergence.
#include <string>

#include "heli/util/enum_names.hpp"

namespace heli::control {

enum class NlsefType {
  kLinear,  ///< U0 = kp e1 + kd e2 (eq 18 first form; Gao 2003: kp = wc^2, kd = 2 wc)
  kFal,     ///< U0 = kp fal(e1, alpha1, delta) + kd fal(e2, alpha2, delta), 0 < alpha1 < 1 < alpha2
  kFhan,    ///< U0 = -fhan(e1, c e2, r1, h1), e = v - z (Han 2009; eq 18 with the stabilising sign)
};

/// The names of NlsefType in configuration files (`nlsef.type`).
inline constexpr auto kNlsefTypeNames = util::enum_names<NlsefType>("linear", "fal", "fhan");

struct NlsefParams {
  NlsefType type{NlsefType::kLinear};
  double kp{0.0};      ///< [1/s^2] (kFal: units^(1-alpha1)/s^2)
  double kd{0.0};      ///< [1/s]   (kFal: units^(1-alpha2)/s^2 * s^alpha2)
  double alpha1{0.0};  ///< kFal exponent on e1, in (0, 1)
  double alpha2{0.0};  ///< kFal exponent on e2, > 1
  double delta{0.0};   ///< kFal linear-zone half width [units of e]
  double r1{0.0};      ///< kFhan output bound [units/s^2]
  double h1_s{0.0};    ///< kFhan precision factor [s]: near e = 0 acts like kp ~ 1/h1^2, kd ~ 2c/h1
  double c{1.0};       ///< kFhan damping factor on e2 [1]
  bool literal_paper_sign{false};  ///< true: eq 23 exactly as printed (diverges; tests only)
};

/// Throws std::invalid_argument naming `<path>.<field>` for the fields the chosen form uses:
/// kLinear kp, kd > 0; kFal kp, kd, delta > 0 and 0 < alpha1 < 1 < alpha2; kFhan r1, h1_s, c > 0.
void validate(const NlsefParams& p, const std::string& path = "nlsef");

/// U0 [units/s^2] for errors e1 = v1 - z1 [units], e2 = v2 - z2 [units/s].
double nlsef(const NlsefParams& p, double e1, double e2) noexcept;

}  // namespace heli::control
