#pragma once
// Cascaded attitude PID, the baseline the ADRC is compared with: the structure PX4
// (mc_att_control angle P -> mc_rate_control body-rate PID) and ArduPilot's TradHeli
// (AC_AttitudeControl_Heli: angle P -> rate PID + feed-forward) fly.
//
// Per axis: Euler-angle error * angle_p gives an Euler-rate setpoint, turned into body rates
// by E = W^-1 (eqs 8-10) and clamped to rate_limit; the body-rate PID on the gyro gives the
// deflection of the axis's own actuator about trim (roll -> lateral cyclic, pitch ->
// longitudinal cyclic, yaw -> pedal, each signed as its entry of the nominal B, i.e. the
// servo direction a hobbyist sets by hand). There is no decoupling, no model of the rotor and
// no disturbance estimate: the integrator alone removes a constant torque.
//
// Rate PID (RatePid): out = kp e + I + kd d(-rate)/dt|filtered + kff setpoint, e = setpoint -
// rate. D on the measurement (no setpoint kick) through a first-order low-pass (ArduPilot's
// 20 Hz D filter). I clamped to +-i_limit and frozen while the actuator is saturated in the
// direction the error pushes (PX4's saturation-flag anti-windup).
//
// Telemetry (ChannelTelemetry): ref_shaped the reference [rad], ref_shaped_rate the Euler-rate
// setpoint [rad/s], angle_est the measured angle [rad], rate_est the measured Euler rate
// [rad/s], disturbance_est = 0 (no estimate), u0 and u the angular acceleration [rad/s^2] the
// nominal model predicts from the deflection before and after the actuator limits (G (u - u_trim),
// eq 24's G), so plots compare like with like.
#include <array>
#include <cstdint>
#include <string>

#include "heli/control/attitude_controller.hpp"

namespace heli::control {

struct RatePidParams {
  double kp{0.0};            ///< [rad of actuator per rad/s of rate error]
  double ki{0.0};            ///< [rad per rad of integrated rate error, i.e. per (rad/s)·s]
  double kd{0.0};            ///< [rad per rad/s^2], on the measured rate
  double kff{0.0};           ///< [rad per rad/s of rate setpoint]
  double d_cutoff_hz{20.0};  ///< derivative low-pass corner [Hz]; below the Nyquist rate
  double i_limit_rad{0.1};   ///< |integrator contribution| <= this [rad]
};

struct AxisPidParams {
  double angle_p{4.0};           ///< Euler-rate setpoint per angle error [1/s]
  double rate_limit_radps{3.5};  ///< |body-rate setpoint| clamp [rad/s]
  RatePidParams rate{};
};

struct CascadedPidParams {
  std::string preset_name{"unnamed"};
  double h_s{0.001};  ///< controller step [s] the filter is designed for
  AxisPidParams roll{};
  AxisPidParams pitch{};
  AxisPidParams yaw{};
};

/// Throws std::invalid_argument naming the field (`roll.rate.kp`, `yaw.angle_p`, ...): gains
/// finite and >= 0 (angle_p, rate_limit_radps > 0), 0 < d_cutoff_hz < 1 / (2 h_s).
void validate(const RatePidParams& p, double h_s, const std::string& path);
void validate(const CascadedPidParams& p);

/// One body-rate PID with feed-forward. configure() validates; update() is noexcept.
class RatePid {
 public:
  void configure(const RatePidParams& p, double h_s, const std::string& path = "rate");
  /// Integrator 0, derivative filter at rest, previous rate = measured [rad/s].
  void reset(double measured_radps) noexcept;
  /// One step: setpoint and measured rate [rad/s], dt_s > 0 [s] (the caller checks it).
  /// saturation: +1 if the actuator was held at the limit that a positive output pushes
  /// towards on the previous step, -1 for the other limit, 0 if free. Returns the deflection
  /// about trim [rad]. A non-finite input or dt_s <= 0 changes nothing and returns the last
  /// output (CascadedPid rejects such input before it gets here).
  double update(double setpoint_radps, double measured_radps, double dt_s, int saturation) noexcept;

  double integrator_rad() const noexcept { return integrator_rad_; }
  /// Filtered d(rate)/dt [rad/s^2].
  double filtered_derivative() const noexcept { return derivative_; }
  const RatePidParams& params() const noexcept { return params_; }

 private:
  RatePidParams params_{};
  double tau_s_{0.0};  // derivative filter time constant 1 / (2 pi f_c) [s]
  double integrator_rad_{0.0};
  double derivative_{0.0};
  double previous_radps_{0.0};
  double last_output_rad_{0.0};
};

class CascadedPid final : public AttitudeController {
 public:
  /// Validates the parameters, the nominal model (its B gives each axis's actuator direction;
  /// that entry must not be 0) and the limits; requires the trim inside them; resets level.
  void configure(const CascadedPidParams& p, const NominalModel& m, const InputLimits& l);
  void reset(const Euler& measured) noexcept override;
  /// Rejects non-finite angles or body rates, bad dt_s, pitch near +-90 deg (see interface).
  ControllerOutput update(const ControllerInput& in) noexcept override;
  std::uint64_t rejected_inputs() const noexcept override { return rejected_; }
  const std::string& preset_name() const noexcept override { return params_.preset_name; }
  double step_s() const noexcept override { return params_.h_s; }
  const CascadedPidParams& params() const noexcept { return params_; }
  const RatePid& rate_pid(int axis) const { return rate_[static_cast<std::size_t>(axis)]; }

  /// The actuator each axis drives, index into [pedal, lon, lat]: roll lat, pitch lon, yaw pedal.
  static constexpr std::array<int, 3> kAxisInput{2, 1, 0};

 private:
  ControllerOutput reject() noexcept;

  CascadedPidParams params_{};
  NominalModel model_{};
  InputLimits limits_{};
  Mat3 moment_map_{Mat3::Identity()};  // diag(I)^-1 B: inputs -> body angular acceleration
  std::array<AxisPidParams, 3> axes_{};
  std::array<RatePid, 3> rate_{};
  std::array<double, 3> sign_{1.0, 1.0, 1.0};  // sign of B(axis, kAxisInput[axis])
  std::array<int, 3> saturation_{};            // per axis, in the axis's output direction
  ControllerOutput last_output_{};
  ContinuousYaw yaw_{};
  std::uint64_t rejected_{0};
};

}  // namespace heli::control
