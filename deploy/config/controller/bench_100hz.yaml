# ADRC preset for the latency benchmark at 100 Hz (h = 10 ms): the controller of
# deploy/scenarios/bench_hover_100hz.yaml, which heli-bench flies while it measures latency.
# Not a tuned flight preset: it is tuned.yaml (valid at 1000 Hz only) moved to 100 Hz with the
# fewest changes that keep the loop stable and tracking, checked only on that scenario's
# +-2 deg doublets (and sensor seeds 1-8, +-30 % inertia error, without divergence).
# Derived from tuned.yaml, whose structure it keeps (linear ESO, linear feedback, rotor rate
# compensation, input-lag model, TD feed-forward) with the same TD r, yaw wc, u_limit and
# input lags:
#  - omega0: tuned.yaml's omega0*h (0.2, 0.12) would give 20 and 12 rad/s here, barely above
#    the 6 rad/s loop; roll and pitch 200 -> 30 rad/s (omega0*h = 0.3), yaw 120 -> 20 rad/s
#    (0.2), still well below the practical limit 0.5 of the forward-Euler ESO.
#  - roll and pitch feedback slowed with the observer: kp 36 -> 16, kd 13 -> 8
#    (wc 6 -> 4 rad/s, damping 1.1 -> 1.0).
#  - b0 0.8 roll and pitch (tuned.yaml: 0.5), 1.0 yaw (0.8). With tuned.yaml's kp, kd and b0
#    and omega0 30 rad/s, all three channels limit-cycle at this rate (errors of 20-26 deg
#    in heli-sim on the benchmark scenario).
preset: bench_100hz
rate_hz: 100
rotor_rate_compensation: true
roll:
  td: {r: 20}                               # [rad/s^2]
  eso: {type: linear, omega0: 30, b0: 0.8}  # omega0 [rad/s], b0 [-]
  nlsef: {type: linear, kp: 16, kd: 8}      # [1/s^2], [1/s]: wc = 4 rad/s, damping 1.0
  u_limit: 200                              # [rad/s^2]
  reference_feedforward: true
  input_lag_s: 0.125                        # [s] rotor tau_e 0.1 + servo 0.025
pitch:
  td: {r: 20}
  eso: {type: linear, omega0: 30, b0: 0.8}
  nlsef: {type: linear, kp: 16, kd: 8}
  u_limit: 200
  reference_feedforward: true
  input_lag_s: 0.125
yaw:
  td: {r: 5}
  eso: {type: linear, omega0: 20, b0: 1.0}
  nlsef: {type: linear, wc: 6}
  u_limit: 100
  reference_feedforward: true
  input_lag_s: 0.025                        # [s] servo only: the tail rotor has no flapping lag
