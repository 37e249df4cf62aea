# Default sensors: a small-helicopter MEMS IMU (gyro + accelerometer) and an onboard AHRS.
#
# Units: gyro [rad/s], accel [m/s^2], attitude [rad]; rates [Hz]; delays [s]; random-walk
# intensities [unit/sqrt(s)]. Each noise block applies to all three axes of its sensor.
# Every channel's rate must divide the plant rate (1000 Hz in the shipped scenarios) and every
# delay must be a whole number of plant steps (1 ms).
#
# Sources and assumptions (typical consumer/industrial MEMS parts such as the ICM-42688-P,
# BMI088 and ADIS1646x families; the exact part is not modelled):
# - Gyro datasheet noise density ~0.003-0.004 deg/s/sqrt(Hz) gives ~1e-3 rad/s rms over a
#   ~500 Hz bandwidth. On a helicopter the rotor (167 rad/s = 27 Hz, tail 4.66x) shakes the
#   IMU through its soft mount; after the anti-alias filter the residual is taken as
#   ~0.2 deg/s per sample -> 0.0035 rad/s (assumption, several times the datasheet floor).
# - Gyro full scale +-500 deg/s (enough for attitude flight, not for 3D aerobatics):
#   range 8.727 rad/s; 16-bit ADC -> 65.5 LSB/(deg/s) -> 1 LSB = 0.01527 deg/s = 2.66e-4 rad/s.
# - Gyro turn-on bias after the usual at-rest calibration ~0.1 deg/s residual = 0.0017 rad/s;
#   bias instability of a few deg/h modelled as a random walk of 5e-5 rad/s/sqrt(s)
#   (drift ~4e-4 rad/s std after 60 s).
# - Accelerometer full scale +-16 g (rotor vibration peaks reach several g): range 156.9 m/s^2;
#   16-bit -> 2048 LSB/g -> 1 LSB = 4.79e-3 m/s^2. Noise 0.05 m/s^2 per sample (~5 mg incl.
#   vibration residue), residual bias 0.05 m/s^2 (~5 mg after calibration), bias random walk
#   1e-3 m/s^2/sqrt(s).
# - Attitude: an AHRS/complementary filter running on the flight computer at the IMU rate
#   (as PX4/ArduPilot estimators do), so 1000 Hz with the filter's one extra step of latency
#   on top of the IMU's: 2 ms. Standalone AHRS units output at 100-400 Hz instead; set
#   rate_hz: 200 to emulate one. White error 0.05 deg = 8.7e-4 rad; a slowly varying
#   alignment error of ~0.1 deg = 1.7e-3 rad at turn-on; gravity aiding bounds the drift in
#   reality, a small random walk (2e-5 rad/sqrt(s)) stands in for its wander over a run.
#   Float output: no quantisation, no saturation.
# - Transport delay: 1 ms (one plant step) for the IMU: sampling, SPI read and the driver's
#   low-pass filter group delay.
# - No dropout by default; set dropout_probability (0 <= p < 1) to emulate lost samples.
description: MEMS IMU (+-500 deg/s, +-16 g, 16-bit) and onboard AHRS at 1 kHz
seed: 20240601

gyro:                              # body rates p, q, r [rad/s]
  enabled: true
  rate_hz: 1000
  delay_s: 0.001
  dropout_probability: 0.0
  noise:
    white_noise_std: 0.0035        # [rad/s] per sample (~0.2 deg/s incl. vibration)
    bias_initial_std: 0.0017       # [rad/s] residual after calibration (~0.1 deg/s)
    bias_random_walk_std: 5.0e-5   # [rad/s/sqrt(s)]
    quantum: 2.66e-4               # [rad/s] 1 LSB at +-500 deg/s, 16 bit
    range: 8.727                   # [rad/s] +-500 deg/s full scale

accel:                             # specific force in body axes [m/s^2]
  enabled: true
  rate_hz: 1000
  delay_s: 0.001
  dropout_probability: 0.0
  noise:
    white_noise_std: 0.05          # [m/s^2] per sample (~5 mg)
    bias_initial_std: 0.05         # [m/s^2] residual after calibration (~5 mg)
    bias_random_walk_std: 1.0e-3   # [m/s^2/sqrt(s)]
    quantum: 4.79e-3               # [m/s^2] 1 LSB at +-16 g, 16 bit
    range: 156.9                   # [m/s^2] +-16 g full scale

attitude:                          # AHRS roll, pitch, yaw [rad]
  enabled: true
  rate_hz: 1000
  delay_s: 0.002
  dropout_probability: 0.0
  noise:
    white_noise_std: 8.7e-4        # [rad] ~0.05 deg per sample
    bias_initial_std: 1.7e-3       # [rad] ~0.1 deg alignment error
    bias_random_walk_std: 2.0e-5   # [rad/sqrt(s)] wander of the estimate
    quantum: 0.0                   # float output
    range: 0.0                     # no saturation
