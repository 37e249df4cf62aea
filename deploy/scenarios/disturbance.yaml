# Disturbance rejection: hover at trim, then a 1 N·m body-torque step about each axis in turn
# (x at 1 s, y at 4 s, z at 7 s; each stays on). Target: back within 0.5 deg of the reference
# within 0.5 s, peak deviation reported.
name: disturbance
description: 1 N·m body-torque steps about x, y, z in turn, tuned ADRC, sensor noise on
duration_s: 10.0
rates: {plant_hz: 1000, controller_hz: 1000, record_hz: 1000}
helicopter: ../config/helicopter/xcell60.yaml
sensors: ../config/sensors/default.yaml
controller: ../config/controller/tuned.yaml
recovery_tolerance_deg: 0.5
disturbances:
  - {type: torque, t_start_s: 1.0, torque_body_nm: [1.0, 0.0, 0.0]}
  - {type: torque, t_start_s: 4.0, torque_body_nm: [0.0, 1.0, 0.0]}
  - {type: torque, t_start_s: 7.0, torque_body_nm: [0.0, 0.0, 1.0]}
criteria:
  - {channel: roll, metric: disturbance_recovery_s, max: 0.5}
  - {channel: pitch, metric: disturbance_recovery_s, max: 0.5}
  - {channel: yaw, metric: disturbance_recovery_s, max: 0.5}
