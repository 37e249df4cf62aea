#include "heli/sensors/noise.hpp"

#include <cmath>

namespace heli::sensors {

void TriaxialNoise::configure(const AxisNoise& noise, double sample_period_s, std::uint64_t seed) {
  noise_ = noise;
  // Discretised Wiener process: over one sample period T the bias increment has variance
  // sigma_rw^2 * T.
  walk_step_std_ = noise.bias_random_walk_std * std::sqrt(sample_period_s);
  seed_ = seed;
  reset();
}

void TriaxialNoise::reset() noexcept {
  rng_.seed(seed_);
  for (int i = 0; i < 3; ++i) bias_[i] = noise_.bias_initial_std * rng_.normal();
}

double TriaxialNoise::quantise_and_saturate(double x, double quantum, double range) noexcept {
  if (quantum > 0.0) {
    x = std::round(x / quantum) * quantum;
    if (range > 0.0) {
      // Largest whole number of LSBs within full scale, so saturated outputs stay on the grid.
      const double limit = std::floor(range / quantum) * quantum;
      x = std::fmin(std::fmax(x, -limit), limit);
    }
  } else if (range > 0.0) {
    x = std::fmin(std::fmax(x, -range), range);
  }
  return x;
}

Vec3 TriaxialNoise::apply(const Vec3& truth) noexcept {
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    // Draw both normals unconditionally: the sequence must not depend on which intensities are
    // zero (see the class comment).
    const double white = noise_.white_noise_std * rng_.normal();
    const double walk = walk_step_std_ * rng_.normal();
    out[i] = quantise_and_saturate(truth[i] + bias_[i] + white, noise_.quantum, noise_.range);
    bias_[i] += walk;
  }
  return out;
}

}  // namespace heli::sensors
