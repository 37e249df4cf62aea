# Ideal sensors for tests: every channel at the plant rate (1000 Hz), no delay, no noise, no
# bias, no quantisation, no saturation, no dropout: the controller sees the true state.
description: perfect sensors (tests and reference runs)
seed: 1

gyro:                              # body rates [rad/s]
  enabled: true
  rate_hz: 1000
  delay_s: 0.0
  dropout_probability: 0.0
  noise: {white_noise_std: 0.0, bias_initial_std: 0.0, bias_random_walk_std: 0.0, quantum: 0.0, range: 0.0}

accel:                             # specific force [m/s^2]
  enabled: true
  rate_hz: 1000
  delay_s: 0.0
  dropout_probability: 0.0
  noise: {white_noise_std: 0.0, bias_initial_std: 0.0, bias_random_walk_std: 0.0, quantum: 0.0, range: 0.0}

attitude:                          # Euler angles [rad]
  enabled: true
  rate_hz: 1000
  delay_s: 0.0
  dropout_probability: 0.0
  noise: {white_noise_std: 0.0, bias_initial_std: 0.0, bias_random_walk_std: 0.0, quantum: 0.0, range: 0.0}
