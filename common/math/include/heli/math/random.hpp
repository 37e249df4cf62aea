#pragma once
// Reproducible random numbers, one definition for every random stream of a run (sensor noise,
// Dryden turbulence, the study's seeds and mismatch draws).
//
// WHY not <random>'s distributions: std::normal_distribution and std::uniform_real_distribution
// are implementation-defined, so the same seed gives different noise under libstdc++ and libc++.
// std::mt19937_64 itself is fully specified by the standard (seeding included), so we keep the
// engine and build the uniform and normal variates ourselves from its raw 64-bit output.
// Caveat: Box-Muller calls std::log, std::sqrt, std::cos and std::sin; std::sqrt is exact by
// IEEE 754, the others can differ in the last ulp between math libraries.
#include <cmath>
#include <cstdint>
#include <random>

#include "heli/math/rotation.hpp"

namespace heli::math {

// SplitMix64 constants (Steele, Lea & Flood, "Fast splittable pseudorandom number generators",
// OOPSLA 2014; the same finaliser as java.util.SplittableRandom).
constexpr std::uint64_t kSplitMixGamma = 0x9E3779B97F4A7C15ULL;
constexpr std::uint64_t kSplitMixMul1 = 0xBF58476D1CE4E5B9ULL;
constexpr std::uint64_t kSplitMixMul2 = 0x94D049BB133111EBULL;

/// SplitMix64 finaliser: turns (seed, stream id) into a well-mixed seed so that neighbouring
/// stream ids give unrelated Mersenne-Twister states, even for seed = 0.
inline std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream_id) noexcept {
  std::uint64_t z = seed + (stream_id + 1U) * kSplitMixGamma;
  z = (z ^ (z >> 30U)) * kSplitMixMul1;
  z = (z ^ (z >> 27U)) * kSplitMixMul2;
  return z ^ (z >> 31U);
}

/// mt19937_64 with our own uniform and Box-Muller normal variates.
class Rng {
 public:
  Rng() noexcept : engine_(0) {}
  explicit Rng(std::uint64_t seed) noexcept : engine_(seed) {}

  /// Restarts the stream: same seed -> bit-identical sequence.
  void seed(std::uint64_t seed) noexcept {
    engine_.seed(seed);
    cached_normal_ = 0.0;
    has_cached_ = false;
  }

  /// Raw 64 bits from the engine.
  std::uint64_t next_u64() noexcept { return engine_(); }

  /// Uniform in [0, 1): the top 53 bits scaled by 2^-53 (every double on that grid is equally
  /// likely, and 1.0 is never returned).
  double uniform() noexcept {
    return static_cast<double>(engine_() >> kDiscardedBits) * kTwoPowMinus53;
  }

  /// Uniform in (0, 1]: used where 0 must be excluded (log in Box-Muller).
  double uniform_open_zero() noexcept {
    return static_cast<double>((engine_() >> kDiscardedBits) + 1U) * kTwoPowMinus53;
  }

  /// Standard normal N(0, 1) by the Box-Muller transform (Box & Muller 1958). Each transform
  /// yields two independent variates; the second is cached and returned by the next call.
  double normal() noexcept {
    if (has_cached_) {
      has_cached_ = false;
      return cached_normal_;
    }
    // For u1 in (0, 1], u2 in [0, 1): r = sqrt(-2 ln u1) and angle 2 pi u2 give two independent
    // N(0, 1) variates r cos and r sin. u1 excludes 0 so ln never sees it.
    const double u1 = uniform_open_zero();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * kPi * u2;
    cached_normal_ = r * std::sin(angle);
    has_cached_ = true;
    return r * std::cos(angle);
  }

 private:
  // 2^-53: scaling the top 53 bits of a 64-bit word by it gives a uniform grid on [0, 1) whose
  // spacing is the double resolution just below 1.
  static constexpr double kTwoPowMinus53 = 1.0 / 9007199254740992.0;
  static constexpr int kDiscardedBits = 11;  // 64 - 53 significand bits

  std::mt19937_64 engine_;
  double cached_normal_{0.0};
  bool has_cached_{false};
};

}  // namespace heli::math
