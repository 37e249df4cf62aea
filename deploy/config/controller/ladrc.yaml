# Linear ADRC baseline in Gao's bandwidth form (Gao 2003) for the X-Cell 60 class model at
# 1000 Hz: per channel a linear ESO with all poles at -omega0 and U0 = kp e1 + kd e2 with
# kp = wc^2, kd = 2 wc, U = (U0 - z3) / b0 with b0 = 1 (the nominal model's gain), the same
# decoupling u = G(x)^-1 U (eq 24) and TD as the tuned preset, none of the tuned preset's
# helicopter-specific additions (rotor rate compensation, input-lag model, TD feed-forward).
# How it was found (docs/control-study.md compares it): grid on heli-sim, paper.yaml and
# disturbance.yaml (noise on): omega0 {10, 20, 30, 50, 80, 120} x wc {2, 3, 4, 6, 8} with b0 = 1,
# then b0 {0.3, 0.5, 2, 4} x omega0 {20, 50} x wc {3, 4, 6}. No set settles within 2 % on roll
# and pitch (20-40 % overshoot everywhere: the rotor's rate damping and flapping lag are not
# the double integrator the ESO assumes); kept wc = 6 (the tuned preset's bandwidth) and
# omega0 = 30, the least disturbance error among the sets that stay bounded at that wc.
preset: ladrc
rate_hz: 1000
roll:
  td: {r: 20}
  eso: {type: linear, omega0: 30, b0: 1}
  nlsef: {type: linear, wc: 6}
  u_limit: 200
pitch:
  td: {r: 20}
  eso: {type: linear, omega0: 30, b0: 1}
  nlsef: {type: linear, wc: 6}
  u_limit: 200
yaw:
  td: {r: 5}
  eso: {type: linear, omega0: 30, b0: 1}
  nlsef: {type: linear, wc: 6}
  u_limit: 100
