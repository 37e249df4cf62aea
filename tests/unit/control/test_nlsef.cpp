// NLSEF (paper eq 18): the stabilising sign converges, the paper's literal sign (eq 23 errors
// z - v) diverges, for all three forms (defect 1 of the project notes).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "heli/control/nlsef.hpp"

namespace heli::control {
namespace {

constexpr double kH = 0.001;
constexpr double kInitialError = 0.1;  // [rad]

NlsefParams linear_form() {
  NlsefParams p;
  p.type = NlsefType::kLinear;
  p.kp = 64.0;  // wc = 8 rad/s
  p.kd = 16.0;
  return p;
}

NlsefParams fal_form() {
  NlsefParams p;
  p.type = NlsefType::kFal;
  p.kp = 64.0;
  p.kd = 16.0;
  p.alpha1 = 0.75;  // Han's usual choice
  p.alpha2 = 1.25;
  p.delta = 0.01;
  return p;
}

NlsefParams fhan_form() {
  NlsefParams p;
  p.type = NlsefType::kFhan;
  p.r1 = 50.0;
  p.h1_s = 0.1;  // bandwidth ~ 1/h1 = 10 rad/s (note 3)
  p.c = 1.0;
  return p;
}

// Closed loop y'' = U0 with the true states as z, reference 0: e1 = -y, e2 = -y'.
// Returns max |y| over 2 s and the final |y|.
std::pair<double, double> run_loop(const NlsefParams& p) {
  double y = kInitialError;
  double ydot = 0.0;
  double y_max = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double u = nlsef(p, -y, -ydot);
    y += kH * ydot + 0.5 * kH * kH * u;
    ydot += kH * u;
    y_max = std::max(y_max, std::fabs(y));
  }
  return {y_max, std::fabs(y)};
}

class NlsefForms : public ::testing::TestWithParam<int> {
 protected:
  NlsefParams params() const {
    switch (GetParam()) {
      case 0:
        return linear_form();
      case 1:
        return fal_form();
      default:
        return fhan_form();
    }
  }
};

TEST_P(NlsefForms, GivenCorrectedSign_WhenClosingLoopOnDoubleIntegrator_ThenConverges) {
  // GIVEN the stabilising sign (e = v - z)
  NlsefParams p = params();
  validate(p);
  // WHEN y'' = U0 starts 0.1 rad off for 2 s
  const auto [y_max, y_final] = run_loop(p);
  // THEN the error shrinks by 100x and never grows
  EXPECT_LT(y_final, kInitialError / 100.0);
  EXPECT_LE(y_max, kInitialError * (1.0 + 1e-9));
}

TEST_P(NlsefForms, GivenLiteralPaperSign_WhenClosingLoopOnDoubleIntegrator_ThenDiverges) {
  // GIVEN eq 23 as printed (e = z - v with the same law): positive feedback
  NlsefParams p = params();
  p.literal_paper_sign = true;
  // WHEN run for 2 s  THEN |y| exceeds 10x the initial error
  const auto [y_max, y_final] = run_loop(p);
  EXPECT_GT(y_max, 10.0 * kInitialError);
  EXPECT_GT(y_final, 10.0 * kInitialError);
}

INSTANTIATE_TEST_SUITE_P(AllThreeForms, NlsefForms, ::testing::Values(0, 1, 2));

TEST(Nlsef, GivenForms_WhenEvaluated_ThenHandComputedValues) {
  // GIVEN linear kp = 64, kd = 16: 64*0.1 + 16*(-0.2) = 6.4 - 3.2 = 3.2
  EXPECT_NEAR(nlsef(linear_form(), 0.1, -0.2), 3.2, 1e-12);
  // GIVEN fal form: 64 * 0.25^0.75 + 16 * fal(0.005, 1.25, 0.01)
  //       = 64 * 0.353553 + 16 * 0.005 * 0.01^0.25 = 22.627417 + 0.025298
  EXPECT_NEAR(nlsef(fal_form(), 0.25, 0.005),
              64.0 * std::pow(0.25, 0.75) + 16.0 * 0.005 * std::pow(0.01, 0.25), 1e-12);
  // GIVEN fhan form, e1 = 1, e2 = 0: x = z - v = -1 far away -> full +r1 = +50 towards the
  // reference
  EXPECT_DOUBLE_EQ(nlsef(fhan_form(), 1.0, 0.0), 50.0);
  // THEN the literal sign is the exact negative
  NlsefParams lit = fhan_form();
  lit.literal_paper_sign = true;
  EXPECT_DOUBLE_EQ(nlsef(lit, 1.0, 0.0), -50.0);
}

TEST(Nlsef, GivenBadFields_WhenValidated_ThenMessageNamesField) {
  NlsefParams p = fal_form();
  p.delta = -1.0;
  try {
    validate(p, "pitch.nlsef");
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pitch.nlsef.delta: got -1"), std::string::npos)
        << e.what();
  }
  p = fal_form();
  p.alpha2 = 0.8;
  try {
    validate(p);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nlsef.alpha2: got 0.8"), std::string::npos) << e.what();
  }
  p = fhan_form();
  p.h1_s = std::nan("");
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = linear_form();
  p.kp = 0.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

}  // namespace
}  // namespace heli::control
