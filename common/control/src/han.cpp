#include "heli/control/han.hpp"

#include <cmath>

namespace heli::control {

double fhan(double x1, double x2, double r, double h) noexcept {
  // Paper eq 12 term by term. d is the velocity change one step of full acceleration gives,
  // d0 the position change; inside |y| <= d0 the state can be stopped within one step.
  const double d = r * h;
  const double d0 = h * d;
  const double y = x1 + h * x2;  // position one step ahead
  const double a0 = std::sqrt(d * d + 8.0 * r * std::fabs(y));
  const double a = std::fabs(y) > d0 ? x2 + 0.5 * (a0 - d) * sign(y) : x2 + y / h;
  return std::fabs(a) > d ? -r * sign(a) : -r * a / d;
}

double fal(double e, double alpha, double delta) noexcept {
  const double abs_e = std::fabs(e);
  if (abs_e <= delta) return e / std::pow(delta, 1.0 - alpha);
  return std::pow(abs_e, alpha) * sign(e);
}

}  // namespace heli::control
