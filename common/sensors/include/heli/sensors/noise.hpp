#pragma once
// Error model of a three-axis sensor: turn-on bias, bias random walk, white noise, saturation
// and quantisation (the usual IMU error budget, e.g. IEEE Std 952 / Woodman 2007 "An
// introduction to inertial navigation", sections 4-5).
#include <cstdint>

#include "heli/math/random.hpp"
#include "heli/math/rotation.hpp"
#include "heli/sensors/sensor_config.hpp"

namespace heli::sensors {

using heli::math::Vec3;

/// Applies an AxisNoise model to successive samples of a 3-vector.
///
/// Per sample n (time n*T after reset, T the sample period [s]):
///   y_n = sat(Q(x_n + b_n + w_n)),  w_n ~ N(0, white_noise_std^2),
///   b_0 ~ N(0, bias_initial_std^2),  b_{n+1} = b_n + bias_random_walk_std * sqrt(T) * N(0, 1),
/// so Var(b_n) = bias_initial_std^2 + bias_random_walk_std^2 * n * T (a discretised Wiener
/// process). Q rounds to the nearest multiple of `quantum`; sat clamps to the largest multiple
/// of `quantum` not above `range`, so outputs are always whole numbers of LSBs.
/// Every sample draws the same number of normals whatever the parameters, so changing one
/// intensity (even to 0) does not shift the rest of the random sequence.
class TriaxialNoise {
 public:
  /// `sample_period_s` > 0 [s]; the config must have passed validate().
  void configure(const AxisNoise& noise, double sample_period_s, std::uint64_t seed);

  /// Re-seeds the stream and redraws the turn-on bias: same seed -> bit-identical outputs.
  void reset() noexcept;

  /// One noisy sample of the true value `truth` [unit].
  Vec3 apply(const Vec3& truth) noexcept;

  /// Current bias [unit] (for tests and logs).
  const Vec3& bias() const noexcept { return bias_; }

  /// Rounds to the nearest multiple of `quantum` ([unit]; 0 = unchanged), then clamps to the
  /// saturation limit (range rounded down to whole LSBs; range 0 = none).
  static double quantise_and_saturate(double x, double quantum, double range) noexcept;

 private:
  AxisNoise noise_{};
  double walk_step_std_{0.0};  // bias_random_walk_std * sqrt(T) [unit]
  std::uint64_t seed_{0};
  math::Rng rng_{};
  Vec3 bias_{Vec3::Zero()};
};

}  // namespace heli::sensors
