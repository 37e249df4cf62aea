// unit.math.random: the one random stream of the project (seeded mt19937_64, own uniform and
// Box-Muller normal variates, SplitMix64 seed derivation).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "heli/math/random.hpp"

namespace heli::math {
namespace {

constexpr int kManySamples = 200000;

TEST(Rng, GivenSameSeed_WhenDrawn_ThenBitIdenticalSequences) {
  // GIVEN two generators with the same seed
  Rng a(42);
  Rng b(42);
  // WHEN both draw a mix of uniforms and normals
  // THEN every value is bit-identical
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.uniform(), b.uniform());
    ASSERT_EQ(a.normal(), b.normal());
  }
}

TEST(Rng, GivenReseed_WhenDrawnAgain_ThenSequenceRestarts) {
  // GIVEN a generator that has drawn an odd number of normals (a cached variate is pending)
  Rng a(7);
  std::vector<double> first;
  for (int i = 0; i < 11; ++i) first.push_back(a.normal());
  // WHEN it is re-seeded with the same seed
  a.seed(7);
  // THEN the sequence restarts exactly (the cached variate was discarded)
  for (double v : first) ASSERT_EQ(a.normal(), v);
}

TEST(Rng, GivenUniform_WhenDrawnManyTimes_ThenInUnitIntervalWithMeanOneHalf) {
  // GIVEN a generator
  Rng rng(3);
  // WHEN 200k uniforms are drawn
  double sum = 0.0;
  double lo = 1.0;
  double hi = 0.0;
  for (int i = 0; i < kManySamples; ++i) {
    const double u = rng.uniform();
    sum += u;
    lo = std::fmin(lo, u);
    hi = std::fmax(hi, u);
  }
  // THEN all are in [0, 1) and the mean is 1/2 within 5 sigma (sigma = sqrt(1/12/n))
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(sum / kManySamples, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / kManySamples));
}

TEST(Rng, GivenNormal_WhenDrawnManyTimes_ThenMeanZeroAndUnitStd) {
  // GIVEN a generator
  Rng rng(11);
  // WHEN 200k normals are drawn
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int i = 0; i < kManySamples; ++i) {
    const double v = rng.normal();
    sum += v;
    sum_sq += v * v;
  }
  const double mean = sum / kManySamples;
  const double std_dev = std::sqrt(sum_sq / kManySamples - mean * mean);
  // THEN mean ~ 0 (5 sigma of the sample mean) and std within 1 %
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(static_cast<double>(kManySamples)));
  EXPECT_NEAR(std_dev, 1.0, 0.01);
}

TEST(DeriveSeed, GivenDifferentStreams_WhenDerived_ThenSeedsDiffer) {
  // GIVEN one user seed
  // WHEN seeds for streams 0..5 are derived
  // THEN they are pairwise different, and differ from the same streams of another seed
  for (std::uint64_t i = 0; i < 6; ++i) {
    for (std::uint64_t j = i + 1U; j < 6; ++j) EXPECT_NE(derive_seed(1, i), derive_seed(1, j));
    EXPECT_NE(derive_seed(1, i), derive_seed(2, i));
  }
}

}  // namespace
}  // namespace heli::math
