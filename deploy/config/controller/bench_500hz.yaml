# ADRC preset for the latency benchmark at 500 Hz (h = 2 ms): the controller of
# deploy/scenarios/bench_hover_500hz.yaml, which heli-bench flies while it measures latency.
# Not a tuned flight preset: it is tuned.yaml (valid at 1000 Hz only) moved to 500 Hz with the
# fewest changes that keep the loop stable and tracking, checked only on that scenario's
# +-2 deg doublets (and sensor seeds 1-8, +-30 % inertia error, without divergence).
# Derived from tuned.yaml, whose structure it keeps (linear ESO, linear feedback, rotor rate
# compensation, input-lag model, TD feed-forward) with the same TD r, kp, kd, yaw wc, u_limit
# and input lags:
#  - omega0 halved to keep tuned.yaml's omega0*h: roll and pitch 200 -> 100 rad/s
#    (omega0*h = 0.2), yaw 120 -> 60 rad/s (0.12). 200 rad/s would be 0.4 here, next to the
#    practical limit 0.5 of the forward-Euler ESO.
#  - b0 1.0 on every channel (tuned.yaml: 0.5 roll and pitch, 0.8 yaw): with the slower
#    observer b0 < 1 overshoots more (heli-sim on the benchmark scenario, median overshoot
#    roll / pitch / yaw: 12 / 12 / 9 % with tuned.yaml's b0, 8 / 2 / 5 % with 1.0).
preset: bench_500hz
rate_hz: 500
rotor_rate_compensation: true
roll:
  td: {r: 20}                               # [rad/s^2]
  eso: {type: linear, omega0: 100, b0: 1.0} # omega0 [rad/s], b0 [-]
  nlsef: {type: linear, kp: 36, kd: 13}     # [1/s^2], [1/s]: wc = 6 rad/s, damping 1.1
  u_limit: 200                              # [rad/s^2]
  reference_feedforward: true
  input_lag_s: 0.125                        # [s] rotor tau_e 0.1 + servo 0.025
pitch:
  td: {r: 20}
  eso: {type: linear, omega0: 100, b0: 1.0}
  nlsef: {type: linear, kp: 36, kd: 13}
  u_limit: 200
  reference_feedforward: true
  input_lag_s: 0.125
yaw:
  td: {r: 5}
  eso: {type: linear, omega0: 60, b0: 1.0}
  nlsef: {type: linear, wc: 6}
  u_limit: 100
  reference_feedforward: true
  input_lag_s: 0.025                        # [s] servo only: the tail rotor has no flapping lag
