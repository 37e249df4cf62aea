# The hardware-in-the-loop rehearsal: the paper's one-channel-at-a-time steps, shortened, for a
# plant that is not the one the controller was tuned on. Meant for
#   heli-launch --plant heli-plant-linear --mode realtime --scenario deploy/scenarios/hil_linear.yaml
# where heli-plant-linear (deploy/config/helicopter/linear_hover.yaml) stands in for a hardware
# bridge. The controller keeps its nominal model (xcell60.yaml); angles are relative to hover
# trim. No disturbances: a bench cannot apply them.
name: hil_linear
description: Steps per channel on a replaced plant (linear hover model or hardware), realtime
duration_s: 12.0
rates: {plant_hz: 1000, controller_hz: 1000, record_hz: 1000}
helicopter: ../config/helicopter/xcell60.yaml
sensors: ../config/sensors/default.yaml
controller: ../config/controller/tuned.yaml
references:
  roll:
    - {type: step, t_start_s: 1.0, amplitude_deg: 10.0}
    - {type: step, t_start_s: 3.5, amplitude_deg: -10.0}
  pitch:
    - {type: step, t_start_s: 5.0, amplitude_deg: 10.0}
    - {type: step, t_start_s: 7.5, amplitude_deg: -10.0}
  yaw:
    - {type: step, t_start_s: 9.0, amplitude_deg: 30.0}
# Looser than paper.yaml's: the plant differs from the controller's nominal model (no
# translation, first-order flapping only), as real hardware will.
criteria:
  - {channel: roll, metric: overshoot_pct, max: 10.0}
  - {channel: roll, metric: settling_time_s, max: 1.5}
  - {channel: pitch, metric: overshoot_pct, max: 10.0}
  - {channel: pitch, metric: settling_time_s, max: 1.5}
  - {channel: yaw, metric: overshoot_pct, max: 10.0}
  - {channel: yaw, metric: settling_time_s, max: 2.0}
