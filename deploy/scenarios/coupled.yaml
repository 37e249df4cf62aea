# All three channels at once, as a pilot flies: steps on roll, pitch and yaw together and back,
# then a roll doublet while pitch steps and yaw ramps. The criteria are the single-axis targets
# of paper.yaml on every step, with the channels moving together, and at most 5 % coupling (a
# channel's error move while another channel's reference jumps, as % of that jump). Angles are
# relative to the hover trim attitude.
name: coupled
description: Simultaneous steps, then a roll doublet while pitch steps and yaw ramps; tuned ADRC, sensor noise on
duration_s: 16.0
rates: {plant_hz: 1000, controller_hz: 1000, record_hz: 1000}
helicopter: ../config/helicopter/xcell60.yaml
sensors: ../config/sensors/default.yaml
controller: ../config/controller/tuned.yaml
references:
  roll:
    - {type: step, t_start_s: 1.0, amplitude_deg: 10.0}
    - {type: step, t_start_s: 4.0, amplitude_deg: -10.0}
    - {type: doublet, t_start_s: 7.0, amplitude_deg: 8.0, duration_s: 4.0}
  pitch:
    - {type: step, t_start_s: 1.0, amplitude_deg: 10.0}
    - {type: step, t_start_s: 4.0, amplitude_deg: -10.0}
    - {type: step, t_start_s: 7.5, amplitude_deg: 8.0}
    - {type: step, t_start_s: 12.0, amplitude_deg: -8.0}
  yaw:
    - {type: step, t_start_s: 1.0, amplitude_deg: 30.0}
    - {type: step, t_start_s: 4.0, amplitude_deg: -30.0}
    - {type: ramp, t_start_s: 7.0, amplitude_deg: 45.0, duration_s: 3.0}
criteria:
  - {channel: roll, metric: overshoot_pct, max: 5.0}
  - {channel: roll, metric: settling_time_s, max: 1.0}
  - {channel: roll, metric: steady_state_error_deg, max: 0.2}
  - {channel: pitch, metric: overshoot_pct, max: 5.0}
  - {channel: pitch, metric: settling_time_s, max: 1.0}
  - {channel: pitch, metric: steady_state_error_deg, max: 0.2}
  - {channel: yaw, metric: overshoot_pct, max: 5.0}
  - {channel: yaw, metric: settling_time_s, max: 1.5}
  - {channel: yaw, metric: steady_state_error_deg, max: 0.2}
  - {channel: roll, metric: coupling_pct, max: 5.0}
  - {channel: pitch, metric: coupling_pct, max: 5.0}
  - {channel: yaw, metric: coupling_pct, max: 5.0}
