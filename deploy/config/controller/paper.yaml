# The reference paper's ADRC, exactly as section 4.1 sets it (rule: paper derives every number
# from the controller step h, so this file is valid at any rate; rate_hz states the one it is
# shipped for and the loader checks it against the run's step):
#   TD     r0 = 0.0001 / h^2, fhan filter step h                     (eqs 11-12)
#   NLESO  beta1 = 1/h, beta2 = 1/(3 h^2), beta3 = 1/(32 h^3),
#          fal(e, 0.5, delta), fal(e, 0.25, delta), delta = 0.0001  (eqs 15, 23)
#   NLSEF  U0 = -fhan(e1, e2, r1, h1), r1 = 0.5 / h^2, h1 = 5 h      (eq 18)
#   U = U0 - z3, u = G^-1 U                                          (eqs 23-24)
#   u_limit 1e6 rad/s^2 (the paper gives none)
# At 1000 Hz: r0 = 100, beta = 1000, 3.33e5, 3.125e7, r1 = 5e5, h1 = 0.005 s.
#
# One departure is forced and one defect is kept (shared notes "adrc-and-model.md"):
#  1. The NLSEF uses the stabilising sign (e = v - z). Eq 23 as printed is positive feedback.
#  2. The numbers are the paper's, so this NLESO self-oscillates under forward Euler
#     (|z1 - y| ~ 0.16 in a limit cycle, unit test unit.control.eso), and h1 = 5h asks for a
#     ~200 rad/s loop, far beyond the rotor's ~10 rad/s. Fly tuned.yaml for a working loop.
preset: paper
rate_hz: 1000
rule: paper
