# Cascaded PID baseline (control::CascadedPid) for the X-Cell 60 class model at 1000 Hz: the
# structure PX4 and ArduPilot's TradHeli fly (angle P -> body-rate PID + feed-forward, D on the
# gyro through a 20 Hz low-pass, integrator limit, anti-windup from actuator saturation).
# How it was found (docs/control-study.md compares it with the ADRC):
#  1. Feed-forward from the nominal rotor: a steady body rate needs the cyclic that keeps the
#     tip-path plane with the fuselage, tau_e / B_lat = 0.1 / 4.2 = 0.0238 rad per rad/s
#     (Gavrilets 2001 flapping equations); the same for pitch with A_lon.
#  2. Grid on heli-sim, paper.yaml and disturbance.yaml (sensor noise on, default seed):
#     roll and pitch angle_p {3, 4, 5, 6} x kp {0.02, 0.04, 0.06, 0.08, 0.12} x
#     ki {0.1, 0.2, 0.3, 0.5, 0.8} x kd {0.001, 0.002, 0.004} (300 sets, both axes per run);
#     yaw angle_p {3, 4, 5, 6, 8} x kp {0.1, 0.2, 0.4, 0.8} x ki {0.1, 0.3, 1, 2} x
#     kff {0.05, 0.1} (160 sets). An earlier, narrower grid (kp <= 0.02, ki <= 0.1) had missed
#     the high rate-loop gains, and with them 3-10x less integrated error after a torque.
#  3. Kept, per axis: the set whose worst 10-90 % rise time on paper.yaml is within 10 % of the
#     tuned ADRC's (0.373 s roll, 0.340 s pitch, 0.363 s yaw: equal closed-loop bandwidth),
#     with overshoot <= 5 % and every step settled, that has the least integrated error after
#     the 1 N·m torque step. Measured: rise 0.396 / 0.368 / 0.361 s; torque IAE 0.087 / 0.126 /
#     1.08 deg·s. Only 4 yaw sets qualify: the faster yaw PIDs overshoot 20-70 %.
#     Pitch's rise time jumps between ~0.17 and ~0.41 s across the grid (the loop reaches 90 %
#     fast and creeps, or not): the best pitch set at any rise time (angle_p 6, kp 0.08,
#     ki 0.8, kd 0.004) has IAE 0.048 deg·s but rises in 0.415 s, 22 % slower than the ADRC.
type: cascaded_pid
preset: pid
rate_hz: 1000
roll:
  angle_p: 5                 # [1/s]
  rate_limit_dps: 200
  rate: {kp: 0.04, ki: 0.5, kd: 0.002, kff: 0.0238, d_cutoff_hz: 20, i_limit_deg: 3}
pitch:
  angle_p: 5
  rate_limit_dps: 200
  rate: {kp: 0.08, ki: 0.3, kd: 0.004, kff: 0.0238, d_cutoff_hz: 20, i_limit_deg: 3}
yaw:
  angle_p: 4
  rate_limit_dps: 200
  rate: {kp: 0.2, ki: 0.3, kd: 0, kff: 0.1, d_cutoff_hz: 20, i_limit_deg: 10}
