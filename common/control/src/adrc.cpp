#include "heli/control/adrc.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "validate_util.hpp"

namespace heli::control {
namespace {

void validate_rotor_options(const AdrcParams& p) {
  if (p.keep_rotor_damping && !p.rotor_rate_compensation) {
    throw std::invalid_argument(
        "keep_rotor_damping: got true with rotor_rate_compensation false, accepted: true only "
        "with rotor_rate_compensation: true (it changes which body rate the compensation uses)");
  }
}

bool age_acceptable(double age_s) noexcept {
  return std::isfinite(age_s) && age_s >= 0.0;
}

/// A measurement's age in whole controller steps, rounded, saturated at the compensated limit.
std::int64_t delay_steps(double age_s, double h_s) noexcept {
  const double steps =
      std::min(std::round(age_s / h_s), static_cast<double>(kMaxCompensatedDelaySteps));
  return static_cast<std::int64_t>(steps);
}

}  // namespace

bool uses_body_rates(const AdrcParams& p) noexcept {
  return p.rotor_rate_compensation || p.roll.eso.type == EsoType::kRateAided ||
         p.pitch.eso.type == EsoType::kRateAided || p.yaw.eso.type == EsoType::kRateAided;
}

bool uses_measurement_age(const AdrcParams& p) noexcept {
  return p.roll.delay_compensation || p.pitch.delay_compensation || p.yaw.delay_compensation;
}

void validate(const AdrcParams& p) {
  detail::require_positive("h_s", p.h_s);
  validate(p.roll, p.h_s, "roll");
  validate(p.pitch, p.h_s, "pitch");
  validate(p.yaw, p.h_s, "yaw");
  validate_rotor_options(p);
}

void ThreeChannelAdrc::configure(const AdrcParams& p, const NominalModel& m, const InputLimits& l) {
  detail::require_positive("h_s", p.h_s);
  validate_rotor_options(p);
  validate(m);
  validate(l);
  require_trim_inside(m, l);
  // Each channel validates its own parameters as it takes them (once: the ESO's pole check
  // solves an eigenproblem); copies first, so a rejected channel leaves this controller as it was.
  std::array<AdrcChannel, 3> channels = channels_;
  channels[0].configure(p.roll, p.h_s, "roll");
  channels[1].configure(p.pitch, p.h_s, "pitch");
  channels[2].configure(p.yaw, p.h_s, "yaw");
  channels_ = channels;
  params_ = p;
  uses_rates_ = uses_body_rates(p);
  uses_age_ = uses_measurement_age(p);
  model_ = m;
  limits_ = l;
  // G(x) = W(phi, theta) * diag(I)^-1 * B; the attitude-independent factor and its inverse are
  // computed once, so a step costs two 3x3 products instead of a general inverse.
  moment_map_ = m.inertia_kgm2.cwiseInverse().asDiagonal() * m.control_moment_nm_per_rad;
  moment_map_inv_ = m.control_moment_nm_per_rad.inverse() * m.inertia_kgm2.asDiagonal();
  rejected_ = 0;
  reset(Euler{});
}

void ThreeChannelAdrc::reset(const Euler& measured) noexcept {
  channels_[0].reset(measured.roll_rad);
  channels_[1].reset(measured.pitch_rad);
  channels_[2].reset(measured.yaw_rad);
  yaw_.reset(measured.yaw_rad);
  last_output_ = ControllerOutput{};
  last_output_.u_rad = model_.trim_input_rad;
  last_output_.collective_rad = model_.trim_collective_rad;
  for (std::size_t i = 0; i < 3; ++i) last_output_.channel[i] = channels_[i].telemetry();
  last_output_.input_valid = false;
  last_output_.saturated = false;
}

ControllerOutput ThreeChannelAdrc::reject() noexcept {
  ++rejected_;
  ControllerOutput out = last_output_;
  out.input_valid = false;
  return out;
}

ControllerOutput ThreeChannelAdrc::update(const ControllerInput& in) noexcept {
  const double h = params_.h_s;
  if (!finite(in.reference) || !finite(in.measured) || !step_acceptable(in.dt_s, h) ||
      (uses_rates_ && !in.measured_rates_radps.allFinite()) ||
      (uses_age_ && !(age_acceptable(in.attitude_age_s) && age_acceptable(in.rate_age_s)))) {
    return reject();
  }
  // Eq 24 needs G^-1 = (W M)^-1 = M^-1 E with E = W^-1 the body-rate matrix; W, and with it
  // the Euler-angle model of eqs 8-10, is singular at pitch = +-90 deg.
  Mat3 w;
  Mat3 e;
  heli::math::euler_rate_matrices(in.measured.roll_rad, in.measured.pitch_rad, w, e);
  if (euler_singular(e)) return reject();
  const Mat3 g = w * moment_map_;
  const Mat3 g_inv = moment_map_inv_ * e;

  // Continuous yaw, and the reference as the shortest angle from the measurement, so a crossing
  // of +-pi by either signal is a small step for the TD and the ESO.
  const double yaw_rad = yaw_.update(in.measured.yaw_rad);
  const double yaw_ref_rad =
      yaw_rad + heli::math::wrap_pi(in.reference.yaw_rad - in.measured.yaw_rad);

  // The measured Euler-angle rates, eta' = W omega, for rate-aided ESOs.
  const Vec3 eta_dot = uses_rates_ ? Vec3(w * in.measured_rates_radps) : Vec3::Zero();
  // A rate-aided channel's observer lives on the gyro's time, the others on the attitude's.
  const std::int64_t rate_delay = uses_age_ ? delay_steps(in.rate_age_s, h) : 0;
  const std::int64_t attitude_delay = uses_age_ ? delay_steps(in.attitude_age_s, h) : 0;
  const auto delay = [&](std::size_t i) {
    return channels_[i].params().eso.type == EsoType::kRateAided ? rate_delay : attitude_delay;
  };
  const Vec3 u_channels(channels_[0].update(in.reference.roll_rad, in.measured.roll_rad, in.dt_s,
                                            eta_dot(0), delay(0)),
                        channels_[1].update(in.reference.pitch_rad, in.measured.pitch_rad, in.dt_s,
                                            eta_dot(1), delay(1)),
                        channels_[2].update(yaw_ref_rad, yaw_rad, in.dt_s, eta_dot(2), delay(2)));

  // Eq 24 about trim (plus the nominal rotor-rate term when enabled), then the actuator limits.
  // u_rate: the cyclic that cancels the flap-back of the measured rates (what the ESOs are told
  // acts); u_rate_cmd: what is commanded, the same unless the rotor's damping is kept.
  Vec3 u_rate = Vec3::Zero();
  Vec3 u_rate_cmd = Vec3::Zero();
  if (params_.rotor_rate_compensation) {
    // Body-rate derivative from the ESOs' Euler-angle accelerations (omega_dot ~ W^-1 eta_ddot,
    // the W_dot omega term neglected as in G), to lead the servo lag.
    const Vec3 eta_ddot(channels_[0].acceleration_estimate(), channels_[1].acceleration_estimate(),
                        channels_[2].acceleration_estimate());
    const Vec3 omega_pred = in.measured_rates_radps + model_.rate_lead_s * (e * eta_ddot);
    u_rate = model_.rate_to_input_rad_per_radps * omega_pred;
    u_rate_cmd = u_rate;
    if (params_.keep_rotor_damping) {
      const Vec3 eta_dot_ref(channels_[0].reference_rate(), channels_[1].reference_rate(),
                             channels_[2].reference_rate());
      const Vec3 eta_ddot_ref(channels_[0].reference_acceleration(),
                              channels_[1].reference_acceleration(),
                              channels_[2].reference_acceleration());
      u_rate_cmd = model_.rate_to_input_rad_per_radps *
                   (e * (eta_dot_ref + model_.rate_lead_s * eta_ddot_ref));
    }
  }
  const Vec3 du = g_inv * u_channels;
  const Vec3 u_cmd = model_.trim_input_rad + u_rate_cmd + du;
  const Vec3 u_sat = u_cmd.cwiseMax(limits_.min_rad).cwiseMin(limits_.max_rad);
  const Vec3 u_applied = g * (u_sat - model_.trim_input_rad - u_rate);

  ControllerOutput out;
  out.saturated = (u_sat.array() != u_cmd.array()).any();
  for (std::size_t i = 0; i < 3; ++i) {
    const int ii = static_cast<int>(i);
    channels_[i].observe_applied(u_applied(ii));
    out.channel[i] = channels_[i].telemetry();
    if (std::fabs(out.channel[i].u0 - out.channel[i].disturbance_est) /
            channels_[i].params().eso.b0 >
        channels_[i].params().u_limit) {
      out.saturated = true;
    }
  }
  out.u_rad = u_sat;
  out.collective_rad = model_.trim_collective_rad;
  out.input_valid = true;
  last_output_ = out;
  return out;
}

}  // namespace heli::control
