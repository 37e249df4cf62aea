# Tuned three-channel ADRC for the X-Cell 60 class model at 1000 Hz (h = 1 ms).
# How it was found: docs/tuning.md (closed-loop searches on the paper, disturbance and +-30 %
# inertia scenarios over sensor seeds; the ablations in controller/ablation/).
#
# Structure (what differs from the paper, and why):
#  - Rate-aided linear ESO: the paper's NLESO (eq 15/23) self-oscillates with its section 4.1
#    gains (unit.control.eso shows it); this one is corrected by the gyro's Euler rate as well
#    as the attitude: z2 and z3 observe the measured rate with poles at -omega0, z1 is pulled
#    to the attitude at angle_gain. The gyro is 1 ms late, the AHRS 2 ms, and a rate carries a
#    torque one integration sooner than an angle, so the observer can be 3-4x faster than one
#    on the attitude alone (which limit-cycles above omega0 ~ 250 rad/s here). The best preset
#    found with the attitude-only ESO (ablation/angle_eso.yaml) has 4-7x the torque IAE.
#  - Linear NLSEF U0 = kp e1 + kd e2 (eq 18, first form) with the stabilising sign.
#  - b0 << 1: the ESO's input model carries only 7-15 % of the nominal control effectiveness and
#    z3 the rest (z3 = f + (b - b0) u): slow signals still see the true gain, fast ones 1/b0
#    times more, a lead through the rotor's lag. It is also what amplifies sensor noise into
#    the cyclic; measured stable at 3x the sensor noise (docs/control-study.md).
#  - input_lag_s: between U and the angular acceleration lie the rotor's tau_e = 0.1 s and the
#    servo's 0.025 s; the ESO sees U through that lag and the error is taken against the TD
#    trajectory through the same lag (reference model). Without it no roll step settles.
#  - reference_feedforward: the TD's acceleration is fed forward (U0 += v1'').
#  - delay_compensation: each ESO runs on its measurement's own time (the sample's age, 1 ms
#    for the gyro here) and is predicted to the present with the inputs applied since. Nominally
#    it changes little (torque IAE within 7 %); with 5 ms more sensor delay it keeps the torque
#    IAE at 2-4x nominal instead of 15-25x, and the loop stable at 20 ms (docs/tuning.md).
#  - rotor_rate_compensation with keep_rotor_damping: the rotor's flap-back (Gavrilets 2001,
#    a1s' = -q - a1s/tau_e + ...) is cancelled for the reference model's body rate, led by the
#    servo, so the disc's own damping still acts on every other rate. With the gyro in the ESO
#    this is a refinement (roll overshoot 2.5 -> 0.7 %), no longer what makes the loop fly.
# Gains: random searches (300-400 sets per channel) over kp, kd, b0, omega0, angle_gain and TD r;
# kept per channel: overshoot <= 3 %, settling <= 0.85 s (1.2 s yaw), coupling <= 1 % on
# paper.yaml, and the least worst-of-four-seeds 1 N·m torque IAE. omega0 * h = 0.69 / 0.60 /
# 0.47, inside the rate-aided form's 2 sqrt 2 - 2 = 0.83 limit.
preset: tuned
rate_hz: 1000
rotor_rate_compensation: true
keep_rotor_damping: true
roll:
  td: {r: 4}                                # [rad/s^2]: a 10 deg step in 2 sqrt(0.1745/4) = 0.42 s
  eso: {type: rate_aided, omega0: 689, angle_gain: 6.1, b0: 0.069}  # [rad/s], [1/s], [-]
  nlsef: {type: linear, kp: 346.3, kd: 9.06}  # [1/s^2], [1/s]; the rotor adds ~40 1/s of damping
  u_limit: 200                              # [rad/s^2]
  reference_feedforward: true
  input_lag_s: 0.125                        # [s] rotor tau_e 0.1 + servo 0.025
  delay_compensation: true
pitch:
  td: {r: 6}
  eso: {type: rate_aided, omega0: 604, angle_gain: 7.2, b0: 0.088}
  nlsef: {type: linear, kp: 370.5, kd: 13.72}
  u_limit: 200
  reference_feedforward: true
  input_lag_s: 0.125
  delay_compensation: true
yaw:
  td: {r: 5}                                # a 30 deg step in 2 sqrt(0.52/5) = 0.65 s
  eso: {type: rate_aided, omega0: 470, angle_gain: 33.4, b0: 0.145}
  nlsef: {type: linear, kp: 494.7, kd: 26.51}
  u_limit: 100
  reference_feedforward: true
  input_lag_s: 0.025                        # [s] servo only: the tail rotor has no flapping lag
  delay_compensation: true
