// unit.model.params: validate(), the built-in X-Cell set and scaled().
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "error_message.hpp"
#include "heli/model/params.hpp"

namespace heli::model {
namespace {

// Runs validate() and returns its message ("" if it did not throw).
std::string validation_message(const HelicopterParams& p) {
  return test::error_message<std::invalid_argument>([&] { validate(p); });
}

TEST(Params, GivenXcell60_WhenValidated_ThenAccepted) {
  // GIVEN the built-in set WHEN validated THEN nothing is thrown
  EXPECT_NO_THROW(validate(xcell60_params()));
}

TEST(Params, GivenNegativeMass_WhenValidated_ThenMessageNamesFieldValueAndRule) {
  // GIVEN a negative mass
  HelicopterParams p = xcell60_params();
  p.mass_kg = -1.0;
  // WHEN validated THEN the message names the field, the value and what is accepted
  EXPECT_EQ(validation_message(p), "mass_kg: got -1, accepted: > 0");
}

TEST(Params, GivenZeroInertia_WhenValidated_ThenMessageNamesAxis) {
  // GIVEN a zero Iyy
  HelicopterParams p = xcell60_params();
  p.inertia_kgm2.y() = 0.0;
  // WHEN validated THEN the message names inertia_kgm2.yy
  EXPECT_NE(validation_message(p).find("inertia_kgm2.yy: got 0"), std::string::npos);
}

TEST(Params, GivenNaNRotorRadius_WhenValidated_ThenMessageNamesNestedField) {
  // GIVEN a NaN main-rotor radius
  HelicopterParams p = xcell60_params();
  p.main_rotor.radius_m = std::numeric_limits<double>::quiet_NaN();
  // WHEN validated THEN the nested field path appears and finiteness is asked for
  const std::string m = validation_message(p);
  EXPECT_NE(m.find("main_rotor.radius_m"), std::string::npos) << m;
  EXPECT_NE(m.find("finite"), std::string::npos) << m;
}

TEST(Params, GivenInvertedLimits_WhenValidated_ThenMaxNamed) {
  // GIVEN a pedal range with max below min
  HelicopterParams p = xcell60_params();
  p.limits.pedal.max_rad = p.limits.pedal.min_rad - 0.1;
  // WHEN validated THEN limits.pedal.max_rad is rejected
  EXPECT_NE(validation_message(p).find("limits.pedal.max_rad"), std::string::npos);
}

TEST(Params, GivenZeroServoTimeConstant_WhenValidated_ThenThrows) {
  // GIVEN a zero servo lag WHEN validated THEN servo.time_constant_s is named
  HelicopterParams p = xcell60_params();
  p.servo.time_constant_s = 0.0;
  EXPECT_NE(validation_message(p).find("servo.time_constant_s"), std::string::npos);
}

TEST(Params, GivenScaleFactors_WhenScaled_ThenOnlyMassAndInertiaChange) {
  // GIVEN the X-Cell WHEN scaled by 1.5 (inertia) and 0.8 (mass)
  const HelicopterParams p = xcell60_params();
  const HelicopterParams s = scaled(p, 1.5, 0.8);
  // THEN mass and inertia are scaled and everything else is equal
  EXPECT_DOUBLE_EQ(s.mass_kg, 0.8 * p.mass_kg);
  EXPECT_DOUBLE_EQ(s.inertia_kgm2.z(), 1.5 * p.inertia_kgm2.z());
  HelicopterParams back = s;
  back.mass_kg = p.mass_kg;
  back.inertia_kgm2 = p.inertia_kgm2;
  EXPECT_TRUE(back == p);
  EXPECT_TRUE(s != p);
  // AND a non-positive scale is rejected
  EXPECT_THROW(scaled(p, 0.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace heli::model
