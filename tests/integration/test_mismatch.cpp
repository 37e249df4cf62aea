// Robustness: the controller's nominal inertia wrong by -30 % and +30 %.
#include <gtest/gtest.h>

#include <string>

#include "run_helpers.hpp"

namespace heli {
namespace {

/// docs/tuning.md's single-axis targets for the nominal model: what "within the nominal targets"
/// there claims for the mismatched ones (the scenarios' own criteria are twice these).
constexpr double kOvershootPct = 5.0;
constexpr double kSettlingS[3] = {1.0, 1.0, 1.5};
constexpr double kSteadyStateDeg = 0.2;
constexpr double kEsoRmsDeg = 0.3;

class InertiaMismatch : public ::testing::TestWithParam<const char*> {};

TEST_P(InertiaMismatch,
       GivenWrongNominalInertia_WhenFlown_ThenScenarioCriteriaAndNominalTargetsMet) {
  // GIVEN a scenario whose controller believes the inertia is 0.7x or 1.3x the truth
  // WHEN flown
  const sim::RunSummary s = testing_support::run_scenario(GetParam());
  // THEN it completes and meets every criterion of its own (2x the nominal targets), each on
  // every step
  ASSERT_EQ(s.status, "completed") << s.divergence_reason;
  for (const auto& cr : s.criteria) {
    EXPECT_TRUE(cr.pass) << cr.criterion.channel << "." << cr.criterion.metric << " = "
                         << cr.value.value << " > " << cr.criterion.max;
  }
  EXPECT_TRUE(s.pass);
  // AND, as docs/tuning.md says, the nominal targets themselves on every step of every channel
  for (std::size_t c = 0; c < 3; ++c) {
    SCOPED_TRACE(scenario::kChannelNames[c]);
    const auto& ch = s.channels[c];
    ASSERT_EQ(ch.steps.size(), 2U);
    EXPECT_LE(sim::channel_metric(ch, "overshoot_pct").value, kOvershootPct);
    EXPECT_LE(sim::channel_metric(ch, "settling_time_s").value, kSettlingS[c]);
    EXPECT_LE(sim::channel_metric(ch, "steady_state_error_deg").value, kSteadyStateDeg);
    EXPECT_LE(ch.eso_rms_error_deg, kEsoRmsDeg);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, InertiaMismatch,
                         ::testing::Values("inertia_minus30", "inertia_plus30"));

}  // namespace
}  // namespace heli
