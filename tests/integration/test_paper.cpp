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

TEST(PaperScenario, GivenPaperPreset_WhenFlown_ThenObserverLimitCycleSpoilsTracking) {
  // GIVEN the paper's section 4.1 gains at the same 1 kHz rate (sign of eq 23 corrected, so
  // it is defect 2, the NLESO's self-oscillation, that shows here)
  // WHEN the same scenario is flown with it and with the tuned preset
  const sim::RunSummary paper = testing_support::run_scenario("paper", "paper");
  const sim::RunSummary tuned = testing_support::run_scenario("paper");
  // THEN the paper preset's ESO error is at least 10x the tuned one's on every channel and
  // its steps never settle into the 2 % band, while the tuned preset meets every criterion
  EXPECT_EQ(paper.preset, "paper");
  for (std::size_t c = 0; c < 3; ++c) {
    SCOPED_TRACE(scenario::kChannelNames[c]);
    EXPECT_GT(paper.channels[c].eso_rms_error_deg, 10.0 * tuned.channels[c].eso_rms_error_deg);
    ASSERT_TRUE(paper.channels[c].has_step);
    EXPECT_FALSE(paper.channels[c].first_step.settled);
  }
  EXPECT_FALSE(paper.pass);
  EXPECT_TRUE(tuned.pass);
}

}  // namespace
}  // namespace heli
