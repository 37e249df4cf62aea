# The study's sweep scenario: one held reference step per channel, then a 1 N·m body-torque step
# about each axis, so every sweep cell yields tracking (overshoot, rise, settling) and
# disturbance (peak, recovery, IAE) figures from one 12.5 s run. Each window ends at the next
# event: 2.5 s per step, 1.5 s per disturbance.
name: step_torque
description: 10/10/30 deg steps then 1 N·m torque steps about x, y, z; sensor noise on
duration_s: 12.5
rates: {plant_hz: 1000, controller_hz: 1000, record_hz: 1000}
helicopter: ../../config/helicopter/xcell60.yaml
sensors: ../../config/sensors/default.yaml
controller: ../../config/controller/tuned.yaml
recovery_tolerance_deg: 0.5
references:
  roll:
    - {type: step, t_start_s: 0.5, amplitude_deg: 10.0}
  pitch:
    - {type: step, t_start_s: 3.0, amplitude_deg: 10.0}
  yaw:
    - {type: step, t_start_s: 5.5, amplitude_deg: 30.0}
disturbances:
  - {type: torque, t_start_s: 8.0, torque_body_nm: [1.0, 0.0, 0.0]}
  - {type: torque, t_start_s: 9.5, torque_body_nm: [0.0, 1.0, 0.0]}
  - {type: torque, t_start_s: 11.0, torque_body_nm: [0.0, 0.0, 1.0]}
