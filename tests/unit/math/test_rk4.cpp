// unit.math.rk4: fourth-order convergence of heli::math::rk4_step.
#include <gtest/gtest.h>

#include <cmath>
#include <heli/math/rk4.hpp>

namespace heli::math {
namespace {

// Global error at t_end for x' = f(t, x) from x0 with n steps.
template <int N, typename F, typename Exact>
double global_error(F f, const Eigen::Matrix<double, N, 1>& x0, double t_end, int n, Exact exact) {
  Eigen::Matrix<double, N, 1> x = x0;
  const double h = t_end / n;
  for (int i = 0; i < n; ++i) x = rk4_step(f, h * i, x, h);
  return (x - exact(t_end)).norm();
}

TEST(Rk4, GivenDecay_WhenStepHalved_ThenErrorFallsBySixteen) {
  // GIVEN x' = -x, x(0) = 1 on [0, 2]
  using V1 = Eigen::Matrix<double, 1, 1>;
  auto f = [](double, const V1& x) { return V1(-x); };
  auto exact = [](double t) { return V1(V1::Constant(std::exp(-t))); };
  // WHEN integrated with 20 and 40 steps
  const double e1 = global_error<1>(f, V1::Constant(1.0), 2.0, 20, exact);
  const double e2 = global_error<1>(f, V1::Constant(1.0), 2.0, 40, exact);
  // THEN the observed order log2(e1/e2) is 4 within 0.1
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.1);
  EXPECT_LT(e2, 1e-7);
}

TEST(Rk4, GivenHarmonicOscillator_WhenStepHalved_ThenFourthOrderAndAmplitudeKept) {
  // GIVEN x'' = -w^2 x as a first-order system, w = 3 rad/s, on [0, 5]
  using V2 = Eigen::Vector2d;
  const double w = 3.0;
  auto f = [w](double, const V2& x) { return V2(x(1), -w * w * x(0)); };
  auto exact = [w](double t) { return V2(std::cos(w * t), -w * std::sin(w * t)); };
  // WHEN integrated with 200 and 400 steps
  const double e1 = global_error<2>(f, V2(1.0, 0.0), 5.0, 200, exact);
  const double e2 = global_error<2>(f, V2(1.0, 0.0), 5.0, 400, exact);
  // THEN the order is 4 and the error is small
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.1);
  EXPECT_LT(e2, 1e-5);
}

TEST(Rk4, GivenTimeDependentRhs_WhenIntegrated_ThenStageTimesAreUsed) {
  // GIVEN x' = t^3 (RK4 is exact for polynomials up to degree 3 in t)
  using V1 = Eigen::Matrix<double, 1, 1>;
  auto f = [](double t, const V1&) { return V1(V1::Constant(t * t * t)); };
  // WHEN one step of h = 1 from t = 1
  const V1 x0 = V1::Zero();
  const V1 x = rk4_step(f, 1.0, x0, 1.0);
  // THEN x = (2^4 - 1)/4 exactly
  EXPECT_NEAR(x(0), 15.0 / 4.0, 1e-14);
}

}  // namespace
}  // namespace heli::math
