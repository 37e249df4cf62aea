#include <gtest/gtest.h>

#include <cmath>

#include "heli/scenario/reference.hpp"

namespace heli::scenario {
namespace {

ReferenceSegment seg(SignalType type, double t0, double amp, double dur = 0.0, double per = 0.0) {
  ReferenceSegment s;
  s.type = type;
  s.t_start_s = t0;
  s.amplitude_rad = amp;
  s.duration_s = dur;
  s.period_s = per;
  return s;
}

TEST(Reference, GivenStep_WhenEvaluated_ThenZeroBeforeAndAmplitudeFromStart) {
  // GIVEN a 0.2 rad step at 1 s
  ChannelReference r;
  r.segments = {seg(SignalType::kStep, 1.0, 0.2)};
  // WHEN / THEN
  EXPECT_DOUBLE_EQ(r.value(0.999), 0.0);
  EXPECT_DOUBLE_EQ(r.value(1.0), 0.2);
  EXPECT_DOUBLE_EQ(r.value(50.0), 0.2);
}

TEST(Reference, GivenStepAndReturn_WhenSummed_ThenBackToZero) {
  ChannelReference r;
  r.segments = {seg(SignalType::kStep, 1.0, 0.2), seg(SignalType::kStep, 4.0, -0.2)};
  EXPECT_DOUBLE_EQ(r.value(2.0), 0.2);
  EXPECT_DOUBLE_EQ(r.value(4.5), 0.0);
}

TEST(Reference, GivenRamp_WhenEvaluated_ThenLinearThenHeld) {
  ChannelReference r;
  r.segments = {seg(SignalType::kRamp, 2.0, 1.0, 2.0)};
  EXPECT_DOUBLE_EQ(r.value(2.0), 0.0);
  EXPECT_DOUBLE_EQ(r.value(3.0), 0.5);
  EXPECT_DOUBLE_EQ(r.value(10.0), 1.0);
}

TEST(Reference, GivenSine_WhenEvaluated_ThenQuarterPeriodPeakAndZeroAfterDuration) {
  ChannelReference r;
  r.segments = {seg(SignalType::kSine, 1.0, 0.1, 4.0, 2.0)};
  EXPECT_NEAR(r.value(1.5), 0.1, 1e-12);
  EXPECT_NEAR(r.value(2.5), -0.1, 1e-12);
  EXPECT_DOUBLE_EQ(r.value(5.5), 0.0);
}

TEST(Reference, GivenDoublet_WhenEvaluated_ThenPlusThenMinusThenZero) {
  ChannelReference r;
  r.segments = {seg(SignalType::kDoublet, 1.0, 0.1, 2.0)};
  EXPECT_DOUBLE_EQ(r.value(1.5), 0.1);
  EXPECT_DOUBLE_EQ(r.value(2.5), -0.1);
  EXPECT_DOUBLE_EQ(r.value(3.5), 0.0);
  const auto times = r.change_times();
  ASSERT_EQ(times.size(), 3u);
  EXPECT_DOUBLE_EQ(times[1], 2.0);
}

TEST(Reference, GivenTrimAttitude_WhenGenerated_ThenReferenceIsTrimPlusSegmentsAndYawWrapped) {
  // GIVEN a trim of (0.01, 0.02, 3.0) rad and a 0.5 rad yaw step
  std::array<ChannelReference, kChannelCount> ch{};
  ch[kYaw].segments = {seg(SignalType::kStep, 0.0, 0.5)};
  const ReferenceGenerator gen(ch, math::Euler{0.01, 0.02, 3.0});
  // WHEN evaluated
  const math::Euler e = gen.at(1.0);
  // THEN roll and pitch are the trim, yaw 3.5 rad wrapped into (-pi, pi]
  EXPECT_DOUBLE_EQ(e.roll_rad, 0.01);
  EXPECT_DOUBLE_EQ(e.pitch_rad, 0.02);
  EXPECT_NEAR(e.yaw_rad, 3.5 - 2.0 * math::kPi, 1e-12);
}

TEST(Reference, GivenBadSegments_WhenValidated_ThenMessageNamesField) {
  try {
    validate(seg(SignalType::kSine, 1.0, 0.1, 1.0, 0.0), "roll", 2);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("references.roll[2].period_s"), std::string::npos);
  }
  EXPECT_THROW(validate(seg(SignalType::kStep, -1.0, 0.1), "yaw", 0), std::invalid_argument);
  EXPECT_THROW(validate(seg(SignalType::kStep, 0.0, 2.0), "yaw", 0), std::invalid_argument);
  EXPECT_THROW(validate(seg(SignalType::kStep, 0.0, std::nan("")), "yaw", 0),
               std::invalid_argument);
}

}  // namespace
}  // namespace heli::scenario
