# X-Cell 60 class helicopter: attitude dynamics linearised about hover, for heli-plant-linear
# (the independent second plant that proves the plant contract, docs/hil-contract.md).
#
# Model (common/linear_hover): rigid-body rates driven by first-order tip-path-plane flapping
# (the hybrid rotor-fuselage form of Mettler, Tischler and Kanade 2002), rate-limited first-order
# servos, no translation. Every linear term acts on the deviation from the trim point below.
#
# Source of the values: the stability and control derivatives of deploy/config/helicopter/
# xcell60.yaml at hover (central finite differences of its full nonlinear model), rounded to two
# or three significant figures. tests/unit/linear_hover checks them against that linearisation.
# Terms below 0.2 1/s (the fuselage's own roll and pitch damping, translation couplings) are
# dropped: this model is deliberately simpler than the plant the controller was tuned on.
description: X-Cell 60 hover, linearised attitude dynamics with first-order flapping and servos
trim:                          # the hover this model is linearised about
  roll_rad: -0.0784            # [rad] tail-rotor side force balanced by a left-down roll
  pitch_rad: 0.0011            # [rad]
  command_rad:                 # blade pitch at hover [rad]
    collective: 0.0985
    lon_cyclic: -0.00025
    lat_cyclic: -0.0018
    pedal: 0.1985
roll:
  l_p_per_s: 0.0               # [1/s] fuselage roll damping (-0.013, dropped)
  l_r_per_s: 0.144             # [1/s] yaw rate -> roll (tail rotor above the cg)
  l_b_per_s2: 407.0            # [1/s^2] ~ (K_beta + T h_mr) / I_xx = (54 + 80.4*0.235) / 0.18 = 405
  l_pedal_per_s2: 21.4         # [1/s^2 per rad] tail-rotor thrust acting above the cg
pitch:
  m_q_per_s: 0.0               # [1/s] fuselage pitch damping (-0.076, dropped)
  m_a_per_s2: 215.0            # [1/s^2] ~ (K_beta + T h_mr) / I_yy = 214
yaw:
  n_r_per_s: -1.05             # [1/s] tail-rotor and fin damping
  n_pedal_per_s2: -156.0       # [1/s^2 per rad] pedal > 0 pushes the tail right: nose left
  n_collective_per_s2: 151.0   # [1/s^2 per rad] main-rotor torque reaction
flapping:
  time_constant_s: 0.1         # [s] tau_e with stabiliser bar
  a_lon: 4.2                   # [rad/rad] steady a1s per lon cyclic
  b_lat: 4.2                   # [rad/rad] steady b1s per lat cyclic
servo:
  time_constant_s: 0.025       # [s]
  rate_limit_radps: 6.0        # [rad/s] of blade pitch
limits:                        # blade-pitch travel [rad]
  collective: {min_rad: -0.1745, max_rad: 0.2618}
  lon_cyclic: {min_rad: -0.06, max_rad: 0.06}
  lat_cyclic: {min_rad: -0.06, max_rad: 0.06}
  pedal: {min_rad: -0.4, max_rad: 0.4}
gravity_mps2: 9.81             # [m/s^2]
