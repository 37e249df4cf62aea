// The paper preset follows section 4.1 exactly.
#include <gtest/gtest.h>

#include "heli/control/presets.hpp"

namespace heli::control {
namespace {

TEST(Presets, GivenStep1ms_WhenPaperPresetBuilt_ThenSection41Values) {
  // GIVEN h = 1 ms  WHEN built
  const double h = 0.001;
  const AdrcParams p = paper_preset(h);
  // THEN r0 = 1e-4/h^2 = 100, beta = 1/h = 1000, 1/(3h^2) = 333333.3, 1/(32h^3) = 3.125e7,
  //      delta = 1e-4, r1 = 0.5/h^2 = 5e5, h1 = 5h = 0.005, NLESO + fhan with the corrected sign
  EXPECT_EQ(p.preset_name, "paper");
  EXPECT_DOUBLE_EQ(p.h_s, h);
  for (const ChannelParams* c : {&p.roll, &p.pitch, &p.yaw}) {
    EXPECT_NEAR(c->td.r, 100.0, 1e-9);
    EXPECT_DOUBLE_EQ(c->td.h_s, h);
    EXPECT_EQ(c->eso.type, EsoType::kNonlinear);
    EXPECT_NEAR(c->eso.beta1, 1000.0, 1e-9);
    EXPECT_NEAR(c->eso.beta2, 1e6 / 3.0, 1e-6);
    EXPECT_NEAR(c->eso.beta3, 1e9 / 32.0, 1e-3);
    EXPECT_DOUBLE_EQ(c->eso.delta, 1e-4);
    EXPECT_DOUBLE_EQ(c->eso.b0, 1.0);
    EXPECT_EQ(c->nlsef.type, NlsefType::kFhan);
    EXPECT_NEAR(c->nlsef.r1, 5e5, 1e-6);
    EXPECT_NEAR(c->nlsef.h1_s, 0.005, 1e-15);
    EXPECT_DOUBLE_EQ(c->nlsef.c, 1.0);
    EXPECT_FALSE(c->nlsef.literal_paper_sign);
    EXPECT_GE(c->u_limit, 1e5);
  }
  EXPECT_NO_THROW(validate(p));
}

TEST(Presets, GivenBandwidths_WhenLinearChannelBuilt_ThenGaoGains) {
  // GIVEN wc = 8, omega0 = 60  WHEN built  THEN kp = 64, kd = 16, beta = 180, 10800, 216000
  const ChannelParams c = linear_channel(0.001, 8.0, 60.0, 10.0, 200.0);
  EXPECT_DOUBLE_EQ(c.nlsef.kp, 64.0);
  EXPECT_DOUBLE_EQ(c.nlsef.kd, 16.0);
  EXPECT_DOUBLE_EQ(c.eso.beta1, 180.0);
  EXPECT_DOUBLE_EQ(c.eso.beta2, 10800.0);
  EXPECT_DOUBLE_EQ(c.eso.beta3, 216000.0);
  EXPECT_EQ(c.eso.type, EsoType::kLinear);
  EXPECT_NO_THROW(validate(c, 0.001));
}

}  // namespace
}  // namespace heli::control
