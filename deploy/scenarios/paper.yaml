# The paper's attitude test (section 4): hover at trim at the rated rotor speed, then a
# reference applied to each channel separately. The paper gives no amplitudes or times; these
# are the issue's targets: 10 deg roll and pitch steps, a 30 deg yaw step, each held 3 s and
# returned to trim. Angles are relative to the hover trim attitude.
name: paper
description: Paper section 4 attitude test, one channel at a time, tuned ADRC, sensor noise on
duration_s: 20.0
rates: {plant_hz: 1000, controller_hz: 1000, record_hz: 1000}
helicopter: ../config/helicopter/xcell60.yaml
sensors: ../config/sensors/default.yaml
controller: ../config/controller/tuned.yaml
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
# The targets for the tuned preset on the nominal model with sensor noise, on every step.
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
  - {channel: roll, metric: eso_rms_error_deg, max: 0.3}
  - {channel: pitch, metric: eso_rms_error_deg, max: 0.3}
  - {channel: yaw, metric: eso_rms_error_deg, max: 0.3}
# Coupling: a channel's error move while another channel steps, as % of that step.
  - {channel: roll, metric: coupling_pct, max: 2.0}
  - {channel: pitch, metric: coupling_pct, max: 2.0}
  - {channel: yaw, metric: coupling_pct, max: 2.0}
