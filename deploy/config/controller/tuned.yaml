# Linear ADRC (Gao 2003 bandwidth parameterisation) for the X-Cell-class helicopter at 1000 Hz.
# A starting point for closed-loop tuning, not a final tune.
#
# Sizing (see shared notes, note 3): the rotor's flapping lag tau_e ~ 0.1 s is a pole near
# 10 rad/s that the channel model y'' = f + U does not contain, so the controller bandwidth wc
# stays well below it: wc = 6 rad/s roll/pitch, 4 rad/s yaw (kp = wc^2, kd = 2 wc).
# Observer bandwidth omega0 ~ 7-10 x wc (Gao 2003), and omega0 * h = 0.04 << 0.5, the
# practical stability limit of a forward-Euler ESO.
# TD r [rad/s^2] limits the reference's acceleration: 10 rad/s^2 takes a 0.2 rad step in
# 2 sqrt(0.2/10) = 0.28 s. reference_feedforward adds the TD's acceleration to U0; without it
# the PD lags the TD's bang-bang profile and a step overshoots ~10 % (unit.control.adrc_channel).
# u_limit: |U| clamp [rad/s^2], below the cyclic authority (~1600 rad/s^2 per rad of lateral
# cyclic with L_lat ~ 300 N·m/rad and Ixx = 0.18 kg·m^2), so the actuator limits act first
# only for large demands.
preset: tuned
rate_hz: 1000
roll:
  td: {r: 10}
  eso: {type: linear, omega0: 40}
  nlsef: {type: linear, wc: 6}
  u_limit: 200
  reference_feedforward: true
pitch:
  td: {r: 10}
  eso: {type: linear, omega0: 40}
  nlsef: {type: linear, wc: 6}
  u_limit: 200
  reference_feedforward: true
yaw:
  td: {r: 5}
  eso: {type: linear, omega0: 40}
  nlsef: {type: linear, wc: 4}
  u_limit: 100
  reference_feedforward: true
