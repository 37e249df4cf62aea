// unit.dds.checked_type: the type support the Readers register decodes a valid payload exactly
// and turns one that does not decode (not CDR, truncated) into a sample validate() refuses,
// without throwing (found by fuzz_wire_*: fastddsgen's deserialize lets BadParamException out
// and Fast DDS hands on a truncated sample with the previous sample's tail).
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "heartbeatPubSubTypes.h"
#include "heli/dds/checked_type.hpp"
#include "heli/dds/codes.hpp"
#include "heli/dds/conversions.hpp"
#include "sensor_samplePubSubTypes.h"

namespace heli::dds {
namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

msg::SensorSample valid_sensor_sample() {
  sensors::SensorSample s;
  s.t_s = 0.75;
  s.seq = 750;
  s.gyro_radps = math::Vec3(0.1, -0.2, 0.3);
  s.accel_mps2 = math::Vec3(0.0, 0.0, -9.8);
  s.attitude = math::Euler{0.05, -0.02, 1.0};
  s.gyro_fresh = true;
  msg::SensorSample m;
  to_msg(s, m);
  stamp(m, 3);
  return m;
}

std::vector<std::uint8_t> serialised(const msg::SensorSample& m) {
  CheckedPubSubType<msg::SensorSamplePubSubType> type;
  SerializedPayload_t p(type.getSerializedSizeProvider(const_cast<msg::SensorSample*>(&m))());
  EXPECT_TRUE(type.serialize(const_cast<msg::SensorSample*>(&m), &p));
  return std::vector<std::uint8_t>(p.data, p.data + p.length);
}

// Decodes `bytes` into `into` (which holds an earlier sample, as a reader's scratch sample does).
bool decode(const std::vector<std::uint8_t>& bytes, msg::SensorSample& into) {
  CheckedPubSubType<msg::SensorSamplePubSubType> type;
  SerializedPayload_t p(static_cast<std::uint32_t>(bytes.size()));
  if (!bytes.empty()) std::memcpy(p.data, bytes.data(), bytes.size());
  p.length = static_cast<std::uint32_t>(bytes.size());
  return type.deserialize(&p, &into);
}

TEST(CheckedType, ValidPayloadDecodesExactly) {
  // GIVEN a valid sample on the wire
  const msg::SensorSample sent = valid_sensor_sample();
  // WHEN it is decoded into a default sample
  msg::SensorSample got;
  const bool decoded = decode(serialised(sent), got);
  // THEN it is the sample sent, and accepted
  EXPECT_TRUE(decoded);
  EXPECT_EQ(got, sent);
  EXPECT_TRUE(validate(got).ok());
}

TEST(CheckedType, NonCdrEncapsulationIsRefusedWithoutThrowing) {
  // GIVEN a payload whose first octet is not 0 (not a CDR encapsulation header)
  std::vector<std::uint8_t> bytes = serialised(valid_sensor_sample());
  bytes[0] = 1;
  // WHEN it is decoded into a sample holding a valid earlier one
  msg::SensorSample got = valid_sensor_sample();
  bool decoded = true;
  EXPECT_NO_THROW(decoded = decode(bytes, got));
  // THEN the decode fails and validation refuses the sample on its first field
  EXPECT_FALSE(decoded);
  const Validation v = validate(got);
  EXPECT_EQ(v.reason, Reject::kNonFinite);
  EXPECT_STREQ(v.field, "sim_time_s");
}

TEST(CheckedType, UnknownEncapsulationKindIsRefusedWithoutThrowing) {
  // GIVEN a header with a kind Fast CDR does not know (0x00 0x07)
  std::vector<std::uint8_t> bytes = serialised(valid_sensor_sample());
  bytes[1] = 7;
  msg::SensorSample got = valid_sensor_sample();
  bool decoded = true;
  // WHEN it is decoded
  EXPECT_NO_THROW(decoded = decode(bytes, got));
  // THEN it is refused
  EXPECT_FALSE(decoded);
  EXPECT_FALSE(validate(got).ok());
}

TEST(CheckedType, TruncatedPayloadDoesNotPassAsTheEarlierSample) {
  // GIVEN a payload cut after its header and first fields, and a scratch sample that holds a
  // valid earlier sample (whose tail a plain decode would leave in place)
  const msg::SensorSample earlier = valid_sensor_sample();
  for (std::size_t keep : {std::size_t{0}, std::size_t{4}, std::size_t{20}, std::size_t{60}}) {
    std::vector<std::uint8_t> bytes = serialised(earlier);
    ASSERT_LT(keep, bytes.size());
    bytes.resize(keep);
    msg::SensorSample got = earlier;
    // WHEN it is decoded
    const bool decoded = decode(bytes, got);
    // THEN it is not decoded and validation refuses it
    EXPECT_FALSE(decoded) << keep << " octets";
    EXPECT_FALSE(validate(got).ok()) << keep << " octets";
  }
}

TEST(CheckedType, EveryMessageTypeGetsTheSameTreatment) {
  // GIVEN an empty payload for a lifecycle message
  CheckedPubSubType<msg::HeartbeatPubSubType> type;
  SerializedPayload_t p(0);
  msg::Heartbeat hb;
  hb.period_p50_us(1.0);
  // WHEN it is decoded
  const bool decoded = type.deserialize(&p, &hb);
  // THEN it is refused by validation, and the type keeps fastddsgen's name (writers and readers
  // of the plain type still match)
  EXPECT_FALSE(decoded);
  EXPECT_FALSE(validate(hb).ok());
  EXPECT_EQ(std::string(type.getName()), std::string(msg::HeartbeatPubSubType().getName()));
}

}  // namespace
}  // namespace heli::dds
