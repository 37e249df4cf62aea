// unit.run.plant_stage: the plant role starts at the hover trim, steps once per call with the
// environment of its step, and reports divergence with the shared rule.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "heli/model/state.hpp"
#include "heli/run/plant_stage.hpp"
#include "run_fixture.hpp"

namespace heli::test {
namespace {

TEST(PlantStage, GivenTrimCommand_WhenStepped_ThenStaysNearHoverAndCountsSteps) {
  // GIVEN the paper plant at its hover trim
  const run::RunInputs in = paper_inputs();
  run::PlantStage plant;
  plant.configure(in, run::make_timing(in.scenario));
  const model::ActuatorCommand trim = plant.trim().command;
  // WHEN 500 steps fly the trim command
  for (int i = 0; i < 500; ++i) ASSERT_EQ(plant.step(trim), nullptr) << "step " << i;
  // THEN the stage is at k = 500, t = 0.5 s, within 1 deg of the trim attitude
  EXPECT_EQ(plant.k(), 500U);
  EXPECT_DOUBLE_EQ(plant.time_s(), 500 * (1.0 / in.scenario.plant_rate_hz));
  const math::Euler e = model::attitude_euler(plant.state());
  EXPECT_NEAR(e.roll_rad, plant.trim().attitude.roll_rad, 1.0 * math::kRadPerDeg);
  EXPECT_NEAR(e.pitch_rad, plant.trim().attitude.pitch_rad, 1.0 * math::kRadPerDeg);
}

TEST(PlantStage, GivenTorqueStep_WhenItsStepComes_ThenTheEnvironmentCarriesIt) {
  // GIVEN a 2 N·m roll torque from t = 0.01 s
  run::RunInputs in = paper_inputs();
  in.scenario.disturbances.clear();
  scenario::DisturbanceSpec d;
  d.kind = scenario::DisturbanceKind::kTorque;
  d.t_start_s = 0.01;
  d.vector = math::Vec3(2.0, 0.0, 0.0);
  in.scenario.disturbances.push_back(d);
  run::PlantStage plant;
  plant.configure(in, run::make_timing(in.scenario));
  // WHEN stepped to the disturbance's start
  EXPECT_DOUBLE_EQ(plant.environment().torque_body_nm.x(), 0.0);
  while (plant.time_s() < 0.01 - 1e-12) ASSERT_EQ(plant.step(plant.trim().command), nullptr);
  // THEN the environment of that step holds the torque, and the truth reads the same state
  EXPECT_DOUBLE_EQ(plant.environment().torque_body_nm.x(), 2.0);
  const sensors::SensorTruth t = plant.truth();
  EXPECT_DOUBLE_EQ(t.t_s, plant.time_s());
  EXPECT_EQ(t.rates_body_radps, model::rates(plant.state()));
}

TEST(PlantStage, GivenNonFiniteCommand_WhenStepped_ThenReportsDivergence) {
  const run::RunInputs in = paper_inputs();
  run::PlantStage plant;
  plant.configure(in, run::make_timing(in.scenario));
  model::ActuatorCommand u = plant.trim().command;
  u.lat_cyclic_rad = std::numeric_limits<double>::quiet_NaN();
  // WHEN a NaN reaches the plant THEN the step says why the run ends
  const char* why = plant.step(u);
  ASSERT_NE(why, nullptr);
}

TEST(DivergenceReason, GivenAttitudeAndRates_WhenJudged_ThenOnlyBeyondTheEnvelopeDiverges) {
  const math::Vec3 calm(0.1, 0.1, 0.1);
  EXPECT_EQ(run::divergence_reason({0.5, -0.5, 3.0}, calm), nullptr);
  EXPECT_NE(run::divergence_reason({1.7, 0.0, 0.0}, calm), nullptr);  // roll > 90 deg
  EXPECT_NE(run::divergence_reason({0.0, -1.7, 0.0}, calm), nullptr);
  EXPECT_NE(run::divergence_reason({0.0, 0.0, 0.0}, math::Vec3(0.0, 0.0, 21.0)), nullptr);
}

}  // namespace
}  // namespace heli::test
