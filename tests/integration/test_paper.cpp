// The paper's attitude test (paper section 4) in closed loop, tuned preset on the nominal model
// with sensor noise. Bounds are the targets with a 1.5x margin, so the test fails on a
// real regression but not on a harmless retune.
#include <gtest/gtest.h>

#include "run_helpers.hpp"

namespace heli {
namespace {

constexpr double kMargin = 1.5;

TEST(PaperScenario, GivenTunedPreset_WhenFlown_ThenStepTargetsMetWithMargin) {
  // GIVEN the shipped paper scenario (10 deg roll/pitch steps, 30 deg yaw step, noise on)
  // WHEN it is flown to the end
  const sim::RunSummary s = testing_support::run_scenario("paper");
  // THEN it completes and every channel's first step meets the targets with margin
  ASSERT_EQ(s.status, "completed") << s.divergence_reason;
  for (int c = 0; c < 2; ++c) {
    SCOPED_TRACE(scenario::kChannelNames[static_cast<std::size_t>(c)]);
    const auto& ch = s.channels[static_cast<std::size_t>(c)];
    ASSERT_TRUE(ch.has_step);
    EXPECT_NEAR(ch.first_step.amplitude_deg, 10.0, 1e-9);
    EXPECT_LE(ch.first_step.overshoot_pct, 5.0 * kMargin);
    EXPECT_TRUE(ch.first_step.settled);
    EXPECT_LE(ch.first_step.settling_time_s, 1.0 * kMargin);
    EXPECT_LE(ch.first_step.steady_state_error_deg, 0.2 * kMargin);
    EXPECT_LE(ch.eso_rms_error_deg, 0.3 * kMargin);
  }
  const auto& yaw = s.channels[scenario::kYaw];
  ASSERT_TRUE(yaw.has_step);
  EXPECT_LE(yaw.first_step.overshoot_pct, 5.0 * kMargin);
  EXPECT_TRUE(yaw.first_step.settled);
  EXPECT_LE(yaw.first_step.settling_time_s, 1.5 * kMargin);
  EXPECT_LE(yaw.eso_rms_error_deg, 0.3 * kMargin);
  EXPECT_EQ(s.rejected_controller_inputs, 0u);
}

TEST(PaperScenario, GivenTunedPreset_WhenFlown_ThenReturnStepsSettleToo) {
  const sim::RunSummary s = testing_support::run_scenario("paper");
  for (const auto& ch : s.channels) {
    ASSERT_EQ(ch.steps.size(), 2u);
    EXPECT_TRUE(ch.steps[1].settled);
    EXPECT_LT(ch.steps[1].amplitude_deg, 0.0);
  }
}

}  // namespace
}  // namespace heli
