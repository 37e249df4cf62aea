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
#  - input_lag_s: what remains between U and the angular acceleration is the rotor's
#    tau_e = 0.1 s plus the servo's 0.025 s; the ESO sees U through that lag and the error is
#    taken against the TD trajectory through the same lag (reference model), so the TD's
#    feed-forward and the feedback do not add up into overshoot.
#  - reference_feedforward: the TD's acceleration is fed forward (U0 += v1'').
#  - b0 < 1: the ESO's input model carries only part of the nominal control effectiveness and
#    z3 the rest (z3 = f + (b - b0) u); a perfect ESO would make b0 irrelevant, a real one
#    reacts faster to errors and disturbances this way. Found by grid (b0 0.5-1.15): 0.5 on
#    roll and pitch cut the 1 N·m disturbance peak from 4.0 to 1.8 deg and kept every step
#    target, also at +-30 % inertia error.
# Gains: omega0 * h = 0.2 (roll, pitch) and 0.12 (yaw), well inside the practical 0.5 limit.
preset: tuned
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
