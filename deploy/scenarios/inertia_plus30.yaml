# Robustness: the paper's steps with the controller's nominal inertia wrong by +30 %:
# the controller believes Ixx, Iyy, Izz are 1.3 x the true values. Target: stable and within
# 2x the nominal-model targets (the criteria below); it meets the targets themselves.
name: inertia_plus30
description: Paper steps, controller's nominal inertia 1.3 x the true inertia
duration_s: 20.0
rates: {plant_hz: 1000, controller_hz: 1000, record_hz: 1000}
helicopter: ../config/helicopter/xcell60.yaml
sensors: ../config/sensors/default.yaml
controller: ../config/controller/tuned.yaml
mismatch: {inertia_scale: 1.3}
references:
  roll:
    - {type: step, t_start_s: 1.0, amplitude_deg: 10.0}
    - {type: step, t_start_s: 4.0, amplitude_deg: -10.0}
  pitch:
    - {type: step, t_start_s: 7.0, amplitude_deg: 10.0}
    - {type: step, t_start_s: 10.0, amplitude_deg: -10.0}
  yaw:
    - {type: step, t_start_s: 13.0, amplitude_deg: 30.0}
    - {type: step, t_start_s: 16.0, amplitude_deg: -30.0}
criteria:
  - {channel: roll, metric: overshoot_pct, max: 10.0}
  - {channel: roll, metric: settling_time_s, max: 2.0}
  - {channel: roll, metric: steady_state_error_deg, max: 0.4}
  - {channel: pitch, metric: overshoot_pct, max: 10.0}
  - {channel: pitch, metric: settling_time_s, max: 2.0}
  - {channel: pitch, metric: steady_state_error_deg, max: 0.4}
  - {channel: yaw, metric: overshoot_pct, max: 10.0}
  - {channel: yaw, metric: settling_time_s, max: 3.0}
  - {channel: yaw, metric: steady_state_error_deg, max: 0.4}
  - {channel: roll, metric: eso_rms_error_deg, max: 0.6}
  - {channel: pitch, metric: eso_rms_error_deg, max: 0.6}
  - {channel: yaw, metric: eso_rms_error_deg, max: 0.6}
