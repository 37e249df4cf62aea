#include "heli/control/eso.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "heli/control/han.hpp"
#include "validate_util.hpp"

namespace heli::control {
namespace {

// Exponents of the paper's NLESO, eq 15/23.
constexpr double kNlesoAlpha2 = 0.5;
constexpr double kNlesoAlpha3 = 0.25;

// The innovation terms that drive z2 and z3 for an error e = z1 - y: e itself (linear), or
// fal(e, 0.5, delta) and fal(e, 0.25, delta) (eq 15).
struct Innovation {
  double g2;
  double g3;
};
Innovation innovation(const EsoParams& p, double e) noexcept {
  if (p.type != EsoType::kNonlinear) return {e, e};
  return {fal(e, kNlesoAlpha2, p.delta), fal(e, kNlesoAlpha3, p.delta)};
}

}  // namespace

EsoParams linear_eso_from_bandwidth(double omega0_radps, double b0) {
  EsoParams p;
  p.type = EsoType::kLinear;
  p.beta1 = 3.0 * omega0_radps;
  p.beta2 = 3.0 * omega0_radps * omega0_radps;
  p.beta3 = omega0_radps * omega0_radps * omega0_radps;
  p.delta = 0.0;
  p.b0 = b0;
  return p;
}

EsoParams rate_aided_eso(double omega0_radps, double angle_gain_per_s, double b0) {
  EsoParams p;
  p.type = EsoType::kRateAided;
  p.beta1 = angle_gain_per_s;
  p.beta2 = 2.0 * omega0_radps;
  p.beta3 = omega0_radps * omega0_radps;
  p.b0 = b0;
  p.current_measurement = true;
  return p;
}

double rate_aided_pole_radius(double beta1, double beta2, double beta3, double h_s) {
  Eigen::Matrix2d rate = Eigen::Matrix2d::Identity();
  rate(0, 1) = 1.0;
  Eigen::Matrix2d correction = Eigen::Matrix2d::Identity();
  correction(0, 0) -= h_s * beta2;
  correction(1, 0) -= h_s * h_s * beta3;
  const Eigen::EigenSolver<Eigen::Matrix2d> solver(correction * rate, false);
  return std::max(std::fabs(1.0 - h_s * beta1), solver.eigenvalues().cwiseAbs().maxCoeff());
}

double linear_eso_pole_radius(double beta1, double beta2, double beta3, double h_s,
                              bool current_measurement) {
  // Estimation error e = z - x, written in the scaled error (e1, h e2, h^2 e3) so the entries
  // are dimensionless (h b1, h^2 b2, h^3 b3), which keeps the eigen solver accurate for the
  // triple pole of bandwidth gains. With the Euler prediction P = [[1, 1, 0], [0, 1, 1],
  // [0, 0, 1]] and the correction l [1 0 0], l = (h b1, h^2 b2, h^3 b3): eq 23 evolves the
  // error by P - l [1 0 0] (= I + h [[-b1, 1, 0], [-b2, 0, 1], [-b3, 0, 0]]), the
  // current-measurement form by (I - l [1 0 0]) P.
  Eigen::Matrix3d prediction = Eigen::Matrix3d::Identity();
  prediction(0, 1) = 1.0;
  prediction(1, 2) = 1.0;
  Eigen::Matrix3d correction = Eigen::Matrix3d::Zero();
  correction(0, 0) = h_s * beta1;
  correction(1, 0) = h_s * h_s * beta2;
  correction(2, 0) = h_s * h_s * h_s * beta3;
  const Eigen::Matrix3d a =
      current_measurement ? Eigen::Matrix3d((Eigen::Matrix3d::Identity() - correction) * prediction)
                          : Eigen::Matrix3d(prediction - correction);
  const Eigen::EigenSolver<Eigen::Matrix3d> solver(a, false);
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

void validate(const EsoParams& p, double h_s, const std::string& path) {
  using detail::join;
  detail::require_positive("h_s", h_s);
  detail::require_positive(join(path, "beta1"), p.beta1);
  detail::require_positive(join(path, "beta2"), p.beta2);
  detail::require_positive(join(path, "beta3"), p.beta3);
  detail::require_positive(join(path, "b0"), p.b0);
  if (p.type == EsoType::kNonlinear) {
    detail::require_positive(join(path, "delta"), p.delta);
    return;
  }
  if (p.type == EsoType::kRateAided) {
    const double radius = rate_aided_pole_radius(p.beta1, p.beta2, p.beta3, h_s);
    if (!(radius < 1.0)) {
      throw std::invalid_argument(
          join(path, "omega0") + ": got omega0*h = " + detail::show(std::sqrt(p.beta3) * h_s) +
          " and angle_gain*h = " + detail::show(p.beta1 * h_s) + " (h = " + detail::show(h_s) +
          " s), rate-aided ESO pole radius " + detail::show(radius) +
          ", accepted: pole radius < 1 (angle_gain*h < 2, omega0*h < 2 sqrt(2) - 2 = 0.828)");
    }
    return;
  }
  const double radius =
      linear_eso_pole_radius(p.beta1, p.beta2, p.beta3, h_s, p.current_measurement);
  if (!(radius < 1.0)) {
    // Report the equivalent bandwidth (beta1 = 3 omega0 for Gao's parameterisation). The
    // current-measurement form, with the same gains, is stable only up to omega0 h = 4 - 2 sqrt 3.
    const double omega0_h = p.beta1 / 3.0 * h_s;
    const char* limit =
        p.current_measurement
            ? "omega0*h < 4 - 2 sqrt(3) = 0.536 for bandwidth gains, current_measurement"
            : "omega0*h < 2 for bandwidth gains";
    throw std::invalid_argument(
        join(path, "omega0") + ": got omega0*h = " + detail::show(omega0_h) +
        " (omega0 = beta1/3 = " + detail::show(p.beta1 / 3.0) + " rad/s, h = " + detail::show(h_s) +
        " s), forward-Euler ESO pole radius " + detail::show(radius) +
        ", accepted: pole radius < 1 (" + limit + "); practical rule: keep omega0*h <= ~" +
        detail::show(kPracticalMaxOmega0H));
  }
}

void ExtendedStateObserver::update(double y, double u_applied, double h_s) noexcept {
  const double e = z1_ - y;
  const Innovation g = innovation(params_, e);
  // Eq 23: every right-hand side uses z(k); b0 = 1 reproduces the paper (b absorbed into U).
  const double z1_next = z1_ + h_s * (z2_ - params_.beta1 * e);
  const double z2_next = z2_ + h_s * (z3_ - params_.beta2 * g.g2 + params_.b0 * u_applied);
  const double z3_next = z3_ - h_s * params_.beta3 * g.g3;
  z1_ = z1_next;
  z2_ = z2_next;
  z3_ = z3_next;
}

void ExtendedStateObserver::advance(double y_prev, double y, double rate, double u_applied,
                                    double h_s) noexcept {
  if (params_.type == EsoType::kRateAided) {
    predict_correct(y, rate, u_applied, h_s);
  } else if (params_.current_measurement) {
    predict_correct(y, u_applied, h_s);
  } else {
    update(y_prev, u_applied, h_s);
  }
}

void ExtendedStateObserver::predict(double u_applied, double h_s) noexcept {
  z1_ += h_s * z2_;
  z2_ += h_s * (z3_ + params_.b0 * u_applied);
}

void ExtendedStateObserver::predict_correct(double y, double rate, double u_applied,
                                            double h_s) noexcept {
  const double z1_pred = z1_ + h_s * z2_;
  const double z2_pred = z2_ + h_s * (z3_ + params_.b0 * u_applied);
  const double e_rate = z2_pred - rate;
  z1_ = z1_pred - h_s * params_.beta1 * (z1_pred - y);
  z2_ = z2_pred - h_s * params_.beta2 * e_rate;
  z3_ = z3_ - h_s * params_.beta3 * e_rate;
}

void ExtendedStateObserver::predict_correct(double y, double u_applied, double h_s) noexcept {
  const double z1_pred = z1_ + h_s * z2_;
  const double z2_pred = z2_ + h_s * (z3_ + params_.b0 * u_applied);
  const double e = z1_pred - y;
  const Innovation g = innovation(params_, e);
  z1_ = z1_pred - h_s * params_.beta1 * e;
  z2_ = z2_pred - h_s * params_.beta2 * g.g2;
  z3_ = z3_ - h_s * params_.beta3 * g.g3;
}

}  // namespace heli::control
