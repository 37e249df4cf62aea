// unit.linear_hover.linear_hover: trim equilibrium, control signs, flapping and servo behaviour,
// validation of the linear hover model.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "error_message.hpp"
#include "heli/linear_hover/linear_hover.hpp"

namespace heli::linear_hover {
namespace {

constexpr double kDt_s = 0.001;

// Round numbers of the X-Cell 60 class, enough to exercise every term.
Params sample_params() {
  Params p;
  p.roll_trim_rad = -0.08;
  p.pitch_trim_rad = 0.001;
  p.trim_command << 0.1, 0.0, -0.002, 0.2;
  p.l_p_per_s = -0.5;
  p.l_r_per_s = 0.1;
  p.l_b_per_s2 = 400.0;
  p.l_pedal_per_s2 = 20.0;
  p.m_q_per_s = -0.5;
  p.m_a_per_s2 = 200.0;
  p.n_r_per_s = -1.0;
  p.n_pedal_per_s2 = -150.0;
  p.n_collective_per_s2 = 150.0;
  p.flap_time_constant_s = 0.1;
  p.a_lon = 4.0;
  p.b_lat = 4.0;
  p.servo_time_constant_s = 0.025;
  p.servo_rate_limit_radps = 6.0;
  p.command_min << -0.17, -0.06, -0.06, -0.4;
  p.command_max << 0.26, 0.06, 0.06, 0.4;
  return p;
}

std::string error_of(const Params& p) {
  return test::error_message<std::invalid_argument>([&] { validate(p); });
}

/// State after `seconds` of holding `u` from the trim.
State run(const Params& p, const Command& u, double seconds) {
  Plant plant;
  plant.configure(p);
  const int n = static_cast<int>(std::lround(seconds / kDt_s));
  for (int i = 0; i < n; ++i) plant.step(u, kDt_s);
  return plant.state();
}

TEST(LinearHover, GivenTrimStateAndTrimCommand_WhenDerivative_ThenExactlyZero) {
  // GIVEN the trim state at some yaw and the trim command
  const Params p = sample_params();
  const State x = trim_state(p, 0.7);
  // WHEN x_dot is evaluated  THEN the model is at rest: the linear terms act on deviations only
  EXPECT_EQ(derivative(p, x, p.trim_command).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_DOUBLE_EQ(attitude(x).roll_rad, p.roll_trim_rad);
  EXPECT_DOUBLE_EQ(attitude(x).yaw_rad, 0.7);
}

TEST(LinearHover, GivenCyclicAndPedalSteps_WhenHeld_ThenRatesFollowTheContractSigns) {
  const Params p = sample_params();
  const double kStep_rad = 0.01;
  // GIVEN the trim  WHEN lat cyclic is raised for 0.1 s  THEN it rolls right (p > 0)
  Command u = p.trim_command;
  u(kLatCyclic) += kStep_rad;
  State x = run(p, u, 0.1);
  EXPECT_GT(rates(x).x(), 0.1);
  EXPECT_GT(attitude(x).roll_rad, p.roll_trim_rad);
  // WHEN lon cyclic is raised  THEN it pitches nose up (q > 0)
  u = p.trim_command;
  u(kLonCyclic) += kStep_rad;
  x = run(p, u, 0.1);
  EXPECT_GT(rates(x).y(), 0.1);
  EXPECT_NEAR(rates(x).x(), 0.0, 1e-12) << "no lon -> roll coupling in this model";
  // WHEN the pedal is raised  THEN the nose turns left (r < 0)
  u = p.trim_command;
  u(kPedal) += kStep_rad;
  x = run(p, u, 0.1);
  EXPECT_LT(rates(x).z(), -0.05);
}

TEST(LinearHover, GivenRatesHeldAtZero_WhenFlappingSettles_ThenItReachesGainTimesCyclic) {
  // GIVEN the servo at trim + 0.01 rad lat cyclic and the body held (no rate)
  const Params p = sample_params();
  State x = trim_state(p, 0.0);
  x(kServo + kLatCyclic) += 0.01;
  const Command u = x.segment<kServoCount>(kServo);
  // WHEN only the flapping equation is integrated for 10 time constants (explicit Euler)
  for (int i = 0; i < 1000; ++i) {
    const State xd = derivative(p, x, u);
    x(kFlap + 1) += kDt_s * xd(kFlap + 1);
  }
  // THEN b1s' -> b_lat * 0.01 (first-order lag, steady gain b_lat)
  EXPECT_NEAR(x(kFlap + 1), p.b_lat * 0.01, 1e-5);
}

TEST(LinearHover, GivenLargeCommandStep_WhenDerivative_ThenServoRateLimitedAndTravelClamped) {
  const Params p = sample_params();
  const State x = trim_state(p, 0.0);
  // GIVEN a pedal command far beyond its travel
  Command u = p.trim_command;
  u(kPedal) = 5.0;
  // WHEN x_dot  THEN the servo moves at the rate limit, not at (5 - 0.2) / tau
  EXPECT_DOUBLE_EQ(derivative(p, x, u)(kServo + kPedal), p.servo_rate_limit_radps);
  // WHEN held for 1 s  THEN the servo stops at the travel limit
  EXPECT_NEAR(run(p, u, 1.0)(kServo + kPedal), p.command_max(kPedal), 1e-9);
}

TEST(LinearHover, GivenAttitude_WhenSpecificForce_ThenMinusGravityInBodyAxes) {
  // GIVEN the level trim at zero roll and pitch
  Params p = sample_params();
  p.roll_trim_rad = 0.0;
  p.pitch_trim_rad = 0.0;
  // WHEN read  THEN an ideal accelerometer sees -g along body z
  const math::Vec3 f = specific_force_body(p, trim_state(p, 1.0));
  EXPECT_NEAR(f.z(), -p.gravity_mps2, 1e-12);
  EXPECT_NEAR(f.head<2>().norm(), 0.0, 1e-12);
  // GIVEN a 0.3 rad right roll  THEN |f| = g and f_y = -g sin(roll)
  State x = trim_state(p, 0.0);
  x(kAngles) = 0.3;
  const math::Vec3 fr = specific_force_body(p, x);
  EXPECT_NEAR(fr.norm(), p.gravity_mps2, 1e-12);
  EXPECT_NEAR(fr.y(), -p.gravity_mps2 * std::sin(0.3), 1e-12);
}

TEST(LinearHover, GivenBadParameters_WhenValidated_ThenMessageNamesFieldAndAcceptedRange) {
  // GIVEN one bad field at a time  WHEN validated  THEN the message names it and what is accepted
  Params p = sample_params();
  p.flap_time_constant_s = 0.0;
  EXPECT_NE(error_of(p).find("flapping.time_constant_s: got 0"), std::string::npos) << error_of(p);
  p = sample_params();
  p.n_pedal_per_s2 = 0.0;
  EXPECT_NE(error_of(p).find("yaw.n_pedal_per_s2"), std::string::npos) << error_of(p);
  p = sample_params();
  p.l_r_per_s = std::nan("");
  EXPECT_NE(error_of(p).find("roll.l_r_per_s"), std::string::npos) << error_of(p);
  p = sample_params();
  p.trim_command(kPedal) = 0.5;
  EXPECT_NE(error_of(p).find("trim.command_rad.pedal"), std::string::npos) << error_of(p);
  p = sample_params();
  p.roll_trim_rad = 1.0;
  EXPECT_NE(error_of(p).find("trim.roll_rad"), std::string::npos) << error_of(p);
  // GIVEN the sample  THEN it is accepted
  EXPECT_EQ(error_of(sample_params()), "");
}

}  // namespace
}  // namespace heli::linear_hover
