// unit.model.trim: hover trim of the X-Cell 60 and the hover control-moment matrix.
#include <gtest/gtest.h>

#include <cmath>

#include "heli/model/dynamics.hpp"
#include "heli/model/plant.hpp"
#include "heli/model/trim.hpp"

namespace heli::model {
namespace {

TEST(Trim, GivenXcell60_WhenTrimmedInHover_ThenConvergesWithAccelerationsBelow1e6) {
  // GIVEN the built-in X-Cell 60 parameters
  const HelicopterParams p = xcell60_params();
  // WHEN trimmed for hover
  const TrimResult t = trim_hover(p);
  // THEN Newton converged and every body acceleration is below 1e-6 SI
  ASSERT_TRUE(t.converged);
  EXPECT_LT(t.max_residual, 1e-6);
  const StateVector xd = derivative(p, t.state, t.command, Environment{});
  for (int i = 0; i < kStateSize; ++i) {
    if (i >= kQuat && i < kQuat + 4) continue;  // the quaternion derivative is 0 at zero rates
    EXPECT_LT(std::abs(xd(i)), 1e-6) << "state derivative index " << i;
  }
}

TEST(Trim, GivenXcell60_WhenTrimmed_ThenControlsAndAttitudeArePlausible) {
  // GIVEN the X-Cell 60 (counter-clockwise rotor seen from above)
  const HelicopterParams p = xcell60_params();
  // WHEN trimmed
  const TrimResult t = trim_hover(p);
  ASSERT_TRUE(t.converged);
  // THEN collective 2-12 deg, pedal positive (tail thrust along +y cancels the nose-right
  // torque), small left roll balances the tail-rotor side force, cyclics small
  EXPECT_GT(math::rad_to_deg(t.command.collective_rad), 2.0);
  EXPECT_LT(math::rad_to_deg(t.command.collective_rad), 12.0);
  EXPECT_GT(t.command.pedal_rad, 0.0);
  EXPECT_LT(t.attitude.roll_rad, 0.0);
  // The 6.9 N tail-rotor side force against 80 N weight tilts the thrust ~4.9 deg.
  EXPECT_LT(std::abs(t.attitude.roll_rad), math::deg_to_rad(6.0));
  EXPECT_LT(std::abs(t.attitude.pitch_rad), math::deg_to_rad(5.0));
  EXPECT_LT(std::abs(t.command.lon_cyclic_rad), 0.02);
  EXPECT_LT(std::abs(t.command.lat_cyclic_rad), 0.02);
}

TEST(Trim, GivenClockwiseRotor_WhenTrimmed_ThenPedalAndRollFlipSign) {
  // GIVEN the same helicopter with the main rotor turning clockwise seen from above
  HelicopterParams p = xcell60_params();
  p.main_rotor.spin = SpinDirection::kClockwiseFromAbove;
  // WHEN trimmed
  const TrimResult t = trim_hover(p);
  // THEN the anti-torque pedal is negative and the helicopter hangs right side low
  ASSERT_TRUE(t.converged);
  EXPECT_LT(t.command.pedal_rad, 0.0);
  EXPECT_GT(t.attitude.roll_rad, 0.0);
}

TEST(Trim, GivenNonZeroYaw_WhenTrimmed_ThenSameControlsAndYawKept) {
  // GIVEN two headings
  const HelicopterParams p = xcell60_params();
  // WHEN trimmed at 0 and at 1 rad
  const TrimResult a = trim_hover(p, 0.0);
  const TrimResult b = trim_hover(p, 1.0);
  // THEN hover needs the same controls and the yaw is the requested one
  ASSERT_TRUE(b.converged);
  EXPECT_NEAR(a.command.collective_rad, b.command.collective_rad, 1e-8);
  EXPECT_NEAR(a.command.pedal_rad, b.command.pedal_rad, 1e-8);
  EXPECT_NEAR(math::euler_from_quat(attitude(b.state)).yaw_rad, 1.0, 1e-12);
}

TEST(Trim, GivenTrimmedPlant_WhenSteppedFor1s_ThenItStaysPut) {
  // GIVEN a plant started at the trim point with the trim command
  const HelicopterParams p = xcell60_params();
  const TrimResult t = trim_hover(p);
  ASSERT_TRUE(t.converged);
  Plant plant;
  plant.configure(p);
  plant.reset(t.state);
  // WHEN stepped 1 s at 1 kHz
  for (int i = 0; i < 1000; ++i) plant.step(t.command, Environment{}, 1e-3);
  // THEN position, velocity, rates and attitude barely move
  EXPECT_LT(position(plant.state()).norm(), 1e-4);
  EXPECT_LT(velocity_body(plant.state()).norm(), 1e-4);
  EXPECT_LT(rates(plant.state()).norm(), 1e-4);
  EXPECT_LT(attitude(plant.state()).angularDistance(attitude(t.state)), 1e-4);
}

TEST(Trim, GivenHoverTrim_WhenControlMomentsComputed_ThenMatchAnalyticFlappingGains) {
  // GIVEN the trimmed hover
  const HelicopterParams p = xcell60_params();
  const TrimResult t = trim_hover(p);
  ASSERT_TRUE(t.converged);
  // WHEN the control moment matrix is computed
  const Eigen::Matrix3d b = hover_control_moments(p, t);
  // THEN the diagonal matches (K_beta + T h) * gain for the cyclics and -arm * dT_tr/dpedal
  // has the nose-left sign; off-diagonal coupling of the cyclics is small
  const MainRotorParams& mr = p.main_rotor;
  const double thrust = p.mass_kg * p.gravity_mps2;  // approx. hover thrust
  const double k_eff = mr.hub_stiffness_nm_per_rad + thrust * mr.hub_height_m;
  EXPECT_NEAR(b(0, 2), k_eff * mr.b_lat_rad_per_rad, 0.05 * k_eff * mr.b_lat_rad_per_rad);
  EXPECT_NEAR(b(1, 1), k_eff * mr.a_lon_rad_per_rad, 0.05 * k_eff * mr.a_lon_rad_per_rad);
  EXPECT_LT(b(2, 0), 0.0);
  EXPECT_LT(std::abs(b(0, 1)), 0.05 * std::abs(b(1, 1)));
  EXPECT_LT(std::abs(b(1, 2)), 0.05 * std::abs(b(0, 2)));
}

}  // namespace
}  // namespace heli::model
