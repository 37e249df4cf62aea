#pragma once
// Three-channel attitude ADRC with static decoupling, paper eqs 20-24.
//
// The paper writes the attitude dynamics as [phi'', theta'', psi'']^T = F(x) + G(x) u with
// u = [pedal, lon_cyclic, lat_cyclic] (eqs 20-22) and decouples with u = G(x)^-1 U (eq 24), U the
// three channels' outputs. Here G(x) = W(phi, theta) diag(I)^-1 B: W the Euler-rate matrix of
// eqs 8-10 (heli::math::euler_rate_matrix), I the nominal inertias, B the nominal control
// moment derivatives. W_dot omega and omega x (I omega) are not modelled: they belong to each
// channel's total disturbance f_i and are estimated by z3. The nominal model may be wrong on
// purpose; the ESO absorbs the mismatch.
//
// Per step: U_i from each channel; du = G^-1 U; u = u_trim + du; saturate to the input limits;
// U_applied = G (u_sat - u_trim); each channel's ESO observes its U_applied, so z3 does not wind
// up while the actuators are saturated.
#include <array>
#include <cstdint>
#include <string>

#include "heli/control/adrc_channel.hpp"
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

struct AdrcParams {
  std::string preset_name{"unnamed"};
  double h_s{0.001};  ///< controller step [s] the gains are designed for
  ChannelParams roll{};
  ChannelParams pitch{};
  ChannelParams yaw{};
  /// Adds NominalModel::rate_to_input * measured body rates to the command (the known part of
  /// f(x) in eq 19, from the nominal rotor model). It removes the rotor's rate coupling, which
  /// leaves the ESO a double integrator behind a first-order lag instead of a heavily damped,
  /// rate-command plant. Not in the paper (false reproduces eq 24).
  bool rotor_rate_compensation{false};
};

/// Names `h_s`, `roll.eso.delta`, `pitch.nlsef.kp`, ...
void validate(const AdrcParams& p);
/// Names `nominal.inertia_kgm2[1]`, `nominal.control_moment_nm_per_rad`, ...: inertias finite > 0,
/// all entries finite, B (hence G at level attitude) invertible.
void validate(const NominalModel& m);
/// Names `limits.min_rad[0]`, ...: finite, min < max.
void validate(const InputLimits& l);

/// The decoupling matrix G(x) = W(roll, pitch) diag(I)^-1 B [rad/s^2 per rad of input].
Mat3 decoupling_matrix(const NominalModel& m, double roll_rad, double pitch_rad) noexcept;

struct AdrcInput {
  Euler reference{};            ///< wanted attitude [rad]
  Euler measured{};             ///< measured attitude [rad]; yaw may wrap at +-pi
  Vec3 measured_rates_radps{};  ///< body rates p, q, r [rad/s] (gyro); used and checked only with
                                ///< rotor_rate_compensation
  double dt_s{0.0};             ///< time since the previous update [s]
};

struct AdrcOutput {
  Vec3 u_rad{Vec3::Zero()};                   ///< [pedal, lon, lat] after saturation [rad]
  double collective_rad{0.0};                 ///< trim collective [rad]
  std::array<ChannelTelemetry, 3> channel{};  ///< roll, pitch, yaw
  bool input_valid{false};  ///< false: input rejected, this is the last valid output held
  bool saturated{false};    ///< an input limit or a channel's u_limit clamped this step
};

/// dt_s accepted when |dt_s - h_s| <= kDtRelTolerance * h_s: the discrete gains (fhan's h, the
/// ESO's pole radius) are designed for h_s; a larger deviation means a missed or doubled tick.
constexpr double kDtRelTolerance = 0.5;

class ThreeChannelAdrc {
 public:
  /// Validates everything (throws std::invalid_argument naming the field) and also requires
  /// the trim input inside the limits; then resets at level attitude.
  void configure(const AdrcParams& p, const NominalModel& m, const InputLimits& l);
  /// Restarts all channels at the measured attitude, at rest; output = trim.
  void reset(const Euler& measured) noexcept;
  /// One controller step. Rejects (holds the last valid output, input_valid = false, counts,
  /// changes no state) non-finite reference or measured angles, dt_s <= 0 or outside
  /// kDtRelTolerance of h_s, and attitudes where G is singular (pitch near +-90 deg).
  AdrcOutput update(const AdrcInput& in) noexcept;

  std::uint64_t rejected_inputs() const noexcept { return rejected_; }
  const AdrcParams& params() const noexcept { return params_; }
  const NominalModel& nominal() const noexcept { return model_; }
  /// The measured yaw made continuous across +-pi [rad].
  double unwrapped_yaw_rad() const noexcept { return yaw_unwrapped_rad_; }

 private:
  AdrcOutput reject() noexcept;

  AdrcParams params_{};
  NominalModel model_{};
  Mat3 moment_map_{Mat3::Identity()};      // diag(I)^-1 B: inputs -> body angular acceleration
  Mat3 moment_map_inv_{Mat3::Identity()};  // B^-1 diag(I), so G^-1 = moment_map_inv_ * E
  InputLimits limits_{};
  std::array<AdrcChannel, 3> channels_{};
  AdrcOutput last_output_{};
  double yaw_prev_measured_rad_{0.0};
  double yaw_unwrapped_rad_{0.0};
  std::uint64_t rejected_{0};
};

}  // namespace heli::control
