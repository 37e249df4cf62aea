// unit.run.reference_stage: the references are the scenario's steps on top of the true plant's
// hover trim attitude, timed by the run's t_k.
#include <gtest/gtest.h>

#include "heli/run/plant_stage.hpp"
#include "heli/run/reference_stage.hpp"
#include "run_fixture.hpp"

namespace heli::test {
namespace {

TEST(ReferenceStage, GivenPaperScenario_WhenAtStepZero_ThenTheTrimAttitude) {
  const run::RunInputs in = paper_inputs();
  const run::RunTiming timing = run::make_timing(in.scenario);
  run::ReferenceStage refs;
  refs.configure(in, timing);
  const math::Euler trim = run::hover_trim(in).attitude;
  const math::Euler r0 = refs.at_step(0);
  EXPECT_DOUBLE_EQ(r0.roll_rad, trim.roll_rad);
  EXPECT_DOUBLE_EQ(r0.pitch_rad, trim.pitch_rad);
  EXPECT_DOUBLE_EQ(r0.yaw_rad, trim.yaw_rad);
}

TEST(ReferenceStage, GivenStepK_WhenAsked_ThenEqualsTheGeneratorAtKTimesDt) {
  const run::RunInputs in = paper_inputs();
  const run::RunTiming timing = run::make_timing(in.scenario);
  run::ReferenceStage refs;
  refs.configure(in, timing);
  // WHEN the whole run is swept THEN at_step(k) is the generator at t_k, and it moves somewhere
  bool moved = false;
  for (std::uint64_t k = 0; k <= timing.total_steps; k += 97) {
    const math::Euler a = refs.at_step(k);
    const math::Euler b = refs.generator().at(timing.time_s(k));
    EXPECT_EQ(a.roll_rad, b.roll_rad);
    EXPECT_EQ(a.pitch_rad, b.pitch_rad);
    EXPECT_EQ(a.yaw_rad, b.yaw_rad);
    moved = moved || a.roll_rad != refs.at_step(0).roll_rad;
  }
  EXPECT_TRUE(moved);
}

TEST(ReferenceStage, GivenAPlantStagesTrim_WhenConfiguredWithIt_ThenTheSameReferences) {
  // GIVEN a plant stage configured from the paper inputs (it trims the true plant)
  const run::RunInputs in = paper_inputs();
  const run::RunTiming timing = run::make_timing(in.scenario);
  run::PlantStage plant;
  plant.configure(in, timing);
  // WHEN one reference stage trims on its own and another takes the plant stage's attitude
  run::ReferenceStage own;
  own.configure(in, timing);
  run::ReferenceStage given;
  given.configure(in, timing, plant.trim().attitude);
  // THEN both give bit-identical references over the run (heli-sim trims once)
  for (std::uint64_t k = 0; k <= timing.total_steps; k += 97) {
    EXPECT_EQ(own.at_step(k).roll_rad, given.at_step(k).roll_rad) << "k " << k;
    EXPECT_EQ(own.at_step(k).pitch_rad, given.at_step(k).pitch_rad) << "k " << k;
    EXPECT_EQ(own.at_step(k).yaw_rad, given.at_step(k).yaw_rad) << "k " << k;
  }
}

}  // namespace
}  // namespace heli::test
