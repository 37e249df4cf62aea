# Tuned three-channel ADRC for the X-Cell 60 class model at 1000 Hz (h = 1 ms).
# How it was found: docs/tuning.md (closed-loop grids over omega0, kp, kd, TD r on the paper,
# disturbance and +-30 % inertia scenarios; the linear analysis behind the structure).
#
# Structure (what differs from the paper, and why):
#  - Linear ESO (Gao 2003, poles at -omega0) instead of the paper's NLESO, whose forward-Euler
#    form self-oscillates with the section 4.1 gains (unit.control.eso shows it).
#  - Linear NLSEF U0 = kp e1 + kd e2 (eq 18, first form) with the stabilising sign.
#  - rotor_rate_compensation: the nominal rotor's flap-back from body rates (Gavrilets 2001,
#    a1s' = -q - a1s/tau_e + ...) is cancelled with tau_e/A_lon q and tau_e/B_lat p of cyclic,
#    led by the servo time constant. Without it the cyclic is a rate command (the disc
#    damps p at ~41 1/s in roll) and the ESO cannot cancel that damping without exciting the
#    rotor-body mode near 20 rad/s: slow 20-40 % overshoots at every bandwidth tried.
#  - keep_rotor_damping: ... but only for the rate the reference model asks for. Against any
#    other rate (a torque, a gust) the disc's own stiffness acts undelayed, and the ESO is told
#    it acts, so z3 does not cancel it. 1 N·m torque IAE 0.74 -> 0.20 deg·s roll, 0.38 -> 0.26
#    pitch; higher kp (200 roll, 100 pitch) became possible, with lower b0 (0.35 roll).
#  - input_lag_s: what remains between U and the angular acceleration is the rotor's
#    tau_e = 0.1 s plus the servo's 0.025 s; the ESO sees U through that lag and the error is
#    taken against the TD trajectory through the same lag (reference model), so the TD's
#    feed-forward and the feedback do not add up into overshoot.
#  - reference_feedforward: the TD's acceleration is fed forward (U0 += v1'').
#  - b0 < 1: the ESO's input model carries only part of the nominal control effectiveness and
#    z3 the rest (z3 = f + (b - b0) u); a perfect ESO would make b0 irrelevant, a real one
#    reacts faster to errors and disturbances this way.
#  - eso current_measurement: z(k) is corrected with y(k) before U(k) (one period less delay
#    than eq 23's order; measured: within 2 % on every figure, slightly better settling at
#    +30 % inertia).
# Gains, by grid on heli-sim (docs/tuning.md): roll/pitch r {6, 8, 10} x kp {60..200} x
# kd {3..15} x b0 {0.25..0.7} x omega0 {150..250}; yaw kp {36, 64, 100} x kd {12, 16, 24} x
# b0 {0.5, 0.8} x omega0 {120, 160, 200}. Kept: every paper.yaml step target with margin, the
# least 1 N·m torque IAE, yaw coupling from the pitch steps <= 2 %, settled at +-30 % inertia.
# omega0 * h = 0.2 (roll, pitch) and 0.16 (yaw), well inside the practical 0.5 limit.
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
pitch:
  td: {r: 6}
  eso: {type: rate_aided, omega0: 604, angle_gain: 7.2, b0: 0.088}
  nlsef: {type: linear, kp: 370.5, kd: 13.72}
  u_limit: 200
  reference_feedforward: true
  input_lag_s: 0.125
yaw:
  td: {r: 5}                                # a 30 deg step in 2 sqrt(0.52/5) = 0.65 s
  eso: {type: rate_aided, omega0: 470, angle_gain: 33.4, b0: 0.145}
  nlsef: {type: linear, kp: 494.7, kd: 26.51}
  u_limit: 100
  reference_feedforward: true
  input_lag_s: 0.025                        # [s] servo only: the tail rotor has no flapping lag
