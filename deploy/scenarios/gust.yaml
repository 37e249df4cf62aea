# Wind: a 1-cosine gust from the east (peak 3 m/s over 2 s) at 1 s, then Dryden turbulence
# (sigma 1.0, 1.0, 0.5 m/s NED) from 5 s, while holding the hover attitude.
name: gust
description: 1-cosine gust then Dryden turbulence at hover, tuned ADRC, sensor noise on
duration_s: 15.0
rates: {plant_hz: 1000, controller_hz: 1000, record_hz: 1000}
helicopter: ../config/helicopter/xcell60.yaml
sensors: ../config/sensors/default.yaml
controller: ../config/controller/tuned.yaml
disturbances:
  - {type: gust_1cos, t_start_s: 1.0, duration_s: 2.0, peak_ned_mps: [0.0, 3.0, 0.0]}
  - {type: dryden, t_start_s: 5.0, duration_s: 10.0, sigma_mps: [1.0, 1.0, 0.5], seed: 7}
criteria:
  - {channel: roll, metric: max_error_deg, max: 1.0}
  - {channel: pitch, metric: max_error_deg, max: 1.0}
  - {channel: yaw, metric: max_error_deg, max: 1.0}
