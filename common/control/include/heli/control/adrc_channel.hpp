#pragma once
// One SISO ADRC channel (paper eq 23): TD on the reference, ESO on the measurement, NLSEF on
// the estimated error, and disturbance cancellation U = (U0 - z3) / b0.
//
// Step order (eq 23 with forward Euler): at step k the control U(k) is computed from the
// observer state z(k) and the TD state v(k); then the ESO advances to z(k+1) from y(k) and
// the U(k) that was *actually applied* (after the caller's saturation), and the TD advances to
// v(k+1) from v0(k). This implementation performs the ESO advance lazily at the start of the
// next update(), using the measurement stored at step k and the applied U reported through
// observe_applied() (or, if none was reported, the channel's own clamped U): the arithmetic is
// exactly eq 23, and the ESO never sees a control that was not applied, so z3 cannot wind up
// when the actuators saturate (Gao 2003 / MATLAB ADRC practice).
#include <array>
#include <cstdint>
#include <string>

#include "heli/control/controller_io.hpp"
#include "heli/control/eso.hpp"
#include "heli/control/nlsef.hpp"
#include "heli/control/td.hpp"

namespace heli::control {

/// Longest measurement delay a channel compensates [controller steps]: 64 ms at 1 kHz. Older
/// measurements are treated as this old (the compensation is then partial).
constexpr std::int64_t kMaxCompensatedDelaySteps = 64;

struct ChannelParams {
  TdParams td{};
  EsoParams eso{};
  NlsefParams nlsef{};
  double u_limit{1.0};  ///< |U| clamp [rad/s^2] (the channel's acceleration authority)
  /// Adds the TD's acceleration (its estimate of v1'') to U0: U = (U0 + v1'' - z3) / b0. Not in
  /// the paper (false reproduces eq 23); it is the usual tracking extension of linear ADRC.
  /// Without it the PD part lags the TD's bang-bang profile and a step overshoots by about
  /// r / wc^2 [rad] (measured ~10 % of a 0.2 rad step for r = 2..20, wc = 6..10 rad/s).
  bool reference_feedforward{false};
  /// Time constant [s] of the actuator path the ESO assumes between U and the acceleration it
  /// produces (servo plus rotor flapping lag). 0 = none, as in the paper (eq 23). When > 0 the
  /// ESO is fed the applied U through a first-order lag of this time constant, so z3 estimates
  /// the disturbance rather than the lag, and the NLSEF error is taken against a reference
  /// model: the TD trajectory passed through the same lag (what the lagged plant can follow).
  /// Without the model the TD's acceleration, delayed by the lag, and the feedback on the
  /// resulting tracking error add up: ~35 % overshoot on a 10 deg step with a 0.125 s lag.
  double input_lag_s{0.0};
  /// Runs the ESO on the measurement's own time and predicts its state to the present (a Smith
  /// predictor in observer form; cf. Zhao and Gao 2014, who delay the ESO's input instead): a
  /// measurement d steps old corrects z at step k - d with the inputs applied up to then, and
  /// z1, z2 are carried to step k with the U(k-d..k-1) applied since, acting with the nominal
  /// model's gain (not b0), and z3 by the share of the input change it holds (1 - b0). The
  /// observer's own loop then contains no delay, so its bandwidth is not bound by it; the delay
  /// acts once, on the disturbance estimate. d comes from the measurement's age (ControllerInput),
  /// up to kMaxCompensatedDelaySteps. Needs a form that corrects with the current measurement
  /// (eso.type rate_aided, or current_measurement: true).
  bool delay_compensation{false};
};

/// Validates every member, naming `<path>.td.r`, `<path>.eso.delta`, `<path>.u_limit`, ...
/// h_s [s] is the controller step the ESO stability check uses.
void validate(const ChannelParams& p, double h_s, const std::string& path = "channel");

class AdrcChannel {
 public:
  /// Validates `p` (may throw std::invalid_argument naming `path`, e.g. "roll.eso.omega0") and
  /// stores it; resets to y0 = 0.
  void configure(const ChannelParams& p, double h_s, const std::string& path = "channel");
  /// TD and ESO start at the measured value y0 [rad] at rest; no pending ESO step.
  void reset(double y0) noexcept;
  /// One controller step: returns U(k) [rad/s^2], clamped to +-u_limit. measured_rate
  /// [rad/s] is the channel's measured angle rate (from the gyro), used only by a rate-aided
  /// ESO (which then needs it finite: the caller checks).
  /// delay_steps [-] is the measurement's age in controller steps (read only with
  /// delay_compensation; clamped to 0..kMaxCompensatedDelaySteps).
  double update(double reference, double measured, double h_s, double measured_rate = 0.0,
                std::int64_t delay_steps = 0) noexcept;
  /// Reports the U actually applied at this step (after actuator saturation) [rad/s^2]; the
  /// ESO's next advance uses it instead of the commanded U.
  void observe_applied(double u_applied) noexcept { pending_u_ = u_applied; }

  ChannelTelemetry telemetry() const noexcept { return telemetry_; }
  /// The ESO's estimate of the channel's acceleration [rad/s^2]: z3 at the measurement's time
  /// plus the input it believes acts now (the lagged U when input_lag_s > 0).
  double acceleration_estimate() const noexcept;
  /// The rate [rad/s] and acceleration [rad/s^2] the channel steered towards at its last
  /// update (those of the NLSEF's error): the reference model's when input_lag_s > 0, else the
  /// TD's v2 and its acceleration.
  double reference_rate() const noexcept { return reference_rate_; }
  double reference_acceleration() const noexcept { return reference_acceleration_; }
  const ChannelParams& params() const noexcept { return params_; }
  const ExtendedStateObserver& eso() const noexcept { return eso_; }
  const TrackingDifferentiator& td() const noexcept { return td_; }

 private:
  double lag_coefficient(double h_s) noexcept;
  /// delay_compensation: the ESO brought to the measurement's step, and z1, z2 predicted to the
  /// present into z1_now_, z2_now_.
  void observe_delayed(double measured, double measured_rate, std::int64_t delay_steps) noexcept;

  // Inputs the ESO saw (lagged U) and their steps, by controller step modulo the ring size.
  static constexpr std::size_t kHistory = static_cast<std::size_t>(kMaxCompensatedDelaySteps) + 1U;
  /// The ring slot of controller step `step` (steps before the first map to unwritten slots).
  static std::size_t slot(std::int64_t step) noexcept {
    const auto n = static_cast<std::int64_t>(kHistory);
    return static_cast<std::size_t>(((step % n) + n) % n);
  }

  ChannelParams params_{};
  TrackingDifferentiator td_{};
  ExtendedStateObserver eso_{};
  ChannelTelemetry telemetry_{};
  bool has_pending_{false};             // an ESO step for the previous sample is still to be taken
  double pending_y_{0.0};               // y(k-1) [rad]
  double pending_u_{0.0};               // U applied at k-1 [rad/s^2]
  double pending_h_s_{0.0};             // step that followed k-1 [s]
  double lagged_u_{0.0};                // applied U through the assumed actuator lag [rad/s^2]
  double model_x_{0.0};                 // reference model: TD trajectory through the lag [rad]
  double model_v_{0.0};                 // [rad/s]
  double model_a_{0.0};                 // [rad/s^2]
  double reference_rate_{0.0};          // [rad/s]
  double reference_acceleration_{0.0};  // [rad/s^2]
  double lag_h_s_{-1.0};                // step the cached lag coefficient is for [s]
  double lag_alpha_{0.0};               // 1 - exp(-h / input_lag_s)
  std::array<double, kHistory> u_hist_{};  // [rad/s^2]
  std::array<double, kHistory> h_hist_{};  // [s]
  std::int64_t step_{0};                   // controller step of the present update [-]
  std::int64_t eso_step_{0};               // controller step the ESO's z refers to [-]
  double z1_now_{0.0};                     // z1 predicted to the present [rad]
  double z2_now_{0.0};                     // [rad/s]
  double z3_now_{0.0};                     // z3 moved over the delay by the input [rad/s^2]
};

}  // namespace heli::control
