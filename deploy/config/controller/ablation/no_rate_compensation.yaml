# Ablation of tuned.yaml: the same gains without the rotor rate compensation (and so without keeping the rotor's damping) (docs/tuning.md).
preset: tuned_no_rate_compensation
rate_hz: 1000
rotor_rate_compensation: false
keep_rotor_damping: false
roll:
  td: {r: 4}                                # [rad/s^2]: a 10 deg step in 2 sqrt(0.1745/4) = 0.42 s
  eso: {type: rate_aided, omega0: 689, angle_gain: 6.1, b0: 0.069}  # [rad/s], [1/s], [-]
  nlsef: {type: linear, kp: 346.3, kd: 9.06}  # [1/s^2], [1/s]; the rotor adds ~40 1/s of damping
  u_limit: 200                              # [rad/s^2]
  reference_feedforward: true
  delay_compensation: true
  input_lag_s: 0.125                        # [s] rotor tau_e 0.1 + servo 0.025
pitch:
  td: {r: 6}
  eso: {type: rate_aided, omega0: 604, angle_gain: 7.2, b0: 0.088}
  nlsef: {type: linear, kp: 370.5, kd: 13.72}
  u_limit: 200
  reference_feedforward: true
  delay_compensation: true
  input_lag_s: 0.125
yaw:
  td: {r: 5}                                # a 30 deg step in 2 sqrt(0.52/5) = 0.65 s
  eso: {type: rate_aided, omega0: 470, angle_gain: 33.4, b0: 0.145}
  nlsef: {type: linear, kp: 494.7, kd: 26.51}
  u_limit: 100
  reference_feedforward: true
  delay_compensation: true
  input_lag_s: 0.025                        # [s] servo only: the tail rotor has no flapping lag
