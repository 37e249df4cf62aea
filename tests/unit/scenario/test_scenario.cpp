#include <gtest/gtest.h>

#include "heli/scenario/scenario.hpp"

namespace heli::scenario {
namespace {

std::string error_of(const Scenario& s) {
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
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

}  // namespace
}  // namespace heli::scenario
