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
// up while the actuators are saturated. With rotor-rate compensation, u and U_applied also carry
// the rotor-rate term R omega (see AdrcParams).
#include <array>
#include <cstdint>
#include <string>

#include "heli/control/adrc_channel.hpp"
#include "heli/control/attitude_controller.hpp"

namespace heli::control {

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
  /// With rotor_rate_compensation: the flap-back is cancelled for the body rate the channels
  /// steer towards (their reference model's, led by the servo like the measured one), not for
  /// the measured rate, so the rotor's own damping keeps acting on the difference. A spinning
  /// disc resists being tilted: in Gavrilets 2001's b1s' = -p - b1s / tau_e + ..., the disc
  /// integrates the body rate at once, a 20 rad/s stiffness on attitude error that no sensor,
  /// servo or observer delays. The ESOs are still told the cyclic that the measured rate
  /// calls for (U_applied uses it), so z3 does not estimate that damping and cancel it.
  /// Measured on heli-sim with the attitude-only ESO: 1 N·m roll torque IAE 0.63 -> 0.18 deg·s.
  bool keep_rotor_damping{false};
};

/// True when the controller needs the measured body rates: rotor-rate compensation or a
/// rate-aided ESO on any channel.
bool uses_body_rates(const AdrcParams& p) noexcept;
/// True when a channel compensates the measurement delay (it then reads the measurement ages).
bool uses_measurement_age(const AdrcParams& p) noexcept;

/// Names `h_s`, `roll.eso.delta`, `pitch.nlsef.kp`, ...; keep_rotor_damping needs
/// rotor_rate_compensation.
void validate(const AdrcParams& p);
class ThreeChannelAdrc final : public AttitudeController {
 public:
  /// Validates everything (throws std::invalid_argument naming the field) and also requires
  /// the trim input inside the limits; then resets at level attitude.
  void configure(const AdrcParams& p, const NominalModel& m, const InputLimits& l);
  /// Restarts all channels at the measured attitude, at rest; output = trim.
  void reset(const Euler& measured) noexcept override;
  /// One controller step. Rejects (holds the last valid output, input_valid = false, counts,
  /// changes no state) non-finite reference or measured angles, dt_s <= 0 or outside
  /// kDtRelTolerance of h_s, attitudes where G is singular (pitch near +-90 deg), and
  /// non-finite body rates when uses_body_rates(), and non-finite or negative measurement ages
  /// when uses_measurement_age().
  ControllerOutput update(const ControllerInput& in) noexcept override;

  std::uint64_t rejected_inputs() const noexcept override { return rejected_; }
  const std::string& preset_name() const noexcept override { return params_.preset_name; }
  double step_s() const noexcept override { return params_.h_s; }
  const AdrcParams& params() const noexcept { return params_; }
  const NominalModel& nominal() const noexcept { return model_; }
  /// The measured yaw made continuous across +-pi [rad].
  double unwrapped_yaw_rad() const noexcept { return yaw_.value(); }

 private:
  ControllerOutput reject() noexcept;

  AdrcParams params_{};
  NominalModel model_{};
  Mat3 moment_map_{Mat3::Identity()};      // diag(I)^-1 B: inputs -> body angular acceleration
  Mat3 moment_map_inv_{Mat3::Identity()};  // B^-1 diag(I), so G^-1 = moment_map_inv_ * E
  InputLimits limits_{};
  std::array<AdrcChannel, 3> channels_{};
  ControllerOutput last_output_{};
  ContinuousYaw yaw_{};
  std::uint64_t rejected_{0};
  bool uses_rates_{false};
  bool uses_age_{false};
};

}  // namespace heli::control
