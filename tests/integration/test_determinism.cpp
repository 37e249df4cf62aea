// A run is reproducible bit for bit: same inputs, same recording; another sensor seed, another.
#include <gtest/gtest.h>

#include <cstring>

#include "run_helpers.hpp"

namespace heli {
namespace {

bool identical(const std::vector<sim::Row>& a, const std::vector<sim::Row>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(sim::Row)) == 0;
}

TEST(Determinism, GivenSameInputs_WhenRunTwice_ThenRecordingsBitIdentical) {
  // GIVEN the paper scenario shortened to 5 s, noise on
  run::RunInputs in = config::load_run_inputs(testing_support::scenario_path("paper"));
  in.scenario.duration_s = 5.0;
  // WHEN run twice in separate loops
  sim::ClosedLoop a, b;
  testing_support::run_to_end(a, in);
  testing_support::run_to_end(b, in);
  // THEN the recordings are the same to the bit
  ASSERT_EQ(a.rows().size(), 5000u);
  EXPECT_TRUE(identical(a.rows(), b.rows()));
}

TEST(Determinism, GivenOtherSensorSeed_WhenRun_ThenRecordingDiffers) {
  run::RunInputs in = config::load_run_inputs(testing_support::scenario_path("paper"));
  in.scenario.duration_s = 2.0;
  sim::ClosedLoop a, b;
  testing_support::run_to_end(a, in);
  in.sensors.seed += 1;
  testing_support::run_to_end(b, in);
  EXPECT_FALSE(identical(a.rows(), b.rows()));
}

TEST(Determinism, GivenConfiguredLoop_WhenReconfigured_ThenSameAsFresh) {
  // GIVEN one loop run twice through configure(): reset must restore every state
  run::RunInputs in = config::load_run_inputs(testing_support::scenario_path("paper"));
  in.scenario.duration_s = 2.0;
  sim::ClosedLoop loop;
  testing_support::run_to_end(loop, in);
  const std::vector<sim::Row> first = loop.rows();
  testing_support::run_to_end(loop, in);
  EXPECT_TRUE(identical(first, loop.rows()));
}

}  // namespace
}  // namespace heli
