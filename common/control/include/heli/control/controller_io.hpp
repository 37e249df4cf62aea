#pragma once
// What every attitude controller of heli_control takes and gives (ThreeChannelAdrc and the
// baselines it is compared with): the same nominal model, the same actuator limits, the same
// measured input and the same output, so the closed loop and the controller service can fly
// any of them unchanged.
#include <array>
#include <cmath>

#include "heli/math/rotation.hpp"

namespace heli::control {

using heli::math::Euler;
using heli::math::Mat3;
using heli::math::Vec3;

/// The controller's own model of the helicopter about hover.
struct NominalModel {
  Vec3 inertia_kgm2{Vec3::Ones()};  ///< Ixx, Iyy, Izz [kg·m^2]
  /// d[L, M, N]/du [N·m/rad]: rows roll/pitch/yaw moment, columns [pedal, lon_cyclic, lat_cyclic].
  Mat3 control_moment_nm_per_rad{Mat3::Identity()};
  Vec3 trim_input_rad{Vec3::Zero()};  ///< [pedal, lon, lat] at hover trim [rad]
  double trim_collective_rad{0.0};    ///< passed through: the collective holds hover [rad]
  /// Input [rad] per body rate [rad/s] that cancels the rotor's flap-back from body rates:
  /// the tip-path plane lags the fuselage (Gavrilets 2001: a1s' = -q - a1s/tau_e + A_lon lon/tau_e,
  /// b1s' = -p - b1s/tau_e + B_lat lat/tau_e), so a rate p tilts the disc by -tau_e p and
  /// the rotor acts as a strong rate damper. Rows [pedal, lon, lat], columns [p, q, r].
  Mat3 rate_to_input_rad_per_radps{Mat3::Zero()};
  /// Servo time constant [s]: the rate term is applied to the rate predicted this far ahead
  /// (omega + lead * omega_dot, omega_dot from the ESO), since the servo delays it by that much.
  double rate_lead_s{0.0};
};

/// Actuator limits [rad], order [pedal, lon, lat].
struct InputLimits {
  Vec3 min_rad{Vec3::Constant(-1.0)};
  Vec3 max_rad{Vec3::Constant(1.0)};
};

/// Names `nominal.inertia_kgm2[1]`, `nominal.control_moment_nm_per_rad`, ...: inertias finite > 0,
/// all entries finite, B (hence G at level attitude) invertible.
void validate(const NominalModel& m);
/// Names `limits.min_rad[0]`, ...: finite, min < max.
void validate(const InputLimits& l);
/// Names `nominal.trim_input_rad[i]`: the trim input must lie inside the limits.
void require_trim_inside(const NominalModel& m, const InputLimits& l);

/// The decoupling matrix G(x) = W(roll, pitch) diag(I)^-1 B [rad/s^2 per rad of input] (eq 24).
Mat3 decoupling_matrix(const NominalModel& m, double roll_rad, double pitch_rad) noexcept;

struct ControllerInput {
  Euler reference{};  ///< wanted attitude [rad]
  Euler measured{};   ///< measured attitude [rad]; yaw may wrap at +-pi
  /// Body rates p, q, r [rad/s] (gyro); checked only by controllers that use them. Zero, not
  /// Eigen's uninitialised default, when not given.
  Vec3 measured_rates_radps{Vec3::Zero()};
  double dt_s{0.0};  ///< time since the previous update [s]
  /// How old the measurements are [s]: the time from when each was taken to this update
  /// (sensor latency, transport, a held value's age). Read only by controllers that compensate
  /// the delay; they reject non-finite or negative ages.
  double attitude_age_s{0.0};
  double rate_age_s{0.0};
};

/// One channel's internal signals, for recording and plots, named for what they mean to any
/// controller. The ADRC's sources are given (TD v1, v2; ESO z1, z2, z3; NLSEF U0); a controller
/// without a TD or an ESO states in its header what it puts here instead.
struct ChannelTelemetry {
  double ref_shaped{0.0};       ///< the reference the channel tracks (ADRC: TD v1) [rad]
  double ref_shaped_rate{0.0};  ///< its rate (ADRC: TD v2) [rad/s]
  double angle_est{0.0};        ///< the controller's angle estimate (ADRC: ESO z1) [rad]
  double rate_est{0.0};         ///< its rate estimate (ADRC: ESO z2) [rad/s]
  double disturbance_est{0.0};  ///< total-disturbance estimate (ADRC: ESO z3) [rad/s^2]
  double u0{0.0};  ///< feedback law output (ADRC: NLSEF U0, plus the TD acceleration if
                   ///< reference_feedforward) [rad/s^2]
  double u{0.0};   ///< channel command after the u_limit clamp [rad/s^2]
};

struct ControllerOutput {
  Vec3 u_rad{Vec3::Zero()};                   ///< [pedal, lon, lat] after saturation [rad]
  double collective_rad{0.0};                 ///< trim collective [rad]
  std::array<ChannelTelemetry, 3> channel{};  ///< roll, pitch, yaw
  bool input_valid{false};  ///< false: input rejected, this is the last valid output held
  bool saturated{false};    ///< an input limit (or a channel's own clamp) acted this step
};

/// dt_s accepted when |dt_s - h_s| <= kDtRelTolerance * h_s: the discrete gains (fhan's h, the
/// ESO's pole radius, the PID's filter) are designed for h_s; a larger deviation means a missed
/// or doubled tick.
constexpr double kDtRelTolerance = 0.5;

/// |cos(pitch)| below this (pitch within ~1e-4 rad of +-90 deg) is rejected by every
/// controller: there the Euler angles of eqs 8-10 are singular.
constexpr double kMinCosPitch = 1e-4;

/// True if all three angles are finite.
inline bool finite(const Euler& e) noexcept {
  return std::isfinite(e.roll_rad) && std::isfinite(e.pitch_rad) && std::isfinite(e.yaw_rad);
}

/// True if dt_s [s] is a usable step for gains designed at h_s [s] (see kDtRelTolerance).
inline bool step_acceptable(double dt_s, double h_s) noexcept {
  return std::isfinite(dt_s) && dt_s > 0.0 && std::fabs(dt_s - h_s) <= kDtRelTolerance * h_s;
}

/// True if the body-rate matrix E = W^-1 (eqs 8-10) belongs to a pitch within kMinCosPitch of
/// +-90 deg, where the Euler-angle model is singular. cos^2(pitch) = E(1,2)^2 + E(2,2)^2,
/// without another cosine.
inline bool euler_singular(const Mat3& e) noexcept {
  return e(1, 2) * e(1, 2) + e(2, 2) * e(2, 2) < kMinCosPitch * kMinCosPitch;
}

/// The measured yaw made continuous across +-pi: each measurement adds its shortest-angle
/// change, so a crossing of +-pi is a small step for a controller's filters and integrators.
class ContinuousYaw {
 public:
  void reset(double measured_rad) noexcept {
    previous_rad_ = measured_rad;
    unwrapped_rad_ = measured_rad;
  }
  /// Takes the new measurement [rad]; returns the continuous yaw [rad].
  double update(double measured_rad) noexcept {
    unwrapped_rad_ += heli::math::wrap_pi(measured_rad - previous_rad_);
    previous_rad_ = measured_rad;
    return unwrapped_rad_;
  }
  double value() const noexcept { return unwrapped_rad_; }

 private:
  double previous_rad_{0.0};
  double unwrapped_rad_{0.0};
};

}  // namespace heli::control
