#include "heli/control/td.hpp"

#include "heli/control/han.hpp"
#include "validate_util.hpp"

namespace heli::control {

void validate(const TdParams& p, const std::string& path) {
  detail::require_positive(detail::join(path, "r"), p.r);
  detail::require_positive(detail::join(path, "h_s"), p.h_s);
}

double TrackingDifferentiator::acceleration(double v0) const noexcept {
  return fhan(v1_ - v0, v2_, params_.r, params_.h_s);
}

void TrackingDifferentiator::update(double v0, double h_s) noexcept {
  advance(acceleration(v0), h_s);
}

void TrackingDifferentiator::advance(double accel, double h_s) noexcept {
  // Paper eq 11: both right-hand sides use the state at step k.
  v1_ += h_s * v2_;
  v2_ += h_s * accel;
}

}  // namespace heli::control
