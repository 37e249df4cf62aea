#include "heli/control/controller_io.hpp"

#include <cmath>
#include <string>

#include "validate_util.hpp"

namespace heli::control {
namespace {

// validate(NominalModel) treats a control-moment matrix B as singular when
// |det B| <= kMinRelDet * (max |B_ij|)^3 (scale-free, so N·m/rad of any size is judged alike).
constexpr double kMinRelDet = 1e-9;
bool invert(const Mat3& g, Mat3& g_inv) noexcept {
  if (!g.allFinite()) return false;
  const double scale = g.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) return false;
  bool ok = false;
  double det = 0.0;
  g.computeInverseAndDetWithCheck(g_inv, det, ok, kMinRelDet * scale * scale * scale);
  return ok && g_inv.allFinite();
}

}  // namespace

void validate(const NominalModel& m) {
  for (int i = 0; i < 3; ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    detail::require_positive("nominal.inertia_kgm2" + idx, m.inertia_kgm2(i));
    detail::require_finite("nominal.trim_input_rad" + idx, m.trim_input_rad(i));
    for (int j = 0; j < 3; ++j) {
      detail::require_finite(
          "nominal.control_moment_nm_per_rad(" + std::to_string(i) + "," + std::to_string(j) + ")",
          m.control_moment_nm_per_rad(i, j));
    }
  }
  detail::require_finite("nominal.trim_collective_rad", m.trim_collective_rad);
  detail::require_non_negative("nominal.rate_lead_s", m.rate_lead_s);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      detail::require_finite("nominal.rate_to_input_rad_per_radps(" + std::to_string(i) + "," +
                                 std::to_string(j) + ")",
                             m.rate_to_input_rad_per_radps(i, j));
    }
  }
  Mat3 inv;
  if (!invert(m.control_moment_nm_per_rad, inv)) {
    detail::fail("nominal.control_moment_nm_per_rad", m.control_moment_nm_per_rad.determinant(),
                 "an invertible matrix (the value shown is its determinant); eq 24 needs G^-1");
  }
}

void validate(const InputLimits& l) {
  for (int i = 0; i < 3; ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    detail::require_finite("limits.min_rad" + idx, l.min_rad(i));
    detail::require_finite("limits.max_rad" + idx, l.max_rad(i));
    if (!(l.max_rad(i) > l.min_rad(i))) {
      detail::fail("limits.max_rad" + idx, l.max_rad(i),
                   "> limits.min_rad" + idx + " = " + detail::show(l.min_rad(i)));
    }
  }
}

Mat3 decoupling_matrix(const NominalModel& m, double roll_rad, double pitch_rad) noexcept {
  const Mat3 w = heli::math::euler_rate_matrix(roll_rad, pitch_rad);
  return w * m.inertia_kgm2.cwiseInverse().asDiagonal() * m.control_moment_nm_per_rad;
}

void require_trim_inside(const NominalModel& m, const InputLimits& l) {
  for (int i = 0; i < 3; ++i) {
    if (m.trim_input_rad(i) < l.min_rad(i) || m.trim_input_rad(i) > l.max_rad(i)) {
      const std::string idx = "[" + std::to_string(i) + "]";
      detail::fail(
          "nominal.trim_input_rad" + idx, m.trim_input_rad(i),
          "inside limits [" + detail::show(l.min_rad(i)) + ", " + detail::show(l.max_rad(i)) + "]");
    }
  }
}

}  // namespace heli::control
