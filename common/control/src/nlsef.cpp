#include "heli/control/nlsef.hpp"

#include "heli/control/han.hpp"
#include "validate_util.hpp"

namespace heli::control {

namespace {
// fal(e, alpha2) = |e|^alpha2 underflows to 0 for any useful |e| < 1 long before this.
constexpr double kMaxFalAlpha2 = 1e3;
}  // namespace

void validate(const NlsefParams& p, const std::string& path) {
  using detail::join;
  switch (p.type) {
    case NlsefType::kLinear:
      detail::require_positive(join(path, "kp"), p.kp);
      detail::require_positive(join(path, "kd"), p.kd);
      break;
    case NlsefType::kFal:
      detail::require_positive(join(path, "kp"), p.kp);
      detail::require_positive(join(path, "kd"), p.kd);
      detail::require_positive(join(path, "delta"), p.delta);
      // Eq 18 requires 0 < alpha1 < 1 < alpha2.
      if (!(p.alpha1 > 0.0 && p.alpha1 < 1.0)) {
        detail::fail(join(path, "alpha1"), p.alpha1, "0 < alpha1 < 1 (paper eq 18)");
      }
      if (!(p.alpha2 > 1.0) || p.alpha2 > kMaxFalAlpha2) {
        detail::fail(join(path, "alpha2"), p.alpha2, "1 < alpha2 <= 1000 (paper eq 18)");
      }
      break;
    case NlsefType::kFhan:
      detail::require_positive(join(path, "r1"), p.r1);
      detail::require_positive(join(path, "h1_s"), p.h1_s);
      detail::require_positive(join(path, "c"), p.c);
      break;
  }
}

double nlsef(const NlsefParams& p, double e1, double e2) noexcept {
  // All three forms are odd in (e1, e2), so the literal paper law (errors z - v) is the
  // corrected law evaluated at the negated errors: positive feedback.
  if (p.literal_paper_sign) {
    e1 = -e1;
    e2 = -e2;
  }
  switch (p.type) {
    case NlsefType::kLinear:
      return p.kp * e1 + p.kd * e2;
    case NlsefType::kFal:
      return p.kp * fal(e1, p.alpha1, p.delta) + p.kd * fal(e2, p.alpha2, p.delta);
    case NlsefType::kFhan:
      // fhan(x1, x2, r, h) drives x1 -> 0 for x1'' = u (eq 12). Here x1 = z1 - v1 = -e1 obeys
      // x1'' ~= U0, so U0 = fhan(-e1, -c e2) = -fhan(e1, c e2) (fhan is odd): Han 2009's
      // u0 = -fhan(e1, c e2, r, h1) with e1 = v1 - z1, the stabilising reading of eq 18.
      return -fhan(e1, p.c * e2, p.r1, p.h1_s);
  }
  return 0.0;
}

}  // namespace heli::control
