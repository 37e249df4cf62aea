#include "heli/sensors/random.hpp"

#include <cmath>

#include "heli/math/rotation.hpp"

namespace heli::sensors {
namespace {

// SplitMix64 constants (Steele, Lea & Flood, "Fast splittable pseudorandom number generators",
// OOPSLA 2014; the same finaliser as java.util.SplittableRandom).
constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;
constexpr std::uint64_t kMix1 = 0xBF58476D1CE4E5B9ULL;
constexpr std::uint64_t kMix2 = 0x94D049BB133111EBULL;

// 2^-53: scaling the top 53 bits of a 64-bit word by it gives a uniform grid on [0, 1) whose
// spacing is the double resolution just below 1.
constexpr double kTwoPowMinus53 = 1.0 / 9007199254740992.0;
constexpr int kDiscardedBits = 11;  // 64 - 53 significand bits

constexpr double kTwoPi = 2.0 * heli::math::kPi;

}  // namespace

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream_id) noexcept {
  // Advance a SplitMix64 state by (stream_id + 1) gammas and finalise: distinct ids give
  // distinct, decorrelated 64-bit seeds even for seed = 0.
  std::uint64_t z = seed + (stream_id + 1U) * kGoldenGamma;
  z = (z ^ (z >> 30U)) * kMix1;
  z = (z ^ (z >> 27U)) * kMix2;
  return z ^ (z >> 31U);
}

Rng::Rng(std::uint64_t seed) noexcept : engine_(seed) {}

void Rng::seed(std::uint64_t seed) noexcept {
  engine_.seed(seed);
  cached_normal_ = 0.0;
  has_cached_ = false;
}

double Rng::uniform() noexcept {
  return static_cast<double>(engine_() >> kDiscardedBits) * kTwoPowMinus53;
}

double Rng::uniform_open_zero() noexcept {
  return static_cast<double>((engine_() >> kDiscardedBits) + 1U) * kTwoPowMinus53;
}

double Rng::normal() noexcept {
  if (has_cached_) {
    has_cached_ = false;
    return cached_normal_;
  }
  // Box-Muller: for u1 in (0, 1], u2 in [0, 1), r = sqrt(-2 ln u1) and angle 2*pi*u2 give two
  // independent N(0, 1) variates r*cos and r*sin. u1 excludes 0 so ln never sees it.
  const double u1 = uniform_open_zero();
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double angle = kTwoPi * u2;
  cached_normal_ = r * std::sin(angle);
  has_cached_ = true;
  return r * std::cos(angle);
}

}  // namespace heli::sensors
