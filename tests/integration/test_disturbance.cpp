// Disturbance rejection in closed loop: 1 N·m body-torque steps about x, y, z in turn.
#include <gtest/gtest.h>

#include "run_helpers.hpp"

namespace heli {
namespace {

TEST(DisturbanceScenario, GivenTorqueSteps_WhenFlown_ThenEachAxisRecoversWithinBound) {
  // GIVEN the shipped disturbance scenario; WHEN flown
  const sim::RunSummary s = testing_support::run_scenario("disturbance");
  // THEN each axis sees one disturbance, recovers to within 0.5 deg, with a bounded peak
  ASSERT_EQ(s.status, "completed") << s.divergence_reason;
  for (std::size_t c = 0; c < 3; ++c) {
    SCOPED_TRACE(scenario::kChannelNames[c]);
    ASSERT_EQ(s.channels[c].disturbances.size(), 1u);
    const auto& d = s.channels[c].disturbances[0];
    EXPECT_DOUBLE_EQ(d.torque_nm, 1.0);
    EXPECT_TRUE(d.recovered);
    EXPECT_LE(d.recovery_time_s, 0.5 * 1.5);
    EXPECT_GT(d.peak_deviation_deg, 0.0);  // a real disturbance moves the helicopter
    EXPECT_LT(d.peak_deviation_deg, 5.0);
  }
}

}  // namespace
}  // namespace heli
