#pragma once
// Reproducible random numbers for sensor emulation.
//
// WHY not <random>'s distributions: std::normal_distribution and std::uniform_real_distribution
// are implementation-defined, so the same seed gives different noise under libstdc++ and libc++.
// std::mt19937_64 itself is fully specified by the standard (seeding included), so we keep the
// engine and build the uniform and normal variates ourselves from its raw 64-bit output.
// Caveat: Box-Muller calls std::log, std::sqrt, std::cos and std::sin; std::sqrt is exact by
// IEEE 754, the others can differ in the last ulp between math libraries.
#include <cstdint>
#include <random>

namespace heli::sensors {

/// SplitMix64 finaliser (Steele, Lea & Flood 2014): turns (seed, stream id) into a well-mixed
/// seed so that neighbouring stream ids give unrelated Mersenne-Twister states.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream_id) noexcept;

/// mt19937_64 with our own uniform and Box-Muller normal variates.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) noexcept;

  /// Restarts the stream: same seed -> bit-identical sequence.
  void seed(std::uint64_t seed) noexcept;

  /// Raw 64 bits from the engine.
  std::uint64_t next_u64() noexcept { return engine_(); }

  /// Uniform in [0, 1): the top 53 bits scaled by 2^-53 (every double on that grid is equally
  /// likely, and 1.0 is never returned).
  double uniform() noexcept;

  /// Uniform in (0, 1]: used where 0 must be excluded (log in Box-Muller).
  double uniform_open_zero() noexcept;

  /// Standard normal N(0, 1) by the Box-Muller transform (Box & Muller 1958). Each transform
  /// yields two independent variates; the second is cached and returned by the next call.
  double normal() noexcept;

 private:
  std::mt19937_64 engine_;
  double cached_normal_{0.0};
  bool has_cached_{false};
};

}  // namespace heli::sensors
