// Each structural addition of the tuned preset earns its place: removing it from the same
// gains spoils the paper's roll step (docs/tuning.md has the numbers).
#include <gtest/gtest.h>

#include "run_helpers.hpp"

namespace heli {
namespace {

std::string ablation(const std::string& name) {
  return std::string(HELI_DEPLOY_DIR) + "/config/controller/ablation/" + name + ".yaml";
}

class Ablation : public ::testing::TestWithParam<const char*> {};

TEST_P(Ablation, GivenTunedGainsWithoutOneAddition_WhenFlown_ThenRollStepOvershootsBadly) {
  // GIVEN the tuned preset's gains with one addition removed
  // WHEN the paper scenario is flown with it and with the full tuned preset
  const sim::RunSummary without = testing_support::run_scenario("paper", ablation(GetParam()));
  const sim::RunSummary tuned = testing_support::run_scenario("paper");
  // THEN the roll step overshoots by more than 10 % without it, and by less than 5 % with it
  ASSERT_TRUE(without.channels[0].has_step);
  EXPECT_GT(without.channels[0].first_step.overshoot_pct, 10.0);
  EXPECT_LT(tuned.channels[0].first_step.overshoot_pct, 5.0);
}

INSTANTIATE_TEST_SUITE_P(Presets, Ablation,
                         ::testing::Values("no_rate_compensation", "no_lag_model"));

}  // namespace
}  // namespace heli
