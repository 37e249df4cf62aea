# Cascaded PID baseline (control::CascadedPid) for the X-Cell 60 class model at 1000 Hz: the
# structure PX4 and ArduPilot's TradHeli fly (angle P -> body-rate PID + feed-forward, D on the
# gyro through a 20 Hz low-pass, integrator limit, anti-windup from actuator saturation).
# How it was found (docs/control-study.md compares it with the ADRC):
#  1. Feed-forward from the nominal rotor: a steady body rate needs the cyclic that keeps the
#     tip-path plane with the fuselage, tau_e / B_lat = 0.1 / 4.2 = 0.0238 rad per rad/s
#     (Gavrilets 2001 flapping equations); the same for pitch with A_lon.
#  2. Grid on heli-sim, paper.yaml and disturbance.yaml (sensor noise on, seed 1): roll/pitch
#     angle_p {1.5, 2, 2.5, 3, 4, 5, 6} x kp {0.005, 0.01, 0.02} x ki {0.01, 0.03, 0.1} x
#     kd {0, 0.0005} (126 sets); yaw angle_p {1.5, 2, 3, 4, 6} x kp {0.05, 0.1, 0.2, 0.4} x
#     ki {0.05, 0.1, 0.3} x kff {0, 0.05} (120 sets).
#  3. Kept: the set whose 10-90 % rise time on the 10 deg (30 deg yaw) step is closest to the
#     tuned ADRC's (0.385 s roll, 0.367 s yaw: equal closed-loop bandwidth), with overshoot
#     <= 5 %, settled, and the least integrated error after the 1 N·m torque step. Faster PIDs
#     (angle_p 6) reject disturbances better still but track faster than the ADRC compared.
type: cascaded_pid
preset: pid
rate_hz: 1000
roll:
  angle_p: 4                 # [1/s]
  rate_limit_dps: 200
  rate: {kp: 0.01, ki: 0.1, kd: 0.0005, kff: 0.0238, d_cutoff_hz: 20, i_limit_deg: 3}
pitch:
  angle_p: 4
  rate_limit_dps: 200
  rate: {kp: 0.01, ki: 0.1, kd: 0.0005, kff: 0.0238, d_cutoff_hz: 20, i_limit_deg: 3}
yaw:
  angle_p: 4
  rate_limit_dps: 200
  rate: {kp: 0.4, ki: 0.3, kd: 0, kff: 0.05, d_cutoff_hz: 20, i_limit_deg: 10}
