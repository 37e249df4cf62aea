// unit.model.plant: Plant configure/reset/step.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "heli/model/plant.hpp"
#include "heli/model/trim.hpp"

namespace heli::model {
namespace {

TEST(Plant, GivenInvalidParams_WhenConfigured_ThenThrowsNamingField) {
  // GIVEN a zero mass WHEN configured THEN invalid_argument naming mass_kg
  HelicopterParams p = xcell60_params();
  p.mass_kg = 0.0;
  Plant plant;
  try {
    plant.configure(p);
    FAIL() << "configure accepted a zero mass";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mass_kg"), std::string::npos);
  }
}

TEST(Plant, GivenUnnormalisedInitialQuaternion_WhenReset_ThenNormalisedAndTimeZero) {
  // GIVEN a state whose quaternion has norm 2
  Plant plant;
  plant.configure(xcell60_params());
  StateVector x = zero_state();
  x.segment<4>(kQuat) << 2.0, 0.0, 0.0, 0.0;
  // WHEN reset THEN the stored quaternion has norm 1 and time restarts
  plant.step(ActuatorCommand{}, Environment{}, 0.01);
  plant.reset(x);
  EXPECT_NEAR(plant.state().segment<4>(kQuat).norm(), 1.0, 1e-15);
  EXPECT_EQ(plant.time_s(), 0.0);
}

TEST(Plant, GivenTumblingFreeBody_WhenStepped_ThenQuaternionNormIsOneAfterEveryStep) {
  // GIVEN a free body spinning fast
  HelicopterParams p = xcell60_params();
  p.aero_enabled = false;
  p.gravity_enabled = false;
  Plant plant;
  plant.configure(p);
  StateVector x = zero_state();
  set_rates(x, Vec3(20.0, -10.0, 30.0));
  plant.reset(x);
  // WHEN stepped with a coarse 10 ms step THEN the norm is renormalised each time
  for (int i = 0; i < 500; ++i) {
    plant.step(ActuatorCommand{}, Environment{}, 0.01);
    ASSERT_NEAR(plant.state().segment<4>(kQuat).norm(), 1.0, 1e-14);
  }
  EXPECT_NEAR(plant.time_s(), 5.0, 1e-9);
  EXPECT_TRUE(plant.finite());
}

/// The X-Cell plant reset to its hover trim.
class TrimmedPlant : public ::testing::Test {
 protected:
  void SetUp() override {
    plant.configure(p);
    plant.reset(t.state);
  }
  const HelicopterParams p = xcell60_params();
  const TrimResult t = trim_hover(p);
  Plant plant;
};

TEST_F(TrimmedPlant, GivenOutOfRangeCommand_WhenStepped_ThenServoSettlesAtTheLimit) {
  // GIVEN the trimmed plant and a lateral cyclic far past the limit
  ActuatorCommand u = t.command;
  u.lat_cyclic_rad = 5.0;
  // WHEN stepped 0.3 s
  for (int i = 0; i < 300; ++i) plant.step(u, Environment{}, 1e-3);
  // THEN the servo sits at the limit and the helicopter rolls right
  EXPECT_NEAR(plant.state()(kServoLatCyclic), p.limits.lat_cyclic.max_rad, 1e-6);
  EXPECT_GT(rates(plant.state()).x(), 0.0);
}

TEST_F(TrimmedPlant, GivenExternalYawTorque_WhenStepped_ThenYawRateBuildsInTorqueDirection) {
  // GIVEN trimmed hover and a +2 N·m yaw torque for 0.1 s
  Environment env;
  env.torque_body_nm = Vec3(0.0, 0.0, 2.0);
  // WHEN stepped THEN r grows positive, below the undamped value torque/Izz * t
  for (int i = 0; i < 100; ++i) plant.step(t.command, env, 1e-3);
  const double r = rates(plant.state()).z();
  EXPECT_GT(r, 0.0);
  EXPECT_LT(r, 2.0 / p.inertia_kgm2.z() * 0.1 + 1e-9);
}

TEST(Plant, GivenDivergentState_WhenCheckedFinite_ThenFalse) {
  // GIVEN a NaN in the initial state WHEN reset THEN finite() reports it
  Plant plant;
  plant.configure(xcell60_params());
  StateVector x = zero_state();
  x(kPos) = std::nan("");
  plant.reset(x);
  EXPECT_FALSE(plant.finite());
}

}  // namespace
}  // namespace heli::model
