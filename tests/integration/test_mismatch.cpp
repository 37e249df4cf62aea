// Robustness: the controller's nominal inertia wrong by -30 % and +30 %.
#include <gtest/gtest.h>

#include "run_helpers.hpp"

namespace heli {
namespace {

class InertiaMismatch : public ::testing::TestWithParam<const char*> {};

TEST_P(InertiaMismatch, GivenWrongNominalInertia_WhenFlown_ThenStableWithinTwiceTargets) {
  // GIVEN a scenario whose controller believes the inertia is 0.7x or 1.3x the truth
  // WHEN flown
  const sim::RunSummary s = testing_support::run_scenario(GetParam());
  // THEN it stays stable and within twice the nominal targets (with the 1.5x test margin)
  ASSERT_EQ(s.status, "completed") << s.divergence_reason;
  for (std::size_t c = 0; c < 3; ++c) {
    SCOPED_TRACE(scenario::kChannelNames[c]);
    const auto& ch = s.channels[c];
    ASSERT_TRUE(ch.has_step);
    EXPECT_TRUE(ch.first_step.settled);
    EXPECT_LE(ch.first_step.overshoot_pct, 2.0 * 5.0 * 1.5);
    EXPECT_LE(ch.first_step.settling_time_s, 2.0 * (c == 2 ? 1.5 : 1.0) * 1.5);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, InertiaMismatch,
                         ::testing::Values("inertia_minus30", "inertia_plus30"));

}  // namespace
}  // namespace heli
