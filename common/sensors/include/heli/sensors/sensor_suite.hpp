#pragma once
// Emulated IMU + AHRS between the plant and the controller: per-channel sample rate with
// sample-and-hold, transport delay, lost samples and the TriaxialNoise error model.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "heli/math/random.hpp"
#include "heli/math/rotation.hpp"
#include "heli/sensors/noise.hpp"
#include "heli/sensors/sensor_config.hpp"

namespace heli::sensors {

using heli::math::Euler;
using heli::math::Vec3;

/// What the plant knows at one base step.
struct SensorTruth {
  double t_s{0.0};                              ///< [s] plant time of this step
  Vec3 rates_body_radps{Vec3::Zero()};          ///< body rates p, q, r [rad/s] (FRD)
  Vec3 specific_force_body_mps2{Vec3::Zero()};  ///< (F_aero+thrust)/m in body [m/s^2] (FRD)
  Euler euler{};                                ///< true ZYX attitude [rad]
};

/// What the controller sees at one base step. Between samples, and when a sample is lost,
/// the last received value is held.
struct SensorSample {
  double t_s{0.0};       ///< [s] time of this step (= SensorTruth::t_s)
  std::uint64_t seq{0};  ///< [-] base-step index since reset(), 0 at the first update()
  Vec3 gyro_radps{Vec3::Zero()};
  Vec3 accel_mps2{Vec3::Zero()};
  Euler attitude{};        ///< [rad] roll and yaw wrapped to (-pi, pi], pitch clamped to +-pi/2
  bool gyro_fresh{false};  ///< a new sample arrived this step (false: held value)
  bool accel_fresh{false};
  bool attitude_fresh{false};
  bool gyro_dropped{false};  ///< the sample due this step was lost; the held value is kept
  bool accel_dropped{false};
  bool attitude_dropped{false};
  double gyro_sample_t_s{0.0};      ///< [s] truth time at which the held gyro value was taken
  double accel_sample_t_s{0.0};     ///< [s] same for the accelerometer
  double attitude_sample_t_s{0.0};  ///< [s] same for the attitude
};

/// Channel identifiers (also the index of the channel's random streams).
enum class Channel : std::size_t { kGyro = 0, kAccel = 1, kAttitude = 2 };

/// One channel: decimation, delay line, dropout, noise. Internal to SensorSuite, public for
/// testing.
class SensorChannel {
 public:
  /// Output of one step.
  struct Output {
    Vec3 value{Vec3::Zero()};
    double sample_t_s{0.0};
    bool fresh{false};
    bool dropped{false};
  };

  /// `channel_id` selects the random streams; allocates the delay line (may throw).
  void configure(const ChannelConfig& config, double base_rate_hz, std::uint64_t seed,
                 std::uint64_t channel_id);
  void reset() noexcept;
  /// Step `k` (0-based since reset) with the true value `truth` taken at time `t_s`.
  Output update(std::uint64_t k, double t_s, const Vec3& truth) noexcept;
  /// For the attitude channel: the vector is (roll, pitch, yaw) [rad]; after noise, roll and
  /// yaw are wrapped to (-pi, pi] and pitch clamped to [-pi/2, pi/2] so the output is a valid
  /// ZYX triple (noise near +-pi must not produce 3.1416 + 0.001).
  void set_euler_wrapping(bool on) noexcept { wrap_euler_ = on; }

  std::uint64_t decimation() const noexcept { return decimation_; }
  std::uint64_t delay_steps() const noexcept { return delay_steps_; }
  std::uint64_t dropped_count() const noexcept { return dropped_count_; }
  const TriaxialNoise& noise() const noexcept { return noise_; }

 private:
  struct Slot {
    Vec3 value{Vec3::Zero()};
    double t_s{0.0};
    bool sampled{false};  // a sample was taken at this slot's step
    bool dropped{false};  // ... and it was lost
  };

  ChannelConfig config_{};
  std::uint64_t decimation_{1};
  std::uint64_t delay_steps_{0};
  std::uint64_t seed_{0};
  TriaxialNoise noise_{};
  math::Rng dropout_rng_{};
  std::vector<Slot> line_{};  // ring buffer of delay_steps_ + 1 slots, sized in configure()
  Output held_{};
  std::uint64_t dropped_count_{0};
  bool wrap_euler_{false};
};

/// The sensor suite the simulation calls once per plant step.
///
/// Timing, with D = base/rate and L = delay_s * base (both whole numbers after validate()):
///  - a sample is taken at steps k with k % D == 0 (k counts update() calls since reset());
///  - the sample taken at step k becomes visible at step k + L (the `fresh` flag is set then);
///  - with probability dropout_probability a sample is lost: at its arrival step `dropped` is
///    set instead of `fresh` and the held value stays.
/// Before the first sample has travelled through the delay line (k < L) the output holds the
/// noisy measurement of step 0, flagged neither fresh nor dropped: the sensor is taken to have
/// been running at the initial condition before t = 0, so the controller never sees zeros.
/// A disabled channel outputs zeros and never sets its flags.
class SensorSuite {
 public:
  /// Validates and preallocates the delay lines; throws std::invalid_argument.
  void configure(const SensorConfig& config, double base_rate_hz);
  /// Re-seeds every stream and clears the delay lines: same seed -> bit-identical sequence.
  void reset() noexcept;
  /// One base (plant) step. noexcept, no allocation.
  SensorSample update(const SensorTruth& truth) noexcept;

  /// Samples lost so far (all channels), counted at the step they would have arrived.
  std::uint64_t dropped_count() const noexcept;
  std::uint64_t dropped_count(Channel channel) const noexcept;
  const SensorChannel& channel(Channel channel) const noexcept;
  const SensorConfig& config() const noexcept { return config_; }
  double base_rate_hz() const noexcept { return base_rate_hz_; }

 private:
  SensorConfig config_{};
  double base_rate_hz_{0.0};
  std::array<SensorChannel, 3> channels_{};
  std::uint64_t step_{0};
};

}  // namespace heli::sensors
