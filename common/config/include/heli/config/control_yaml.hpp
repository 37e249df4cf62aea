#pragma once
// Loader for controller presets (deploy/config/controller/*.yaml): ADRC and cascaded PID.
#include <string>

#include "heli/config/yaml_reader.hpp"
#include "heli/control/controller.hpp"

namespace heli::config {

/// Builds AdrcParams for controller step h_s [s] from a parsed preset file. Layout:
///
///   type: adrc               # optional (adrc); cascaded_pid: see parse_pid_preset
///   preset: tuned            # name, copied to AdrcParams::preset_name
///   rate_hz: 1000            # the rate the numbers are valid for; must equal 1/h_s (1e-9 rel.)
///   rule: paper              # optional: derive everything from h (paper section 4.1) and list
///                            # no channels (literal_paper_sign: true beside it reproduces
///                            # defect 1); otherwise roll, pitch and yaw are all required:
///   rotor_rate_compensation: true            # optional (false): cancel the rotor's flap-back
///                                            # with the measured body rates (needs the gyro)
///   keep_rotor_damping: true                 # optional (false): cancel it only for the
///                                            # reference rate (needs the line above)
///   roll:
///     td: {r: 10, h_s: 0.001}                  # h_s optional (fhan filter step, default h)
///     eso: {type: linear, omega0: 60, b0: 1}   # or beta1/beta2/beta3 instead of omega0;
///                                              # current_measurement: true (optional, both
///                                              # types): correct z(k) with y(k) before U(k)
///     eso: {type: nonlinear, beta1: .., beta2: .., beta3: .., delta: .., b0: 1}
///     eso: {type: rate_aided, omega0: 700, angle_gain: 7, b0: 0.12}  # corrected by the gyro too
///     nlsef: {type: linear, wc: 8}             # or kp/kd instead of wc (kp = wc^2, kd = 2 wc)
///     nlsef: {type: fal, kp: .., kd: .., alpha1: .., alpha2: .., delta: ..}
///     nlsef: {type: fhan, r1: .., h1_s: .., c: 1}   # c optional (1)
///     u_limit: 200                             # |U| clamp [rad/s^2]
///     reference_feedforward: true              # optional (false = eq 23)
///     input_lag_s: 0.125                       # optional (0): the actuator lag [s] the ESO
///                                              # and the reference model assume (rotor + servo)
///   (every nlsef also accepts literal_paper_sign: true, which diverges: defect 1.)
///
/// Unknown keys are refused. The result is validated with heli::control::validate. Throws
/// ConfigError "file: field: got X, accepted: Y".
control::AdrcParams parse_adrc_preset(const YamlNode& root, double h_s);

/// Loads and parses `file` (see parse_adrc_preset).
control::AdrcParams load_adrc_preset(const std::string& file, double h_s);

/// Builds CascadedPidParams from a preset with `type: cascaded_pid`. Layout:
///
///   type: cascaded_pid
///   preset: pid
///   rate_hz: 1000
///   roll:                    # pitch and yaw alike; all three required
///     angle_p: 4             # Euler-rate setpoint per angle error [1/s]
///     rate_limit_dps: 200    # optional (200)
///     rate: {kp: .., ki: .., kd: .., kff: .., d_cutoff_hz: 20, i_limit_deg: 5}
///                            # kp, kff [rad per rad/s], ki [rad per rad], kd [rad per rad/s^2];
///                            # ki, kd, kff optional (0), d_cutoff_hz (20), i_limit_deg (5.7)
control::CascadedPidParams parse_pid_preset(const YamlNode& root, double h_s);

/// Any preset: `type` (adrc when absent) chooses the parser above.
control::ControllerParams parse_controller_preset(const YamlNode& root, double h_s);
control::ControllerParams load_controller_preset(const std::string& file, double h_s);

}  // namespace heli::config
