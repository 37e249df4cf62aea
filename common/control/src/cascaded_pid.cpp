#include "heli/control/cascaded_pid.hpp"

#include <algorithm>
#include <cmath>

#include "validate_util.hpp"

namespace heli::control {
namespace {

void validate_axis(const AxisPidParams& a, double h_s, const std::string& path) {
  detail::require_positive(detail::join(path, "angle_p"), a.angle_p);
  detail::require_positive(detail::join(path, "rate_limit_radps"), a.rate_limit_radps);
  validate(a.rate, h_s, detail::join(path, "rate"));
}

}  // namespace

void validate(const RatePidParams& p, double h_s, const std::string& path) {
  detail::require_positive("h_s", h_s);
  detail::require_non_negative(detail::join(path, "kp"), p.kp);
  detail::require_non_negative(detail::join(path, "ki"), p.ki);
  detail::require_non_negative(detail::join(path, "kd"), p.kd);
  detail::require_non_negative(detail::join(path, "kff"), p.kff);
  detail::require_non_negative(detail::join(path, "i_limit_rad"), p.i_limit_rad);
  const double nyquist_hz = 0.5 / h_s;
  if (!std::isfinite(p.d_cutoff_hz) || !(p.d_cutoff_hz > 0.0) || !(p.d_cutoff_hz < nyquist_hz)) {
    detail::fail(detail::join(path, "d_cutoff_hz"), p.d_cutoff_hz,
                 "> 0 and below the Nyquist rate 1/(2 h) = " + detail::show(nyquist_hz) + " Hz");
  }
}

void validate(const CascadedPidParams& p) {
  detail::require_positive("h_s", p.h_s);
  validate_axis(p.roll, p.h_s, "roll");
  validate_axis(p.pitch, p.h_s, "pitch");
  validate_axis(p.yaw, p.h_s, "yaw");
}

void RatePid::configure(const RatePidParams& p, double h_s, const std::string& path) {
  validate(p, h_s, path);
  params_ = p;
  tau_s_ = 1.0 / (2.0 * heli::math::kPi * p.d_cutoff_hz);
  reset(0.0);
}

void RatePid::reset(double measured_radps) noexcept {
  integrator_rad_ = 0.0;
  derivative_ = 0.0;
  previous_radps_ = measured_radps;
  last_output_rad_ = 0.0;
}

double RatePid::update(double setpoint_radps, double measured_radps, double dt_s,
                       int saturation) noexcept {
  // A zero or non-finite step would turn the derivative (and then every state) into inf/NaN for
  // good: such a call holds the last output and changes nothing.
  if (!std::isfinite(setpoint_radps) || !std::isfinite(measured_radps) || !std::isfinite(dt_s) ||
      dt_s <= 0.0) {
    return last_output_rad_;
  }
  const double error = setpoint_radps - measured_radps;
  // Anti-windup: no integration towards a limit the actuator already sits at (PX4
  // mc_rate_control's saturation flags); integration away from it is allowed.
  const bool pushes_into_limit = (saturation > 0 && error > 0.0) || (saturation < 0 && error < 0.0);
  if (!pushes_into_limit) {
    integrator_rad_ += params_.ki * error * dt_s;
    integrator_rad_ = std::clamp(integrator_rad_, -params_.i_limit_rad, params_.i_limit_rad);
  }
  // First-order low-pass of the measured rate's derivative (ArduPilot's D filter),
  // alpha = dt / (dt + tau) (backward Euler of tau d' + d = raw).
  const double raw = (measured_radps - previous_radps_) / dt_s;
  previous_radps_ = measured_radps;
  derivative_ += dt_s / (dt_s + tau_s_) * (raw - derivative_);
  last_output_rad_ = params_.kp * error + integrator_rad_ - params_.kd * derivative_ +
                     params_.kff * setpoint_radps;
  return last_output_rad_;
}

void CascadedPid::configure(const CascadedPidParams& p, const NominalModel& m,
                            const InputLimits& l) {
  validate(p);
  validate(m);
  validate(l);
  require_trim_inside(m, l);
  const std::array<const char*, 3> names{"roll", "pitch", "yaw"};
  for (std::size_t a = 0; a < 3; ++a) {
    const int col = kAxisInput[a];
    const double b = m.control_moment_nm_per_rad(static_cast<int>(a), col);
    if (!(std::fabs(b) > 0.0)) {
      detail::fail("nominal.control_moment_nm_per_rad(" + std::to_string(a) + "," +
                       std::to_string(col) + ")",
                   b, std::string("non-zero: the ") + names[a] + " PID drives this input alone");
    }
    sign_[a] = b > 0.0 ? 1.0 : -1.0;
  }
  params_ = p;
  model_ = m;
  limits_ = l;
  // The attitude-independent factor of G = W diag(I)^-1 B, once; update() multiplies by W.
  moment_map_ = m.inertia_kgm2.cwiseInverse().asDiagonal() * m.control_moment_nm_per_rad;
  axes_ = {p.roll, p.pitch, p.yaw};
  for (std::size_t a = 0; a < 3; ++a) {
    rate_[a].configure(axes_[a].rate, p.h_s, std::string(names[a]) + ".rate");
  }
  rejected_ = 0;
  reset(Euler{});
}

void CascadedPid::reset(const Euler& measured) noexcept {
  for (auto& r : rate_) r.reset(0.0);
  saturation_ = {0, 0, 0};
  yaw_.reset(measured.yaw_rad);
  last_output_ = ControllerOutput{};
  last_output_.u_rad = model_.trim_input_rad;
  last_output_.collective_rad = model_.trim_collective_rad;
  const std::array<double, 3> angles{measured.roll_rad, measured.pitch_rad, measured.yaw_rad};
  for (std::size_t a = 0; a < 3; ++a) {
    last_output_.channel[a].ref_shaped = angles[a];
    last_output_.channel[a].angle_est = angles[a];
  }
  last_output_.input_valid = false;
}

ControllerOutput CascadedPid::reject() noexcept {
  ++rejected_;
  ControllerOutput out = last_output_;
  out.input_valid = false;
  return out;
}

ControllerOutput CascadedPid::update(const ControllerInput& in) noexcept {
  const double h = params_.h_s;
  if (!finite(in.reference) || !finite(in.measured) || !in.measured_rates_radps.allFinite() ||
      !step_acceptable(in.dt_s, h)) {
    return reject();
  }
  Mat3 w;
  Mat3 e;
  heli::math::euler_rate_matrices(in.measured.roll_rad, in.measured.pitch_rad, w, e);
  if (euler_singular(e)) return reject();

  const double yaw_rad = yaw_.update(in.measured.yaw_rad);
  const Vec3 angle_error(in.reference.roll_rad - in.measured.roll_rad,
                         in.reference.pitch_rad - in.measured.pitch_rad,
                         heli::math::wrap_pi(in.reference.yaw_rad - in.measured.yaw_rad));
  const Vec3 euler_rate_sp(axes_[0].angle_p * angle_error(0), axes_[1].angle_p * angle_error(1),
                           axes_[2].angle_p * angle_error(2));
  // The angle loop commands Euler-angle rates; the rate loop flies body rates (eqs 8-10).
  Vec3 body_rate_sp = e * euler_rate_sp;
  for (int a = 0; a < 3; ++a) {
    const double lim = axes_[static_cast<std::size_t>(a)].rate_limit_radps;
    body_rate_sp(a) = std::clamp(body_rate_sp(a), -lim, lim);
  }

  Vec3 du = Vec3::Zero();
  for (std::size_t a = 0; a < 3; ++a) {
    const int ai = static_cast<int>(a);
    const double out =
        rate_[a].update(body_rate_sp(ai), in.measured_rates_radps(ai), in.dt_s, saturation_[a]);
    du(kAxisInput[a]) = sign_[a] * out;
  }
  const Vec3 u_cmd = model_.trim_input_rad + du;
  const Vec3 u_sat = u_cmd.cwiseMax(limits_.min_rad).cwiseMin(limits_.max_rad);

  ControllerOutput result;
  result.saturated = (u_sat.array() != u_cmd.array()).any();
  for (std::size_t a = 0; a < 3; ++a) {
    const int col = kAxisInput[a];
    const int at_limit = u_cmd(col) > u_sat(col) ? 1 : (u_cmd(col) < u_sat(col) ? -1 : 0);
    saturation_[a] = at_limit * static_cast<int>(sign_[a]);
  }
  const Mat3 g = w * moment_map_;
  const Vec3 acc_cmd = g * du;
  const Vec3 acc_applied = g * (u_sat - model_.trim_input_rad);
  const Vec3 euler_rate = w * in.measured_rates_radps;
  const std::array<double, 3> ref{in.reference.roll_rad, in.reference.pitch_rad,
                                  yaw_rad + angle_error(2)};
  const std::array<double, 3> meas{in.measured.roll_rad, in.measured.pitch_rad, yaw_rad};
  for (std::size_t a = 0; a < 3; ++a) {
    const int ai = static_cast<int>(a);
    ChannelTelemetry& t = result.channel[a];
    t.ref_shaped = ref[a];
    t.ref_shaped_rate = euler_rate_sp(ai);
    t.angle_est = meas[a];
    t.rate_est = euler_rate(ai);
    t.disturbance_est = 0.0;
    t.u0 = acc_cmd(ai);
    t.u = acc_applied(ai);
  }
  result.u_rad = u_sat;
  result.collective_rad = model_.trim_collective_rad;
  result.input_valid = true;
  last_output_ = result;
  return result;
}

}  // namespace heli::control
