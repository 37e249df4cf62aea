#include <gtest/gtest.h>

#include "error_message.hpp"
#include "heli/scenario/scenario.hpp"

namespace heli::scenario {
namespace {

std::string error_of(const Scenario& s) {
  return test::error_message<std::invalid_argument>([&] { validate(s); });
}

TEST(Scenario, GivenDefaults_WhenValidated_ThenAccepted) {
  EXPECT_EQ(error_of(Scenario{}), "");
}

TEST(Scenario, GivenControllerRateNotDividingPlantRate_WhenValidated_ThenRejectedByName) {
  Scenario s;
  s.controller_rate_hz = 300.0;
  EXPECT_NE(error_of(s).find("rates.controller_hz"), std::string::npos);
}

TEST(Scenario, GivenBadFields_WhenValidated_ThenEachRejectedByName) {
  Scenario s;
  s.duration_s = 0.0;
  EXPECT_NE(error_of(s).find("duration_s"), std::string::npos);
  s = Scenario{};
  s.mismatch.inertia_scale = {1.0, 0.0, 1.0};
  EXPECT_NE(error_of(s).find("mismatch.inertia_scale"), std::string::npos);
  s = Scenario{};
  DisturbanceSpec gust;
  gust.kind = DisturbanceKind::kGust1Cos;  // duration left infinite: a gust must end
  s.disturbances.push_back(gust);
  EXPECT_NE(error_of(s).find("disturbances[0].duration_s"), std::string::npos);
  s = Scenario{};
  s.sensor_noise_scale = -1.0;
  EXPECT_NE(error_of(s).find("sensor_noise_scale"), std::string::npos);
}

TEST(Scenario, GivenStepsThatAddUpPast80Deg_WhenValidated_ThenSumRejectedByChannel) {
  // GIVEN two 50 deg pitch steps at the same time: each is fine, their sum (100 deg) is not
  Scenario s;
  ReferenceSegment step;
  step.t_start_s = 1.0;
  step.amplitude_rad = 50.0 * math::kRadPerDeg;
  s.references[kPitch].segments = {step, step};
  // WHEN validated THEN the sum is named
  EXPECT_NE(error_of(s).find("references.pitch (sum of segments"), std::string::npos)
      << error_of(s);
  // and the same two steps on yaw, which wraps, are accepted
  Scenario y;
  y.references[kYaw].segments = {step, step};
  EXPECT_EQ(error_of(y), "");
}

TEST(Scenario, GivenNegativeDrydenSigma_WhenValidated_ThenComponentNamed) {
  Scenario s;
  DisturbanceSpec d;
  d.kind = DisturbanceKind::kDryden;
  d.duration_s = 5.0;
  d.vector = {1.0, -1.0, 0.5};
  s.disturbances = {d};
  EXPECT_NE(error_of(s).find("disturbances[0].sigma_mps[1]: got -1"), std::string::npos)
      << error_of(s);
}

TEST(Scenario, GivenTinyBadValue_WhenValidated_ThenMessageShowsTheValueNotZero) {
  // GIVEN a noise scale of -1e-7 (std::to_string would print it as -0.000000)
  Scenario s;
  s.sensor_noise_scale = -1e-7;
  EXPECT_NE(error_of(s).find("got -1e-07"), std::string::npos) << error_of(s);
}

TEST(Scenario, GivenDurationBelowOnePlantStep_WhenValidated_ThenRejectedNamingTheStep) {
  // GIVEN 0.4 ms at 1000 Hz (round(0.4) = 0 steps), and exactly one step
  Scenario s;
  s.plant_rate_hz = 1000.0;
  s.controller_rate_hz = 1000.0;
  s.record_rate_hz = 1000.0;
  s.duration_s = 0.0004;
  // WHEN validated THEN the short one is refused naming field, value and the step
  EXPECT_EQ(error_of(s),
            "duration_s: got 0.0004, accepted: at least one plant step (1 / rates.plant_hz = "
            "0.001 s) up to 86400");
  s.duration_s = 0.001;
  EXPECT_EQ(error_of(s), "");
}

}  // namespace
}  // namespace heli::scenario
