// Each structural addition of the tuned preset earns its place: removing it from the same
// gains, or flying the best preset found without it, spoils what it is there for
// (docs/tuning.md has the numbers).
#include <gtest/gtest.h>

#include "run_helpers.hpp"

namespace heli {
namespace {

std::string ablation(const std::string& name) {
  return std::string(HELI_DEPLOY_DIR) + "/config/controller/ablation/" + name + ".yaml";
}

/// On every axis, the torque step's IAE of `worse` is more than `factor` times `better`'s.
void expect_torque_iae_at_least(double factor, const sim::RunSummary& worse,
                                const sim::RunSummary& better) {
  for (std::size_t c = 0; c < 3; ++c) {
    SCOPED_TRACE(scenario::kChannelNames[c]);
    ASSERT_EQ(worse.channels[c].disturbances.size(), 1u);
    ASSERT_EQ(better.channels[c].disturbances.size(), 1u);
    EXPECT_GT(worse.channels[c].disturbances[0].iae_deg_s,
              factor * better.channels[c].disturbances[0].iae_deg_s);
  }
}

TEST(Ablation, GivenTunedGainsWithoutLagModel_WhenPaperFlown_ThenRollStepMissesItsTargets) {
  // GIVEN the tuned gains without the input-lag ESO and reference model, and the tuned preset
  // WHEN the paper scenario is flown with both
  const sim::RunSummary without = testing_support::run_scenario("paper", ablation("no_lag_model"));
  const sim::RunSummary tuned = testing_support::run_scenario("paper");
  // THEN without it the roll steps do not settle within 1 s (or at all); with it they do,
  //      under 5 % overshoot
  ASSERT_TRUE(without.channels[0].has_step);
  EXPECT_FALSE(sim::channel_metric(without.channels[0], "settling_time_s").value <= 1.0);
  EXPECT_LE(sim::channel_metric(tuned.channels[0], "settling_time_s").value, 1.0);
  EXPECT_LT(sim::channel_metric(tuned.channels[0], "overshoot_pct").value, 5.0);
}

TEST(Ablation, GivenTunedGainsWithoutRateCompensation_WhenPaperFlown_ThenRollOvershootsMore) {
  // GIVEN the tuned gains without the rotor-rate compensation  WHEN the paper test is flown
  const sim::RunSummary without =
      testing_support::run_scenario("paper", ablation("no_rate_compensation"));
  const sim::RunSummary tuned = testing_support::run_scenario("paper");
  // THEN the roll steps overshoot more without it (2.5 % against 0.7 %: with the gyro in the
  //      ESO this addition is a refinement, no longer what makes the loop fly)
  EXPECT_GT(sim::channel_metric(without.channels[0], "overshoot_pct").value,
            2.0 * sim::channel_metric(tuned.channels[0], "overshoot_pct").value);
}

TEST(Ablation, GivenBestAngleOnlyEsoPreset_WhenTorqueStepsFlown_ThenThreeTimesTheIntegratedError) {
  // GIVEN the best ADRC found with the ESO on the attitude alone, and the tuned preset
  // WHEN the disturbance scenario is flown with both
  const sim::RunSummary angle_only =
      testing_support::run_scenario("disturbance", ablation("angle_eso"));
  const sim::RunSummary tuned = testing_support::run_scenario("disturbance");
  // THEN on every axis the torque step's IAE is at least 3x the tuned preset's (measured 4-7x)
  expect_torque_iae_at_least(3.0, angle_only, tuned);
}

TEST(Ablation, GivenTunedGainsWithoutDelayCompensation_WhenSensorsLate_ThenThreeTimesTheError) {
  // GIVEN the disturbance scenario with 5 ms more delay on the gyro and the AHRS, flown by the
  //       tuned preset and by the same gains without the delay compensation
  auto late = [](const std::string& preset) {
    run::RunInputs in =
        config::load_run_inputs(testing_support::scenario_path("disturbance"), preset);
    in.sensors.gyro.delay_s += 0.005;
    in.sensors.attitude.delay_s += 0.005;
    sim::ClosedLoop loop;
    return testing_support::run_to_end(loop, in);
  };
  // WHEN both are flown
  const sim::RunSummary without = late(ablation("no_delay_compensation"));
  const sim::RunSummary tuned = late("");
  // THEN on every axis the torque step's IAE without it is at least 3x (measured 6-13x)
  ASSERT_EQ(tuned.status, "completed") << tuned.divergence_reason;
  expect_torque_iae_at_least(3.0, without, tuned);
}

}  // namespace
}  // namespace heli
