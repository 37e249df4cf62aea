// unit.run.timing: run::make_timing derives the step counts and t_k once from a scenario, and
// refuses a scenario the roles could not share a clock on.
#include <gtest/gtest.h>

#include <stdexcept>

#include "heli/run/timing.hpp"
#include "run_fixture.hpp"

namespace heli::test {
namespace {

TEST(RunTiming, GivenRatesAndDuration_WhenMade_ThenStepsDecimationAndPeriodFollow) {
  // GIVEN 2.5 s at 1000 Hz, the controller at 500 Hz and the recorder at 250 Hz
  scenario::Scenario s = paper_inputs().scenario;
  s.duration_s = 2.5;
  s.plant_rate_hz = 1000.0;
  s.controller_rate_hz = 500.0;
  s.record_rate_hz = 250.0;
  // WHEN the timing is made
  const run::RunTiming t = run::make_timing(s);
  // THEN 2500 steps of 1 ms, a controller step every 2 and a row every 4 plant steps
  EXPECT_EQ(t.total_steps, 2500U);
  EXPECT_DOUBLE_EQ(t.dt_s, 0.001);
  EXPECT_EQ(t.controller_every, 2U);
  EXPECT_EQ(t.record_every, 4U);
  EXPECT_DOUBLE_EQ(t.controller_dt_s, 0.002);
  EXPECT_TRUE(t.controller_step(0));
  EXPECT_FALSE(t.controller_step(1));
  EXPECT_TRUE(t.record_step(8));
  EXPECT_FALSE(t.record_step(6));
}

TEST(RunTiming, GivenStepK_WhenTimed_ThenTimeIsKTimesDtBitForBit) {
  // GIVEN a 300 Hz plant (1/300 is not exact in binary)
  scenario::Scenario s = paper_inputs().scenario;
  s.plant_rate_hz = 300.0;
  s.controller_rate_hz = 100.0;
  s.record_rate_hz = 100.0;
  const run::RunTiming t = run::make_timing(s);
  // WHEN step 7 is timed THEN it is 7 * (1 / 300), the expression every process shares
  const double dt = 1.0 / 300.0;
  EXPECT_EQ(t.time_s(7), 7.0 * dt);
}

TEST(RunTiming, GivenControllerRateThatDoesNotDivide_WhenMade_ThenThrowsNamingTheField) {
  scenario::Scenario s = paper_inputs().scenario;
  s.controller_rate_hz = 300.0;  // 1000 / 300 is not whole
  try {
    (void)run::make_timing(s);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rates.controller_hz"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace heli::test
