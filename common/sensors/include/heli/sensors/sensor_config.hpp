#pragma once
// Configuration of the emulated IMU (gyro, accelerometer) and AHRS (attitude) channels.
#include <cstdint>

namespace heli::sensors {

/// Error model of one three-axis sensor; the same numbers apply to each of its three axes.
/// [unit] is the sensor's own unit: gyro [rad/s], accel [m/s^2], attitude [rad].
struct AxisNoise {
  double white_noise_std{0.0};       ///< [unit] standard deviation of the white noise per sample
  double bias_initial_std{0.0};      ///< [unit] std of the turn-on bias, drawn once at reset()
  double bias_random_walk_std{0.0};  ///< [unit/sqrt(s)] bias random-walk intensity: bias variance
                                     ///< grows by bias_random_walk_std^2 per second
  double quantum{0.0};               ///< [unit] quantisation step (1 LSB); 0 = no quantisation
  double range{0.0};                 ///< [unit] full-scale saturation |x| <= range; 0 = none
};

/// One sensor channel: sampling, transport delay, lost samples, error model.
struct ChannelConfig {
  bool enabled{true};               ///< false: the channel never produces a sample (outputs stay 0)
  double rate_hz{1000.0};           ///< [Hz] sample rate; must divide the base (plant) rate exactly
  double delay_s{0.0};              ///< [s] transport delay; a whole number of base steps
  double dropout_probability{0.0};  ///< [-] probability that a sample is lost, in [0, 1)
  AxisNoise noise{};
};

/// The whole sensor suite. Each channel draws from its own random streams derived from `seed`,
/// so disabling or re-tuning one channel leaves the others' noise unchanged.
struct SensorConfig {
  std::uint64_t seed{1};
  ChannelConfig gyro{};      ///< body rates p, q, r [rad/s]
  ChannelConfig accel{};     ///< body specific force [m/s^2]
  ChannelConfig attitude{};  ///< AHRS Euler angles roll, pitch, yaw [rad]
};

/// Limits of the accepted configuration.
constexpr double kMaxDelaySteps = 100000.0;  ///< bounds the delay-line memory (100 s at 1 kHz)
/// Relative tolerance when checking that base/rate and delay*base are whole numbers: YAML
/// decimal text such as 0.002 is not exact in binary.
constexpr double kWholeNumberTolerance = 1e-9;

/// Throws std::invalid_argument naming the field path, the value and what is accepted, e.g.
/// "gyro.rate_hz: got 300, accepted: a divisor of 1000 Hz (1000/rate a whole number)".
/// `base_rate_hz` is the plant step rate at which SensorSuite::update() is called [Hz].
void validate(const SensorConfig& config, double base_rate_hz);

/// Checks one channel; `name` prefixes the field paths in messages ("gyro").
void validate(const ChannelConfig& channel, const char* name, double base_rate_hz);

/// Perfect sensors: all channels enabled at the base rate, no delay, noise, dropout or limits.
SensorConfig ideal_sensor_config(double base_rate_hz);

}  // namespace heli::sensors
