# The paper's preset with eq (23)'s NLSEF sign exactly as printed, U0 = -fhan(e1, e2, r1, h1)
# with e1 = z1 - v1, e2 = z2 - v2: positive feedback (defect 1 of the shared notes). Shipped as
# evidence, not to fly: the control study runs it on the paper test, where about half of the
# runs diverge and none comes to rest (unit.control.nlsef: the error grows on a double integrator).
preset: paper_literal
rate_hz: 1000
rule: paper
literal_paper_sign: true
