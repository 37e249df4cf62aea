# Ablation of tuned.yaml: the best ADRC found with the ESO on the attitude alone (linear, current
# measurement, rotor damping kept; docs/tuning.md), i.e. the tuned preset without the gyro in
# its observer.
preset: tuned_angle_eso
rate_hz: 1000
rotor_rate_compensation: true
keep_rotor_damping: true
roll:
  td: {r: 6}                                # [rad/s^2]: a 10 deg step in 2 sqrt(0.1745/6) = 0.34 s
  eso: {type: linear, omega0: 200, b0: 0.35, current_measurement: true}  # [rad/s], [-]
  nlsef: {type: linear, kp: 200, kd: 6}     # [1/s^2], [1/s]; the rotor adds ~40 1/s of damping
  u_limit: 200                              # [rad/s^2]
  reference_feedforward: true
  input_lag_s: 0.125                        # [s] rotor tau_e 0.1 + servo 0.025
pitch:
  td: {r: 6}
  eso: {type: linear, omega0: 200, b0: 0.5, current_measurement: true}
  nlsef: {type: linear, kp: 100, kd: 10}
  u_limit: 200
  reference_feedforward: true
  input_lag_s: 0.125
yaw:
  td: {r: 5}                                # a 30 deg step in 2 sqrt(0.52/5) = 0.65 s
  eso: {type: linear, omega0: 160, b0: 0.5, current_measurement: true}
  nlsef: {type: linear, kp: 100, kd: 24}
  u_limit: 100
  reference_feedforward: true
  input_lag_s: 0.025                        # [s] servo only: the tail rotor has no flapping lag
