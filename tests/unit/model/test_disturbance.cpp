// unit.model.disturbance: step/pulse timing, 1-cos gust shape, Dryden turbulence statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "heli/model/disturbance.hpp"

namespace heli::model {
namespace {

TEST(Disturbance, GivenTorquePulse_WhenSampled_ThenActiveExactlyOnItsWindow) {
  // GIVEN a 0.5 s pulse from t = 1 s and a torque step from t = 2 s
  DisturbanceConfig c;
  c.torque_steps.push_back(TorqueStep{1.0, 0.5, Vec3(0.0, 0.3, 0.0)});
  c.torque_steps.push_back(TorqueStep{2.0, kForever, Vec3(1.0, 0.0, 0.0)});
  c.force_steps.push_back(ForceStep{0.25, 0.25, Vec3(0.0, 0.0, -5.0)});
  DisturbanceSet d;
  d.configure(c);
  // WHEN sampled around the edges THEN the window is [t_start, t_start + duration)
  EXPECT_EQ(d.at(0.999, 1e-3).torque_body_nm.y(), 0.0);
  EXPECT_EQ(d.at(1.0, 1e-3).torque_body_nm.y(), 0.3);
  EXPECT_EQ(d.at(1.499, 1e-3).torque_body_nm.y(), 0.3);
  EXPECT_EQ(d.at(1.5, 1e-3).torque_body_nm.y(), 0.0);
  EXPECT_EQ(d.at(1.999, 1e-3).torque_body_nm.x(), 0.0);
  EXPECT_EQ(d.at(2.0, 1e-3).torque_body_nm.x(), 1.0);
  EXPECT_EQ(d.at(1e6, 1e-3).torque_body_nm.x(), 1.0);
  EXPECT_EQ(d.at(0.25, 1e-3).force_body_n.z(), -5.0);
  EXPECT_EQ(d.at(0.5, 1e-3).force_body_n.z(), 0.0);
}

TEST(Disturbance, GivenOneMinusCosineGust_WhenSampled_ThenPeakAtMidTimeAndZeroAtEnds) {
  // GIVEN a 2 s gust of amplitude (3, -1, 0.5) m/s from t = 1 s
  DisturbanceConfig c;
  c.gusts.push_back(OneMinusCosineGust{1.0, 2.0, Vec3(3.0, -1.0, 0.5)});
  DisturbanceSet d;
  d.configure(c);
  // WHEN sampled THEN it is 0 at the ends, A at mid-time, A/2 at the quarter points
  EXPECT_LT(d.at(1.0, 1e-3).wind_ned_mps.norm(), 1e-15);
  EXPECT_LT((d.at(2.0, 1e-3).wind_ned_mps - Vec3(3.0, -1.0, 0.5)).norm(), 1e-15);
  EXPECT_NEAR(d.at(1.5, 1e-3).wind_ned_mps.x(), 1.5, 1e-12);
  EXPECT_LT(d.at(3.0, 1e-3).wind_ned_mps.norm(), 1e-12);
  EXPECT_EQ(d.at(3.5, 1e-3).wind_ned_mps.norm(), 0.0);
}

DisturbanceConfig dryden_config(std::uint64_t seed) {
  DisturbanceConfig c;
  // 10 m/s reference speed at 10 m altitude keeps the correlation times (L/V) at 1-7 s so a
  // 4000 s run holds several hundred correlation times.
  c.turbulence.push_back(DrydenTurbulence{0.0, kForever, 10.0, 10.0, Vec3(1.0, 0.7, 0.4), seed});
  return c;
}

TEST(Disturbance, GivenSameSeed_WhenRunTwiceOrReset_ThenBitIdentical) {
  // GIVEN two sets with the same seed and one with another
  DisturbanceSet a, b, other;
  a.configure(dryden_config(42));
  b.configure(dryden_config(42));
  other.configure(dryden_config(43));
  // WHEN sampled 1000 steps
  bool all_equal = true, any_diff = false;
  Vec3 first_a[3];
  for (int i = 0; i < 1000; ++i) {
    const Vec3 wa = a.at(1e-2 * i, 1e-2).wind_ned_mps;
    const Vec3 wb = b.at(1e-2 * i, 1e-2).wind_ned_mps;
    const Vec3 wo = other.at(1e-2 * i, 1e-2).wind_ned_mps;
    if (i < 3) first_a[i] = wa;
    all_equal = all_equal && (wa == wb);
    any_diff = any_diff || (wa != wo);
  }
  // THEN equal seeds agree bit for bit, different seeds differ, reset restarts the sequence
  EXPECT_TRUE(all_equal);
  EXPECT_TRUE(any_diff);
  a.reset();
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(a.at(1e-2 * i, 1e-2).wind_ned_mps == first_a[i]);
}

TEST(Disturbance, GivenDryden_WhenRunLong_ThenStdWithin15PercentOfSigmaAndMeanNearZero) {
  // GIVEN Dryden turbulence with sigma = (1, 0.7, 0.4) m/s
  const DisturbanceConfig c = dryden_config(7);
  DisturbanceSet d;
  d.configure(c);
  const double dt = 1e-2;
  const int warmup = 5000;  // 50 s, several correlation times, lets the filters settle
  const int n = 400000;     // 4000 s
  // WHEN sampled
  Vec3 sum = Vec3::Zero(), sum_sq = Vec3::Zero();
  for (int i = 0; i < warmup + n; ++i) {
    const Vec3 w = d.at(dt * i, dt).wind_ned_mps;
    if (i < warmup) continue;
    sum += w;
    sum_sq += w.cwiseProduct(w);
  }
  const Vec3 mean = sum / n;
  const Vec3 var = sum_sq / n - mean.cwiseProduct(mean);
  // THEN each component's sample std is within 15 % of its sigma and the mean is small
  for (int k = 0; k < 3; ++k) {
    const double sigma = c.turbulence[0].sigma_mps(k);
    EXPECT_NEAR(std::sqrt(var(k)), sigma, 0.15 * sigma) << "component " << k;
    EXPECT_LT(std::abs(mean(k)), 0.15 * sigma) << "component " << k;
  }
}

TEST(Disturbance, GivenAltitude_WhenScaleLengthsComputed_ThenMatchMilF8785C) {
  // GIVEN 100 ft WHEN the scale lengths are computed THEN L_w = h, L_u = h/(0.177+0.000823h)^1.2
  const double h_ft = 100.0;
  const Vec3 l = dryden_scale_lengths_m(h_ft * 0.3048);
  EXPECT_NEAR(l.z(), h_ft * 0.3048, 1e-12);
  EXPECT_NEAR(l.x(), h_ft / std::pow(0.177 + 0.0823, 1.2) * 0.3048, 1e-9);
  // AND below 10 ft the spec's lower bound is used
  EXPECT_NEAR(dryden_scale_lengths_m(0.0).z(), 10.0 * 0.3048, 1e-12);
}

TEST(Disturbance, GivenBadEntries_WhenConfigured_ThenMessageNamesIndexedField) {
  // GIVEN a turbulence entry with zero airspeed and a gust with negative duration
  DisturbanceConfig c = dryden_config(1);
  c.turbulence[0].airspeed_mps = 0.0;
  DisturbanceSet d;
  // WHEN configured THEN the message names turbulence[0].airspeed_mps
  try {
    d.configure(c);
    FAIL() << "accepted zero airspeed";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("turbulence[0].airspeed_mps"), std::string::npos);
  }
  DisturbanceConfig g;
  g.gusts.push_back(OneMinusCosineGust{0.0, -1.0, Vec3::Zero()});
  EXPECT_THROW(d.configure(g), std::invalid_argument);
}

}  // namespace
}  // namespace heli::model
