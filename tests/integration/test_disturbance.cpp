// Disturbance rejection in closed loop: 1 N·m body-torque steps about x, y, z in turn.
#include <gtest/gtest.h>

#include "run_helpers.hpp"

namespace heli {
namespace {

// The target is "back within 0.5 deg in <= 0.5 s" on every axis (the scenario's criteria; the
// tuned preset never leaves the 0.5 deg band over sensor seeds 1-8). The peaks are bounded at
// twice the worst seed's (0.31 / 0.17 / 0.28 deg), so a regression still fails.
struct AxisBound {
  double recovery_s;
  double peak_deg;
};
constexpr AxisBound kBounds[3] = {{0.5, 0.65}, {0.5, 0.35}, {0.5, 0.6}};

TEST(DisturbanceScenario, GivenTorqueSteps_WhenFlown_ThenEachAxisRecoversWithinBound) {
  // GIVEN the shipped disturbance scenario; WHEN flown
  const sim::RunSummary s = testing_support::run_scenario("disturbance");
  // THEN each axis sees one disturbance, recovers to within 0.5 deg, with a bounded peak
  ASSERT_EQ(s.status, "completed") << s.divergence_reason;
  for (std::size_t c = 0; c < 3; ++c) {
    SCOPED_TRACE(scenario::kChannelNames[c]);
    ASSERT_EQ(s.channels[c].disturbances.size(), 1u);
    const auto& d = s.channels[c].disturbances[0];
    EXPECT_DOUBLE_EQ(d.torque_nm, 1.0);
    EXPECT_TRUE(d.recovered);
    EXPECT_LE(d.recovery_time_s, kBounds[c].recovery_s);
    EXPECT_GT(d.peak_deviation_deg, 0.03);  // a real disturbance moves the helicopter
    EXPECT_LT(d.peak_deviation_deg, kBounds[c].peak_deg);
  }
}

TEST(DisturbanceScenario, GivenTorqueSteps_WhenFlown_ThenEsoEstimatesTheTorqueAsAcceleration) {
  // GIVEN a 1 N·m roll torque from t = 1 s on; WHEN flown to just before the pitch torque
  sim::ClosedLoop loop;
  testing_support::run_to_end(
      loop, config::load_run_inputs(testing_support::scenario_path("disturbance")));
  // THEN the roll ESO's z3 has moved by b0 * 1 N·m / Ixx (its share of the disturbance), with
  // the translational coupling allowed for by a +-20 % band
  // (z3 carries the sensor noise at omega0 = 200 rad/s: compare window means, not samples).
  const auto& rows = loop.rows();
  auto mean_z3 = [&](std::size_t from, std::size_t to) {
    double sum = 0.0;
    for (std::size_t i = from; i < to; ++i) sum += rows[i].disturbance_est[0];
    return sum / static_cast<double>(to - from);
  };
  const double shift = mean_z3(3000, 3900) - mean_z3(300, 900);
  // In steady state z3 = f + (b - b0) u with b = 1 after G^-1 and u = -f: z3 = b0 f, f = 1/Ixx.
  const double b0 = loop.inputs().controller.adrc.roll.eso.b0;
  const double expected = b0 / loop.inputs().plant.inertia_kgm2.x();  // [rad/s^2]
  EXPECT_GT(shift, 0.8 * expected);
  EXPECT_LT(shift, 1.2 * expected);
}

TEST(DisturbanceScenario, GivenTheOracleFeedforward_WhenFlownWithThePid_ThenEveryTorqueHurtsLess) {
  // GIVEN the torque steps flown by the PID preset (the weaker rejection), without and with the
  //       oracle that cancels the torque through the actuators from its onset; sensor noise off,
  //       since with it the PID's roll IAE is mostly the noise's
  const std::string preset = std::string(HELI_DEPLOY_DIR) + "/config/controller/pid.yaml";
  run::RunInputs inputs =
      config::load_run_inputs(testing_support::scenario_path("disturbance"), preset);
  inputs.scenario.sensor_noise_scale = 0.0;
  sim::ClosedLoop plain;
  const sim::RunSummary without = testing_support::run_to_end(plain, inputs);
  inputs.oracle_torque_feedforward = 1.0;
  sim::ClosedLoop oracle;
  // WHEN flown
  const sim::RunSummary with = testing_support::run_to_end(oracle, inputs);
  ASSERT_EQ(without.status, "completed") << without.divergence_reason;
  ASSERT_EQ(with.status, "completed") << with.divergence_reason;
  // THEN every axis deviates less at its torque (a wrong sign or axis would make it worse)
  for (std::size_t c = 0; c < 3; ++c) {
    SCOPED_TRACE(scenario::kChannelNames[c]);
    ASSERT_EQ(with.channels[c].disturbances.size(), 1u);
    EXPECT_LT(with.channels[c].disturbances[0].peak_deviation_deg,
              without.channels[c].disturbances[0].peak_deviation_deg);
    EXPECT_LT(with.channels[c].disturbances[0].iae_deg_s,
              without.channels[c].disturbances[0].iae_deg_s);
  }
  // AND where the PID's own rejection is slow (yaw), knowing the torque removes most of it
  EXPECT_LT(with.channels[2].disturbances[0].iae_deg_s,
            0.25 * without.channels[2].disturbances[0].iae_deg_s);
}

}  // namespace
}  // namespace heli
