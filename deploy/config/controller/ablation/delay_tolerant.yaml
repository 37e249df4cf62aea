# The tuned preset as it was before the gyro went into its observer and the rotor's damping was kept
# (ESO on the attitude, omega0 200 rad/s, b0 0.5, kp 36, TD r 20, flap-back cancelled for the
# measured rate): ~7x the torque IAE of tuned.yaml, but stable with 20 ms of added sensor delay,
# where tuned.yaml is not (docs/control-study.md). Kept as the choice for high-latency links.
preset: delay_tolerant
rate_hz: 1000
rotor_rate_compensation: true
roll:
  td: {r: 20}                               # [rad/s^2]: a 10 deg step in 2 sqrt(0.1745/20) = 0.19 s
  eso: {type: linear, omega0: 200, b0: 0.5} # omega0 [rad/s], b0 [-]
  nlsef: {type: linear, kp: 36, kd: 13}     # [1/s^2], [1/s]: wc = 6 rad/s, damping 1.1
  u_limit: 200                              # [rad/s^2]
  reference_feedforward: true
  input_lag_s: 0.125                        # [s] rotor tau_e 0.1 + servo 0.025
pitch:
  td: {r: 20}
  eso: {type: linear, omega0: 200, b0: 0.5}
  nlsef: {type: linear, kp: 36, kd: 13}
  u_limit: 200
  reference_feedforward: true
  input_lag_s: 0.125
yaw:
  td: {r: 5}                                # a 30 deg step in 2 sqrt(0.52/5) = 0.65 s
  eso: {type: linear, omega0: 120, b0: 0.8}
  nlsef: {type: linear, wc: 6}
  u_limit: 100
  reference_feedforward: true
  input_lag_s: 0.025                        # [s] servo only: the tail rotor has no flapping lag
