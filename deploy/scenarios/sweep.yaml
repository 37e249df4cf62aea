# A stepped-sine sweep on all three channels at once, up to the loop's bandwidth: whole periods
# at 0.25, 0.5, 0.75 and 1 Hz (a 10-90 % rise time of ~0.37 s puts the closed loop's -3 dB
# point near 0.35 / 0.37 s = 0.95 Hz). Each segment starts and ends at zero, so the reference
# is continuous. 5 deg on every channel keeps the reference's peak acceleration at 1 Hz,
# A (2 pi f)^2 = 3.4 rad/s^2, under each channel's TD bound (r = 6 roll/pitch, 5 yaw in the
# tuned preset): beyond it the TD, not the loop, limits what is flown. Angles are relative to
# the hover trim attitude.
# Criteria, against the reference as given (not the TD's shaped one), whole run: the error never
# reaches the amplitude (flying nothing would err by exactly that), and its rms stays under
# 2.5 deg, what a first-order loop of ~0.55 Hz bandwidth would reach on this sweep (error
# f / sqrt(f^2 + fb^2) of the amplitude at each step of the sweep).
name: sweep
description: Stepped-sine sweep 0.25-1 Hz on roll, pitch and yaw together, tuned ADRC, sensor noise on
duration_s: 18.0
rates: {plant_hz: 1000, controller_hz: 1000, record_hz: 1000}
helicopter: ../config/helicopter/xcell60.yaml
sensors: ../config/sensors/default.yaml
controller: ../config/controller/tuned.yaml
references:
  roll:
    - {type: sine, t_start_s: 1.0, amplitude_deg: 5.0, duration_s: 4.0, period_s: 4.0}
    - {type: sine, t_start_s: 5.0, amplitude_deg: 5.0, duration_s: 4.0, period_s: 2.0}
    - {type: sine, t_start_s: 9.0, amplitude_deg: 5.0, duration_s: 4.0, period_s: 1.3333333333}
    - {type: sine, t_start_s: 13.0, amplitude_deg: 5.0, duration_s: 4.0, period_s: 1.0}
  pitch:
    - {type: sine, t_start_s: 1.0, amplitude_deg: 5.0, duration_s: 4.0, period_s: 4.0}
    - {type: sine, t_start_s: 5.0, amplitude_deg: 5.0, duration_s: 4.0, period_s: 2.0}
    - {type: sine, t_start_s: 9.0, amplitude_deg: 5.0, duration_s: 4.0, period_s: 1.3333333333}
    - {type: sine, t_start_s: 13.0, amplitude_deg: 5.0, duration_s: 4.0, period_s: 1.0}
  yaw:
    - {type: sine, t_start_s: 1.0, amplitude_deg: 5.0, duration_s: 4.0, period_s: 4.0}
    - {type: sine, t_start_s: 5.0, amplitude_deg: 5.0, duration_s: 4.0, period_s: 2.0}
    - {type: sine, t_start_s: 9.0, amplitude_deg: 5.0, duration_s: 4.0, period_s: 1.3333333333}
    - {type: sine, t_start_s: 13.0, amplitude_deg: 5.0, duration_s: 4.0, period_s: 1.0}
criteria:
  - {channel: roll, metric: max_error_deg, max: 5.0}
  - {channel: pitch, metric: max_error_deg, max: 5.0}
  - {channel: yaw, metric: max_error_deg, max: 5.0}
  - {channel: roll, metric: rms_error_deg, max: 2.5}
  - {channel: pitch, metric: rms_error_deg, max: 2.5}
  - {channel: yaw, metric: rms_error_deg, max: 2.5}
