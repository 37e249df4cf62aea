# Sensors for the latency benchmark at 500 Hz: the sensor file of
# deploy/scenarios/bench_hover_500hz.yaml, which heli-bench flies while it measures latency.
# Not a characterised sensor set and not for flight evaluation: default.yaml (1000 Hz) moved
# to a 500 Hz plant rate (2 ms step). Derived from default.yaml:
#  - noise, bias, random walk, quantisation and range: the same numbers (the white noise is
#    per sample, as in default.yaml, and not rescaled for the lower sample rate);
#  - every channel at 500 Hz, the plant rate (a channel's rate must divide it);
#  - delays counted in plant steps as default.yaml counts them: the IMU one step
#    (0.002 s), the AHRS one step more for its filter (0.004 s). Delays must be
#    whole plant steps; default.yaml's 1 ms IMU delay is not one at 500 Hz.
description: default.yaml's MEMS IMU and AHRS at 500 Hz, for the latency benchmark
seed: 20240601

gyro:                              # body rates p, q, r [rad/s]
  enabled: true
  rate_hz: 500
  delay_s: 0.002
  dropout_probability: 0.0
  noise:
    white_noise_std: 0.0035        # [rad/s] per sample (~0.2 deg/s incl. vibration)
    bias_initial_std: 0.0017       # [rad/s] residual after calibration (~0.1 deg/s)
    bias_random_walk_std: 5.0e-5   # [rad/s/sqrt(s)]
    quantum: 2.66e-4               # [rad/s] 1 LSB at +-500 deg/s, 16 bit
    range: 8.727                   # [rad/s] +-500 deg/s full scale

accel:                             # specific force in body axes [m/s^2]
  enabled: true
  rate_hz: 500
  delay_s: 0.002
  dropout_probability: 0.0
  noise:
    white_noise_std: 0.05          # [m/s^2] per sample (~5 mg)
    bias_initial_std: 0.05         # [m/s^2] residual after calibration (~5 mg)
    bias_random_walk_std: 1.0e-3   # [m/s^2/sqrt(s)]
    quantum: 4.79e-3               # [m/s^2] 1 LSB at +-16 g, 16 bit
    range: 156.9                   # [m/s^2] +-16 g full scale

attitude:                          # AHRS roll, pitch, yaw [rad]
  enabled: true
  rate_hz: 500
  delay_s: 0.004
  dropout_probability: 0.0
  noise:
    white_noise_std: 8.7e-4        # [rad] ~0.05 deg per sample
    bias_initial_std: 1.7e-3       # [rad] ~0.1 deg alignment error
    bias_random_walk_std: 2.0e-5   # [rad/sqrt(s)] wander of the estimate
    quantum: 0.0                   # float output
    range: 0.0                     # no saturation
