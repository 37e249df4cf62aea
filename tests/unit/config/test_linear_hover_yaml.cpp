// unit.config.linear_hover_yaml: the linear hover model file, its errors, and a cross-check of the
// shipped values against the nonlinear model's hover linearisation (two independent models of
// one helicopter must agree where they overlap).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "error_message.hpp"
#include "heli/config/linear_hover_yaml.hpp"
#include "heli/config/model_yaml.hpp"
#include "heli/model/dynamics.hpp"
#include "heli/model/trim.hpp"

namespace heli::config {
namespace {

namespace fs = std::filesystem;

const std::string kLinearFile =
    std::string(HELI_DEPLOY_DIR) + "/config/helicopter/linear_hover.yaml";
const std::string kNonlinearFile = std::string(HELI_DEPLOY_DIR) + "/config/helicopter/xcell60.yaml";

/// Central-difference step for the Jacobian [SI units of each state entry].
constexpr double kFdStep = 1e-6;
/// Agreement asked of a kept derivative: the file rounds to 2-3 significant figures.
constexpr double kRelTol = 0.02;

std::string slurp(const std::string& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string error_of_variant(const std::string& from, const std::string& to) {
  std::string text = slurp(kLinearFile);
  const auto pos = text.find(from);
  if (pos == std::string::npos) return "variant not made: '" + from + "' not in the file";
  text.replace(pos, from.size(), to);
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path p =
      fs::temp_directory_path() / (std::string("heli_linear_hover_") + info->name() + ".yaml");
  std::ofstream(p) << text;
  return test::error_message<ConfigError>([&] { load_linear_hover_params(p.string()); });
}

/// d x_dot(row) / d x(col) of the nonlinear model at its hover trim.
double nonlinear_partial(const model::HelicopterParams& hp, const model::TrimResult& t, int row,
                         int col) {
  model::StateVector xp = t.state, xm = t.state;
  xp(col) += kFdStep;
  xm(col) -= kFdStep;
  const model::Environment env{};
  return (model::derivative(hp, xp, t.command, env)(row) -
          model::derivative(hp, xm, t.command, env)(row)) /
         (2.0 * kFdStep);
}

TEST(LinearHoverYaml, GivenShippedFile_WhenLoaded_ThenValidatedValuesAsWritten) {
  // GIVEN deploy/config/helicopter/linear_hover.yaml  WHEN loaded  THEN values as in the file
  const linear_hover::Params p = load_linear_hover_params(kLinearFile);
  EXPECT_DOUBLE_EQ(p.l_b_per_s2, 407.0);
  EXPECT_DOUBLE_EQ(p.n_pedal_per_s2, -156.0);
  EXPECT_DOUBLE_EQ(p.trim_command(linear_hover::kPedal), 0.1985);
  EXPECT_DOUBLE_EQ(p.command_max(linear_hover::kLatCyclic), 0.06);
}

TEST(LinearHoverYaml, GivenShippedFile_WhenComparedWithNonlinearHoverJacobian_ThenTheyAgree) {
  // GIVEN both models of the X-Cell 60 and the nonlinear model's hover trim
  const linear_hover::Params lp = load_linear_hover_params(kLinearFile);
  const model::HelicopterParams hp = load_helicopter_params(kNonlinearFile);
  const model::TrimResult trim = model::trim_hover(hp, 0.0);
  ASSERT_TRUE(trim.converged);
  const math::Euler e = model::attitude_euler(trim.state);
  // WHEN the nonlinear derivative is differentiated at the trim
  // THEN the linear model's trim point is the nonlinear trim ...
  EXPECT_NEAR(lp.roll_trim_rad, e.roll_rad, 1e-3);
  EXPECT_NEAR(lp.pitch_trim_rad, e.pitch_rad, 1e-3);
  EXPECT_NEAR(lp.trim_command(linear_hover::kCollective), trim.command.collective_rad, 1e-3);
  EXPECT_NEAR(lp.trim_command(linear_hover::kPedal), trim.command.pedal_rad, 1e-3);
  // ... and every kept derivative matches within the file's rounding
  const int p_dot = model::kOmega, q_dot = model::kOmega + 1, r_dot = model::kOmega + 2;
  const int a_dot = model::kA1s;
  struct Check {
    const char* name;
    double linear;
    double nonlinear;
  };
  const double tau = lp.flap_time_constant_s;
  const Check checks[] = {
      {"roll.l_b_per_s2", lp.l_b_per_s2, nonlinear_partial(hp, trim, p_dot, model::kB1s)},
      {"roll.l_r_per_s", lp.l_r_per_s, nonlinear_partial(hp, trim, p_dot, model::kOmega + 2)},
      {"roll.l_pedal_per_s2", lp.l_pedal_per_s2,
       nonlinear_partial(hp, trim, p_dot, model::kServoPedal)},
      {"pitch.m_a_per_s2", lp.m_a_per_s2, nonlinear_partial(hp, trim, q_dot, model::kA1s)},
      {"yaw.n_r_per_s", lp.n_r_per_s, nonlinear_partial(hp, trim, r_dot, model::kOmega + 2)},
      {"yaw.n_pedal_per_s2", lp.n_pedal_per_s2,
       nonlinear_partial(hp, trim, r_dot, model::kServoPedal)},
      {"yaw.n_collective_per_s2", lp.n_collective_per_s2,
       nonlinear_partial(hp, trim, r_dot, model::kServoCollective)},
      {"flapping.a_lon / tau", lp.a_lon / tau,
       nonlinear_partial(hp, trim, a_dot, model::kServoLonCyclic)},
      {"flapping: -1 / tau", -1.0 / tau, nonlinear_partial(hp, trim, a_dot, model::kA1s)},
  };
  for (const Check& c : checks) {
    EXPECT_NEAR(c.linear, c.nonlinear, kRelTol * std::abs(c.nonlinear)) << c.name;
  }
  // ... and the dropped fuselage dampings really are small next to the kept terms
  EXPECT_LT(std::abs(nonlinear_partial(hp, trim, p_dot, model::kOmega)), 0.2);
  EXPECT_LT(std::abs(nonlinear_partial(hp, trim, q_dot, model::kOmega + 1)), 0.2);
}

TEST(LinearHoverYaml, GivenBadValueOrTypo_WhenLoaded_ThenErrorNamesFileFieldAndValue) {
  // GIVEN a zero flapping time constant  THEN the file, the field and the value are named
  std::string err = error_of_variant("time_constant_s: 0.1 ", "time_constant_s: 0.0 ");
  EXPECT_NE(err.find("flapping.time_constant_s"), std::string::npos) << err;
  EXPECT_NE(err.find("> 0"), std::string::npos) << err;
  EXPECT_NE(err.find(".yaml"), std::string::npos) << err;
  // GIVEN a typo in a key  THEN it is refused by name
  err = error_of_variant("n_r_per_s:", "n_rr_per_s:");
  EXPECT_NE(err.find("n_rr_per_s"), std::string::npos) << err;
  // GIVEN a trim pedal outside its travel  THEN refused naming it
  err = error_of_variant("pedal: 0.1985", "pedal: 0.45");
  EXPECT_NE(err.find("trim.command_rad.pedal"), std::string::npos) << err;
}

}  // namespace
}  // namespace heli::config
