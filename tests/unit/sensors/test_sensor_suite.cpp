// unit.sensors.sensor_suite: sampling, hold, delay, dropout, reproducibility and validation of
// the emulated IMU + AHRS.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "error_message.hpp"
#include "heli/sensors/sensor_suite.hpp"

namespace heli::sensors {
namespace {

constexpr double kBaseRate_hz = 1000.0;
constexpr double kStep_s = 1.0 / kBaseRate_hz;

SensorTruth ramp_truth(std::uint64_t k) {
  const double t = static_cast<double>(k) * kStep_s;
  SensorTruth truth;
  truth.t_s = t;
  truth.rates_body_radps = Vec3(t, 2.0 * t, -t);
  truth.specific_force_body_mps2 = Vec3(0.0, 0.0, -9.81 + t);
  truth.euler = Euler{0.1 * t, -0.1 * t, 0.5 * t};
  return truth;
}

SensorConfig noisy_config() {
  SensorConfig c = ideal_sensor_config(kBaseRate_hz);
  c.seed = 2024;
  c.gyro.noise = AxisNoise{0.0035, 0.002, 5e-5, 2.66e-4, 8.7};
  c.accel.noise = AxisNoise{0.05, 0.05, 1e-3, 4.79e-3, 156.9};
  c.attitude.noise = AxisNoise{8.7e-4, 1.7e-3, 2e-5, 0.0, 0.0};
  return c;
}

/// A suite configured with `c` at the base rate.
SensorSuite configured(const SensorConfig& c) {
  SensorSuite suite;
  suite.configure(c, kBaseRate_hz);
  return suite;
}

std::string validation_message(const SensorConfig& c) {
  return test::error_message<std::invalid_argument>([&] { validate(c, kBaseRate_hz); });
}

TEST(SensorSuite, GivenIdealConfig_WhenUpdated_ThenOutputsEqualTruthAndAreFreshEveryStep) {
  // GIVEN ideal sensors at the base rate
  SensorSuite suite = configured(ideal_sensor_config(kBaseRate_hz));
  for (std::uint64_t k = 0; k < 50U; ++k) {
    // WHEN one step is taken
    const SensorTruth truth = ramp_truth(k);
    const SensorSample s = suite.update(truth);
    // THEN the truth passes through unchanged, fresh, with the step index as seq
    ASSERT_EQ(s.seq, k);
    ASSERT_EQ(s.t_s, truth.t_s);
    ASSERT_EQ(s.gyro_radps, truth.rates_body_radps);
    ASSERT_EQ(s.accel_mps2, truth.specific_force_body_mps2);
    ASSERT_EQ(s.attitude.roll_rad, truth.euler.roll_rad);
    ASSERT_EQ(s.attitude.pitch_rad, truth.euler.pitch_rad);
    ASSERT_EQ(s.attitude.yaw_rad, truth.euler.yaw_rad);
    ASSERT_TRUE(s.gyro_fresh && s.accel_fresh && s.attitude_fresh);
    ASSERT_FALSE(s.gyro_dropped || s.accel_dropped || s.attitude_dropped);
  }
}

TEST(SensorSuite, Given250HzGyroOn1kHzBase_WhenUpdated_ThenFreshEveryFourthStepAndHeldBetween) {
  // GIVEN a 250 Hz gyro, other channels at 1 kHz
  SensorConfig c = ideal_sensor_config(kBaseRate_hz);
  c.gyro.rate_hz = 250.0;
  SensorSuite suite = configured(c);
  Vec3 last_sampled = Vec3::Zero();
  for (std::uint64_t k = 0; k < 40U; ++k) {
    // WHEN stepped
    const SensorSample s = suite.update(ramp_truth(k));
    // THEN fresh exactly at k % 4 == 0, holding the value of the last such step in between
    ASSERT_EQ(s.gyro_fresh, k % 4U == 0U) << "k=" << k;
    if (s.gyro_fresh) {
      last_sampled = ramp_truth(k).rates_body_radps;
    }
    ASSERT_EQ(s.gyro_radps, last_sampled) << "k=" << k;
    ASSERT_TRUE(s.accel_fresh);
  }
}

TEST(SensorSuite, GivenDelayOf3Steps_WhenRampTruth_ThenOutputIsTruthThreeStepsEarlier) {
  // GIVEN a 3 ms gyro delay and a 2 ms attitude delay at 1 kHz
  SensorConfig c = ideal_sensor_config(kBaseRate_hz);
  c.gyro.delay_s = 0.003;
  c.attitude.delay_s = 0.002;
  SensorSuite suite = configured(c);
  EXPECT_EQ(suite.channel(Channel::kGyro).delay_steps(), 3U);
  for (std::uint64_t k = 0; k < 30U; ++k) {
    // WHEN stepped with a ramp
    const SensorSample s = suite.update(ramp_truth(k));
    // THEN before the first sample arrives the step-0 value is held, not fresh ...
    if (k < 3U) {
      ASSERT_FALSE(s.gyro_fresh);
      ASSERT_EQ(s.gyro_radps, ramp_truth(0).rates_body_radps);
    } else {
      // ... and afterwards the output is exactly the truth of step k - 3, stamped with its time
      ASSERT_TRUE(s.gyro_fresh);
      ASSERT_EQ(s.gyro_radps, ramp_truth(k - 3U).rates_body_radps) << "k=" << k;
      ASSERT_EQ(s.gyro_sample_t_s, ramp_truth(k - 3U).t_s);
    }
    if (k >= 2U) {
      ASSERT_EQ(s.attitude.yaw_rad, ramp_truth(k - 2U).euler.yaw_rad);
    }
    ASSERT_EQ(s.accel_mps2, ramp_truth(k).specific_force_body_mps2);  // undelayed channel
  }
}

TEST(SensorSuite, GivenDelayAndDecimation_WhenUpdated_ThenFreshFlagsShiftedByDelay) {
  // GIVEN a 200 Hz attitude with 2 ms delay
  SensorConfig c = ideal_sensor_config(kBaseRate_hz);
  c.attitude.rate_hz = 200.0;
  c.attitude.delay_s = 0.002;
  SensorSuite suite = configured(c);
  for (std::uint64_t k = 0; k < 40U; ++k) {
    // WHEN stepped
    const SensorSample s = suite.update(ramp_truth(k));
    // THEN new samples arrive at k = 2, 7, 12, ... carrying the truth of k - 2
    const bool expect_fresh = k >= 2U && (k - 2U) % 5U == 0U;
    ASSERT_EQ(s.attitude_fresh, expect_fresh) << "k=" << k;
    if (expect_fresh) {
      ASSERT_EQ(s.attitude.roll_rad, ramp_truth(k - 2U).euler.roll_rad);
    }
  }
}

TEST(SensorSuite, GivenDropoutProbability_WhenManySteps_ThenLostFractionWithinBinomialBounds) {
  // GIVEN a 20 % dropout on the accelerometer
  constexpr double kP = 0.2;
  constexpr std::uint64_t kSteps = 100000;
  SensorConfig c = ideal_sensor_config(kBaseRate_hz);
  c.accel.dropout_probability = kP;
  SensorSuite suite = configured(c);
  // WHEN 100k steps are run
  std::uint64_t dropped_flags = 0;
  std::uint64_t fresh_flags = 0;
  Vec3 held = Vec3::Zero();
  for (std::uint64_t k = 0; k < kSteps; ++k) {
    const SensorSample s = suite.update(ramp_truth(k));
    ASSERT_NE(s.accel_fresh, s.accel_dropped);  // each step's sample is either delivered or lost
    if (s.accel_dropped) {
      ++dropped_flags;
      if (k > 0U) {
        ASSERT_EQ(s.accel_mps2, held);  // lost: the previous value is held
      }
    } else {
      ++fresh_flags;
    }
    held = s.accel_mps2;
  }
  // THEN the lost fraction is p within 5 binomial sigmas, counted consistently, gyro unaffected
  const double n = static_cast<double>(kSteps);
  const double fraction = static_cast<double>(dropped_flags) / n;
  EXPECT_NEAR(fraction, kP, 5.0 * std::sqrt(kP * (1.0 - kP) / n));
  EXPECT_EQ(suite.dropped_count(), dropped_flags);
  EXPECT_EQ(suite.dropped_count(Channel::kAccel), dropped_flags);
  EXPECT_EQ(suite.dropped_count(Channel::kGyro), 0U);
  EXPECT_EQ(fresh_flags + dropped_flags, kSteps);
}

TEST(SensorSuite, GivenSameSeed_WhenResetAndRerun_ThenBitIdentical_AndOtherSeedDiffers) {
  // GIVEN two suites with the same noisy config and one with another seed
  SensorConfig c = noisy_config();
  c.gyro.dropout_probability = 0.1;
  SensorSuite a;
  SensorSuite b;
  SensorSuite other;
  a.configure(c, kBaseRate_hz);
  b.configure(c, kBaseRate_hz);
  c.seed += 1U;
  other.configure(c, kBaseRate_hz);
  // WHEN run for 2000 steps (and `a` again after reset)
  std::vector<SensorSample> first;
  int differ = 0;
  for (std::uint64_t k = 0; k < 2000U; ++k) {
    const SensorSample sa = a.update(ramp_truth(k));
    const SensorSample sb = b.update(ramp_truth(k));
    const SensorSample so = other.update(ramp_truth(k));
    // THEN same seed -> bit-identical outputs and flags
    ASSERT_EQ(sa.gyro_radps, sb.gyro_radps);
    ASSERT_EQ(sa.accel_mps2, sb.accel_mps2);
    ASSERT_EQ(sa.attitude.yaw_rad, sb.attitude.yaw_rad);
    ASSERT_EQ(sa.gyro_dropped, sb.gyro_dropped);
    if (sa.accel_mps2 != so.accel_mps2) ++differ;
    first.push_back(sa);
  }
  a.reset();
  for (std::uint64_t k = 0; k < 2000U; ++k) {
    const SensorSample s = a.update(ramp_truth(k));
    const SensorSample& f = first[static_cast<std::size_t>(k)];
    ASSERT_EQ(s.gyro_radps, f.gyro_radps);
    ASSERT_EQ(s.attitude.roll_rad, f.attitude.roll_rad);
    ASSERT_EQ(s.gyro_dropped, f.gyro_dropped);
    ASSERT_EQ(s.seq, k);
  }
  // THEN another seed gives different noise
  EXPECT_GT(differ, 1900);
}

TEST(SensorSuite, GivenGyroDisabled_WhenRun_ThenAccelNoiseUnchangedAndGyroSilent) {
  // GIVEN the same noisy config with and without the gyro
  SensorConfig with_gyro = noisy_config();
  SensorConfig without_gyro = with_gyro;
  without_gyro.gyro.enabled = false;
  SensorSuite a;
  SensorSuite b;
  a.configure(with_gyro, kBaseRate_hz);
  b.configure(without_gyro, kBaseRate_hz);
  for (std::uint64_t k = 0; k < 1000U; ++k) {
    // WHEN both are run
    const SensorSample sa = a.update(ramp_truth(k));
    const SensorSample sb = b.update(ramp_truth(k));
    // THEN the other channels' noise is bit-identical (separate streams) ...
    ASSERT_EQ(sa.accel_mps2, sb.accel_mps2);
    ASSERT_EQ(sa.attitude.pitch_rad, sb.attitude.pitch_rad);
    // ... and the disabled gyro outputs zeros with no flags
    ASSERT_EQ(sb.gyro_radps, Vec3::Zero());
    ASSERT_FALSE(sb.gyro_fresh || sb.gyro_dropped);
  }
}

TEST(SensorSuite, GivenYawNearPi_WhenNoiseAdded_ThenYawWrappedIntoMinusPiPi) {
  // GIVEN attitude noise of 1e-3 rad and a true yaw 1e-4 rad below +pi
  SensorConfig c = ideal_sensor_config(kBaseRate_hz);
  c.attitude.noise.white_noise_std = 1e-3;
  SensorSuite suite = configured(c);
  SensorTruth truth;
  truth.euler.yaw_rad = heli::math::kPi - 1e-4;
  truth.euler.roll_rad = -heli::math::kPi + 1e-4;
  truth.euler.pitch_rad = 0.5 * heli::math::kPi - 1e-4;
  int wrapped = 0;
  for (int k = 0; k < 2000; ++k) {
    // WHEN sampled
    const SensorSample s = suite.update(truth);
    // THEN yaw and roll stay in (-pi, pi] and pitch within +-pi/2; about half the yaws wrapped
    ASSERT_GT(s.attitude.yaw_rad, -heli::math::kPi);
    ASSERT_LE(s.attitude.yaw_rad, heli::math::kPi);
    ASSERT_GT(s.attitude.roll_rad, -heli::math::kPi);
    ASSERT_LE(s.attitude.roll_rad, heli::math::kPi);
    ASSERT_LE(s.attitude.pitch_rad, 0.5 * heli::math::kPi);
    if (s.attitude.yaw_rad < 0.0) ++wrapped;
  }
  EXPECT_GT(wrapped, 600);
  EXPECT_LT(wrapped, 1400);
}

TEST(SensorSuite, GivenNoisyGyro_WhenHoverTruth_ThenNoiseStdMatchesConfig) {
  // GIVEN the noisy config without bias
  SensorConfig c = noisy_config();
  c.gyro.noise.bias_initial_std = 0.0;
  c.gyro.noise.bias_random_walk_std = 0.0;
  SensorSuite suite = configured(c);
  // WHEN 100k steps at zero rates are sampled
  double ss = 0.0;
  constexpr int kN = 100000;
  for (int k = 0; k < kN; ++k) ss += std::pow(suite.update(SensorTruth{}).gyro_radps.x(), 2);
  // THEN the rms is the white noise std (quantisation adds q^2/12, negligible) within 5 %
  EXPECT_NEAR(std::sqrt(ss / kN), 0.0035, 0.05 * 0.0035);
}

TEST(SensorConfigValidate, GivenBadFields_WhenValidated_ThenMessageNamesFieldValueAndAccepted) {
  // GIVEN configs each with one bad field
  // WHEN validated
  // THEN the message names the field path, the value and what is accepted
  SensorConfig c = ideal_sensor_config(kBaseRate_hz);
  EXPECT_EQ(validation_message(c), "");

  c.gyro.rate_hz = 300.0;
  std::string m = validation_message(c);
  EXPECT_NE(m.find("gyro.rate_hz: got 300, accepted: a divisor of 1000 Hz"), std::string::npos)
      << m;

  c = ideal_sensor_config(kBaseRate_hz);
  c.accel.rate_hz = 2000.0;
  EXPECT_NE(validation_message(c).find("accel.rate_hz: got 2000"), std::string::npos);

  c = ideal_sensor_config(kBaseRate_hz);
  c.attitude.delay_s = 0.0015;
  m = validation_message(c);
  EXPECT_NE(m.find("attitude.delay_s: got 0.0015, accepted: a whole number of base steps"),
            std::string::npos)
      << m;

  c = ideal_sensor_config(kBaseRate_hz);
  c.attitude.delay_s = -0.001;
  EXPECT_NE(validation_message(c).find("attitude.delay_s: got -0.001"), std::string::npos);

  c = ideal_sensor_config(kBaseRate_hz);
  c.gyro.dropout_probability = 1.0;
  EXPECT_NE(validation_message(c).find("gyro.dropout_probability: got 1"), std::string::npos);

  c = ideal_sensor_config(kBaseRate_hz);
  c.accel.noise.white_noise_std = -0.1;
  EXPECT_NE(validation_message(c).find("accel.noise.white_noise_std: got -0.1, accepted: >= 0"),
            std::string::npos);

  c = ideal_sensor_config(kBaseRate_hz);
  c.gyro.noise.quantum = std::nan("");
  EXPECT_NE(validation_message(c).find("gyro.noise.quantum: got nan"), std::string::npos);

  c = ideal_sensor_config(kBaseRate_hz);
  EXPECT_THROW(validate(c, 0.0), std::invalid_argument);
  EXPECT_THROW(SensorSuite().configure(c, -1.0), std::invalid_argument);
}

TEST(SensorConfigValidate, GivenDecimalTextRatesAndDelays_WhenValidated_ThenAccepted) {
  // GIVEN values that are not exact in binary (0.002 s, 1000/3 is not used; 400 Hz at 1.2 kHz)
  SensorConfig c = ideal_sensor_config(1200.0);
  c.gyro.rate_hz = 400.0;
  c.attitude.delay_s = 0.0025;  // 3 steps at 1200 Hz
  // WHEN validated and configured
  SensorSuite suite;
  EXPECT_NO_THROW(suite.configure(c, 1200.0));
  // THEN the step counts are the whole numbers they denote
  EXPECT_EQ(suite.channel(Channel::kGyro).decimation(), 3U);
  EXPECT_EQ(suite.channel(Channel::kAttitude).delay_steps(), 3U);
}

TEST(SensorSuite, GivenUpdate_ThenDeclaredNoexcept) {
  // GIVEN a suite WHEN update() is called THEN it cannot throw (real-time contract)
  SensorSuite suite;
  const SensorTruth truth;
  static_assert(noexcept(suite.update(truth)), "update must be noexcept");
  suite.configure(ideal_sensor_config(kBaseRate_hz), kBaseRate_hz);
  EXPECT_EQ(suite.update(SensorTruth{}).seq, 0U);
}

}  // namespace
}  // namespace heli::sensors
