# Doublets and a sine per channel, like the reference signals of the paper's Figures 4-5.
name: doublets
description: Doublet and sine references per channel, tuned ADRC, sensor noise on
duration_s: 24.0
rates: {plant_hz: 1000, controller_hz: 1000, record_hz: 1000}
helicopter: ../config/helicopter/xcell60.yaml
sensors: ../config/sensors/default.yaml
controller: ../config/controller/tuned.yaml
references:
  roll:
    - {type: doublet, t_start_s: 1.0, amplitude_deg: 8.0, duration_s: 4.0}
    - {type: sine, t_start_s: 18.0, amplitude_deg: 5.0, duration_s: 5.0, period_s: 2.5}
  pitch:
    - {type: doublet, t_start_s: 6.0, amplitude_deg: 8.0, duration_s: 4.0}
    - {type: sine, t_start_s: 18.0, amplitude_deg: 5.0, duration_s: 5.0, period_s: 2.5}
  yaw:
    - {type: doublet, t_start_s: 11.0, amplitude_deg: 20.0, duration_s: 4.0}
    - {type: ramp, t_start_s: 16.0, amplitude_deg: 45.0, duration_s: 1.5}
