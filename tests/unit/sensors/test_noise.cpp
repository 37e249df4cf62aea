// unit.sensors.noise: the three-axis error model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "heli/math/random.hpp"
#include "heli/sensors/noise.hpp"

namespace heli::sensors {
namespace {

constexpr int kManySamples = 200000;
constexpr double kSamplePeriod_s = 0.001;

struct Moments {
  double mean;
  double std;
};

Moments moments(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v;
  const double m = sum / static_cast<double>(x.size());
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return {m, std::sqrt(ss / static_cast<double>(x.size() - 1U))};
}

TEST(TriaxialNoise, GivenWhiteNoiseOnly_When200kSamples_ThenStdWithin5PercentAndMeanNearZero) {
  // GIVEN white noise 0.0035 rad/s per sample and no other error
  AxisNoise cfg;
  cfg.white_noise_std = 0.0035;
  TriaxialNoise noise;
  noise.configure(cfg, kSamplePeriod_s, 99);
  // WHEN 200k samples of a zero truth are taken
  std::vector<std::vector<double>> axes(3);
  for (int i = 0; i < kManySamples; ++i) {
    const Vec3 y = noise.apply(Vec3::Zero());
    for (int a = 0; a < 3; ++a) axes[static_cast<std::size_t>(a)].push_back(y[a]);
  }
  // THEN every axis has std within +-5 % of the configured value and mean ~ 0
  for (const auto& x : axes) {
    const Moments m = moments(x);
    EXPECT_NEAR(m.std, cfg.white_noise_std, 0.05 * cfg.white_noise_std);
    EXPECT_NEAR(m.mean, 0.0, 5.0 * cfg.white_noise_std / std::sqrt(double{kManySamples}));
  }
}

TEST(TriaxialNoise, GivenBiasRandomWalk_WhenManyRuns_ThenBiasVarianceGrowsLinearlyInTime) {
  // GIVEN only a bias random walk of 0.01 [unit/sqrt(s)], sampled at 1 kHz
  AxisNoise cfg;
  cfg.bias_random_walk_std = 0.01;
  constexpr int kRuns = 2000;
  constexpr int kStepsShort = 250;  // 0.25 s
  constexpr int kStepsLong = 1000;  // 1.0 s
  std::vector<double> at_short;
  std::vector<double> at_long;
  // WHEN 2000 independent runs (seeds) are advanced for 0.25 s and 1 s
  for (int run = 0; run < kRuns; ++run) {
    TriaxialNoise noise;
    noise.configure(cfg, kSamplePeriod_s, math::derive_seed(5, static_cast<std::uint64_t>(run)));
    Vec3 y = Vec3::Zero();
    for (int k = 0; k <= kStepsLong; ++k) {
      y = noise.apply(Vec3::Zero());  // output at sample k carries the bias after k increments
      if (k == kStepsShort) at_short.push_back(y[0]);
    }
    at_long.push_back(y[0]);
  }
  // THEN Var(b(t)) ~ sigma_rw^2 * t at both times (sample-variance bound +-15 %, ~5 sigma for
  // 2000 runs), and the ratio is ~ 4
  const double var_short = std::pow(moments(at_short).std, 2);
  const double var_long = std::pow(moments(at_long).std, 2);
  const double expect_short = cfg.bias_random_walk_std * cfg.bias_random_walk_std * 0.25;
  const double expect_long = cfg.bias_random_walk_std * cfg.bias_random_walk_std * 1.0;
  EXPECT_NEAR(var_short, expect_short, 0.15 * expect_short);
  EXPECT_NEAR(var_long, expect_long, 0.15 * expect_long);
  EXPECT_NEAR(var_long / var_short, 4.0, 0.8);
}

TEST(TriaxialNoise, GivenInitialBias_WhenManyResets_ThenBiasStdMatchesAndIsConstantWithoutWalk) {
  // GIVEN a turn-on bias of 0.02 and nothing else
  AxisNoise cfg;
  cfg.bias_initial_std = 0.02;
  std::vector<double> biases;
  // WHEN 5000 differently seeded models are configured and sampled twice
  for (std::uint64_t run = 0; run < 5000U; ++run) {
    TriaxialNoise noise;
    noise.configure(cfg, kSamplePeriod_s, math::derive_seed(8, run));
    const Vec3 y0 = noise.apply(Vec3::Zero());
    const Vec3 y1 = noise.apply(Vec3::Zero());
    // THEN without a random walk the bias does not change between samples
    ASSERT_EQ(y0[1], y1[1]);
    biases.push_back(y0[1]);
  }
  // THEN its spread over seeds is the configured std (within 5 %)
  EXPECT_NEAR(moments(biases).std, cfg.bias_initial_std, 0.05 * cfg.bias_initial_std);
}

TEST(TriaxialNoise, GivenQuantum_WhenSampled_ThenOutputsAreWholeMultiplesOfQuantum) {
  // GIVEN white noise of 10 LSB with a quantum of 1.07e-3
  AxisNoise cfg;
  cfg.white_noise_std = 0.0107;
  cfg.quantum = 1.07e-3;
  TriaxialNoise noise;
  noise.configure(cfg, kSamplePeriod_s, 1);
  // WHEN 10k samples of an off-grid truth are taken
  for (int i = 0; i < 10000; ++i) {
    const Vec3 y = noise.apply(Vec3(0.12345, -0.5, 1e-5));
    // THEN each component is an integer number of quanta
    for (int a = 0; a < 3; ++a) {
      const double lsb = y[a] / cfg.quantum;
      ASSERT_NEAR(lsb, std::round(lsb), 1e-9) << "axis " << a << " value " << y[a];
    }
  }
}

TEST(TriaxialNoise, GivenRange_WhenTruthBeyondFullScale_ThenOutputSaturates) {
  // GIVEN a range of 8.7 with and without a quantum of 0.5
  // WHEN values beyond full scale are converted
  // THEN they clamp to +-range (without quantum) or to the largest whole LSB within range
  EXPECT_EQ(TriaxialNoise::quantise_and_saturate(20.0, 0.0, 8.7), 8.7);
  EXPECT_EQ(TriaxialNoise::quantise_and_saturate(-20.0, 0.0, 8.7), -8.7);
  EXPECT_EQ(TriaxialNoise::quantise_and_saturate(20.0, 0.5, 8.7), 8.5);
  EXPECT_EQ(TriaxialNoise::quantise_and_saturate(-20.0, 0.5, 8.7), -8.5);
  EXPECT_EQ(TriaxialNoise::quantise_and_saturate(1.3, 0.5, 8.7), 1.5);
  EXPECT_EQ(TriaxialNoise::quantise_and_saturate(1.3, 0.0, 0.0), 1.3);
  // AND a noisy stream never leaves the range
  AxisNoise cfg;
  cfg.white_noise_std = 1.0;
  cfg.range = 2.0;
  TriaxialNoise noise;
  noise.configure(cfg, kSamplePeriod_s, 4);
  double peak = 0.0;
  for (int i = 0; i < 10000; ++i)
    peak = std::fmax(peak, noise.apply(Vec3(1.5, -1.5, 0.0)).cwiseAbs().maxCoeff());
  EXPECT_EQ(peak, 2.0);
}

TEST(TriaxialNoise, GivenSameSeed_WhenReset_ThenBitIdentical_AndDifferentSeedDiffers) {
  // GIVEN a full error model
  AxisNoise cfg{0.0035, 0.002, 5e-5, 2.66e-4, 8.7};
  TriaxialNoise a;
  TriaxialNoise b;
  TriaxialNoise c;
  a.configure(cfg, kSamplePeriod_s, 123);
  b.configure(cfg, kSamplePeriod_s, 123);
  c.configure(cfg, kSamplePeriod_s, 124);
  // WHEN 1000 samples are taken from each, and `a` is reset and sampled again
  std::vector<Vec3> first;
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const Vec3 truth(0.1 * i, 0.0, -0.2);
    const Vec3 ya = a.apply(truth);
    first.push_back(ya);
    ASSERT_EQ(ya, b.apply(truth));  // THEN same seed -> bit-identical
    if (ya != c.apply(truth)) ++differ;
  }
  a.reset();
  for (int i = 0; i < 1000; ++i)
    ASSERT_EQ(a.apply(Vec3(0.1 * i, 0.0, -0.2)), first[static_cast<std::size_t>(i)]);
  // THEN a different seed gives a different sequence (almost every sample differs)
  EXPECT_GT(differ, 900);
}

TEST(TriaxialNoise, GivenZeroIntensities_WhenSampled_ThenOutputEqualsTruth) {
  // GIVEN no error terms
  TriaxialNoise noise;
  noise.configure(AxisNoise{}, kSamplePeriod_s, 9);
  // WHEN sampled
  const Vec3 truth(0.3, -1.2, 9.81);
  // THEN the truth passes through exactly
  EXPECT_EQ(noise.apply(truth), truth);
  EXPECT_EQ(noise.apply(truth), truth);
}

}  // namespace
}  // namespace heli::sensors
