// unit.dds.conversions: IDL <-> library round trips are exact; validate() refuses bad samples.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "heli/dds/codes.hpp"
#include "heli/dds/conversions.hpp"

namespace heli::dds {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A state with every entry distinct and non-trivial, quaternion of a real attitude (unit).
model::StateVector distinct_state() {
  model::StateVector x;
  for (int i = 0; i < model::kStateSize; ++i) {
    x(i) = 0.01 * (i + 1) - 0.07;
  }
  model::set_attitude(x, math::quat_from_euler(math::Euler{0.1, -0.2, 2.5}));
  return x;
}

msg::PlantState valid_plant_state() {
  msg::PlantState m;
  PlantExtras e;
  e.sim_time_s = 1.25;
  e.step = 1250;
  e.specific_force_body_mps2 = math::Vec3(0.3, -0.2, -9.7);
  e.disturbance_torque_body_nm = math::Vec3(0.5, -1.5, 2.0);
  to_msg(distinct_state(), e, m);
  stamp(m, 7);
  return m;
}

sensors::SensorSample distinct_sensor_sample() {
  sensors::SensorSample s;
  s.t_s = 0.5;
  s.seq = 500;
  s.gyro_radps = math::Vec3(0.1, -0.2, 0.3);
  s.accel_mps2 = math::Vec3(0.4, -0.5, -9.6);
  s.attitude = math::Euler{0.05, -0.06, 3.0};
  s.gyro_fresh = true;
  s.accel_fresh = false;
  s.attitude_fresh = true;
  s.gyro_dropped = false;
  s.accel_dropped = true;
  s.attitude_dropped = false;
  s.gyro_sample_t_s = 0.499;
  s.accel_sample_t_s = 0.49;
  s.attitude_sample_t_s = 0.48;
  return s;
}

msg::SensorSample valid_sensor_msg() {
  msg::SensorSample m;
  to_msg(distinct_sensor_sample(), m);
  stamp(m, 3);
  return m;
}

msg::ActuatorCommand valid_command_msg() {
  msg::ActuatorCommand m;
  to_msg(model::ActuatorCommand{0.1, -0.02, 0.03, 0.04}, 9, kCommandFlagSaturated, m);
  stamp(m, 9);
  return m;
}

TEST(Conversions, GivenStateVector_WhenRoundTripped_ThenBitExact) {
  // GIVEN a state with distinct entries and plant extras
  const model::StateVector x = distinct_state();
  PlantExtras e;
  e.sim_time_s = 2.5;
  e.step = 2500;
  e.specific_force_body_mps2 = math::Vec3(1.0, 2.0, -3.0);
  e.disturbance_torque_body_nm = math::Vec3(-0.1, 0.2, -0.3);
  // WHEN converted to a PlantState and back
  msg::PlantState m;
  to_msg(x, e, m);
  const model::StateVector back = state_from_msg(m);
  const PlantExtras eb = extras_from_msg(m);
  // THEN every entry is identical, and euler_rad is the state's attitude
  for (int i = 0; i < model::kStateSize; ++i) {
    EXPECT_EQ(back(i), x(i)) << "entry " << i;
  }
  EXPECT_EQ(eb.sim_time_s, e.sim_time_s);
  EXPECT_EQ(eb.step, e.step);
  EXPECT_EQ(eb.specific_force_body_mps2, e.specific_force_body_mps2);
  EXPECT_EQ(eb.disturbance_torque_body_nm, e.disturbance_torque_body_nm);
  const math::Euler eu = model::attitude_euler(x);
  EXPECT_EQ(m.euler_rad()[0], eu.roll_rad);
  EXPECT_EQ(m.euler_rad()[1], eu.pitch_rad);
  EXPECT_EQ(m.euler_rad()[2], eu.yaw_rad);
  EXPECT_TRUE(validate(m).ok());
}

TEST(Conversions, GivenPlantState_WhenTruthExtracted_ThenMatchesFields) {
  // GIVEN a valid plant state
  const msg::PlantState m = valid_plant_state();
  // WHEN the sensor truth is extracted
  const sensors::SensorTruth t = truth_from_msg(m);
  // THEN rates, specific force, attitude and time are the message's
  EXPECT_EQ(t.t_s, m.sim_time_s());
  EXPECT_EQ(t.rates_body_radps.x(), m.rates_body_radps()[0]);
  EXPECT_EQ(t.specific_force_body_mps2.z(), m.specific_force_body_mps2()[2]);
  EXPECT_EQ(t.euler.yaw_rad, m.euler_rad()[2]);
}

TEST(Conversions, GivenSensorSample_WhenRoundTripped_ThenEveryFieldExact) {
  // GIVEN a sensor sample with distinct values and mixed flags
  const sensors::SensorSample s = distinct_sensor_sample();
  // WHEN converted and back
  msg::SensorSample m;
  to_msg(s, m);
  const sensors::SensorSample b = from_msg(m);
  // THEN every field is identical and the masks carry the bits
  EXPECT_EQ(b.t_s, s.t_s);
  EXPECT_EQ(b.seq, s.seq);
  EXPECT_EQ(b.gyro_radps, s.gyro_radps);
  EXPECT_EQ(b.accel_mps2, s.accel_mps2);
  EXPECT_EQ(b.attitude.roll_rad, s.attitude.roll_rad);
  EXPECT_EQ(b.attitude.pitch_rad, s.attitude.pitch_rad);
  EXPECT_EQ(b.attitude.yaw_rad, s.attitude.yaw_rad);
  EXPECT_EQ(b.gyro_fresh, s.gyro_fresh);
  EXPECT_EQ(b.accel_fresh, s.accel_fresh);
  EXPECT_EQ(b.attitude_fresh, s.attitude_fresh);
  EXPECT_EQ(b.gyro_dropped, s.gyro_dropped);
  EXPECT_EQ(b.accel_dropped, s.accel_dropped);
  EXPECT_EQ(b.attitude_dropped, s.attitude_dropped);
  EXPECT_EQ(b.gyro_sample_t_s, s.gyro_sample_t_s);
  EXPECT_EQ(b.accel_sample_t_s, s.accel_sample_t_s);
  EXPECT_EQ(b.attitude_sample_t_s, s.attitude_sample_t_s);
  EXPECT_EQ(m.fresh_mask(), kSensorBitGyro | kSensorBitAttitude);
  EXPECT_EQ(m.dropped_mask(), kSensorBitAccel);
}

TEST(Conversions, GivenActuatorCommand_WhenRoundTripped_ThenExactAndOrdered) {
  // GIVEN a command with distinct channels
  const model::ActuatorCommand u{0.11, -0.022, 0.033, -0.044};
  // WHEN converted with a step and flags, and back
  msg::ActuatorCommand m;
  to_msg(u, 42, kCommandFlagFailsafeHold, m);
  const model::ActuatorCommand b = from_msg(m);
  // THEN the order is collective, lon, lat, pedal and values are exact
  EXPECT_EQ(m.blade_pitch_rad()[0], u.collective_rad);
  EXPECT_EQ(m.blade_pitch_rad()[3], u.pedal_rad);
  EXPECT_EQ(b.collective_rad, u.collective_rad);
  EXPECT_EQ(b.lon_cyclic_rad, u.lon_cyclic_rad);
  EXPECT_EQ(b.lat_cyclic_rad, u.lat_cyclic_rad);
  EXPECT_EQ(b.pedal_rad, u.pedal_rad);
  EXPECT_EQ(m.step(), 42U);
  EXPECT_EQ(m.flags(), kCommandFlagFailsafeHold);
}

TEST(Conversions, GivenControllerOutput_WhenConverted_ThenFlagsSetAndTelemetryExact) {
  // GIVEN an ADRC output (u in the paper's order [pedal, lon, lat]), rejected and saturated
  control::ControllerOutput o;
  o.u_rad = math::Vec3(0.3, -0.1, 0.2);
  o.collective_rad = 0.15;
  o.input_valid = false;
  o.saturated = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const double k = static_cast<double>(i + 1);
    o.channel[i] = control::ChannelTelemetry{k, 2 * k, 3 * k, 4 * k, 5 * k, 6 * k, 7 * k};
  }
  // WHEN its command flags are taken and it is converted to telemetry
  const std::uint8_t flags = command_flags(o);
  msg::ControllerTelemetry t;
  to_msg(o, 0.75, t);
  const auto back = telemetry_from_msg(t);
  // THEN both flags are set; telemetry is exact
  EXPECT_EQ(flags, kCommandFlagInputRejected | kCommandFlagSaturated);
  EXPECT_EQ(t.sim_time_s(), 0.75);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].ref_shaped, o.channel[i].ref_shaped);
    EXPECT_EQ(back[i].ref_shaped_rate, o.channel[i].ref_shaped_rate);
    EXPECT_EQ(back[i].angle_est, o.channel[i].angle_est);
    EXPECT_EQ(back[i].rate_est, o.channel[i].rate_est);
    EXPECT_EQ(back[i].disturbance_est, o.channel[i].disturbance_est);
    EXPECT_EQ(back[i].u0, o.channel[i].u0);
    EXPECT_EQ(back[i].u, o.channel[i].u);
  }
}

TEST(Conversions, GivenEuler_WhenRoundTrippedAsReference_ThenExact) {
  // GIVEN an attitude
  const math::Euler e{0.1, -0.2, -3.1};
  // WHEN sent as a reference and back
  msg::AttitudeReference m;
  to_msg(e, 3.0, m);
  const math::Euler b = from_msg(m);
  // THEN exact
  EXPECT_EQ(b.roll_rad, e.roll_rad);
  EXPECT_EQ(b.pitch_rad, e.pitch_rad);
  EXPECT_EQ(b.yaw_rad, e.yaw_rad);
  EXPECT_EQ(m.sim_time_s(), 3.0);
  EXPECT_TRUE(validate(m).ok());
}

// --- validate(): each rule, field by field ----------------------------------------------------

void expect_reject(const Validation& v, Reject r, const char* field) {
  EXPECT_EQ(v.reason, r) << to_string(v.reason) << " at " << v.field;
  EXPECT_STREQ(v.field, field);
}

TEST(Validate, GivenValidSamples_WhenValidated_ThenAccepted) {
  // GIVEN valid samples of every loop type  WHEN validated  THEN all accepted
  EXPECT_TRUE(validate(valid_plant_state()).ok());
  EXPECT_TRUE(validate(valid_sensor_msg()).ok());
  EXPECT_TRUE(validate(valid_command_msg()).ok());
}

TEST(Validate, GivenPlantStateWithNonFiniteField_WhenValidated_ThenNonFiniteNamed) {
  // GIVEN a valid plant state with one NaN or Inf per field
  struct Case {
    const char* field;
    void (*poison)(msg::PlantState&);
  };
  const Case cases[] = {
      {"sim_time_s", [](msg::PlantState& m) { m.sim_time_s(kNan); }},
      {"position_ned_m", [](msg::PlantState& m) { m.position_ned_m()[2] = kInf; }},
      {"velocity_body_mps", [](msg::PlantState& m) { m.velocity_body_mps()[0] = kNan; }},
      {"attitude_wxyz", [](msg::PlantState& m) { m.attitude_wxyz()[3] = kNan; }},
      {"rates_body_radps", [](msg::PlantState& m) { m.rates_body_radps()[1] = -kInf; }},
      {"flapping_rad", [](msg::PlantState& m) { m.flapping_rad()[1] = kNan; }},
      {"servo_rad", [](msg::PlantState& m) { m.servo_rad()[3] = kInf; }},
      {"specific_force_body_mps2",
       [](msg::PlantState& m) { m.specific_force_body_mps2()[0] = kNan; }},
      {"disturbance_torque_body_nm",
       [](msg::PlantState& m) { m.disturbance_torque_body_nm()[2] = kInf; }},
      {"euler_rad", [](msg::PlantState& m) { m.euler_rad()[1] = kNan; }},
  };
  for (const Case& c : cases) {
    msg::PlantState m = valid_plant_state();
    c.poison(m);
    // WHEN validated  THEN refused as non-finite, naming the field
    expect_reject(validate(m), Reject::kNonFinite, c.field);
  }
}

TEST(Validate, GivenPlantStateOutOfRange_WhenValidated_ThenReasonPerField) {
  // GIVEN valid plant states with one out-of-range value each
  msg::PlantState m = valid_plant_state();
  m.euler_rad()[0] = math::kPi + 0.01;
  // WHEN validated  THEN each is refused with its reason
  expect_reject(validate(m), Reject::kAngleOutOfRange, "euler_rad");

  m = valid_plant_state();
  m.euler_rad()[1] = 0.5 * math::kPi + 0.01;
  expect_reject(validate(m), Reject::kAngleOutOfRange, "euler_rad");

  m = valid_plant_state();
  m.attitude_wxyz()[0] += 0.01;  // |q| - 1 of several 1e-3, past the tolerance
  expect_reject(validate(m), Reject::kQuaternionNorm, "attitude_wxyz");

  m = valid_plant_state();
  m.rates_body_radps()[2] = kMaxBodyRateRadps * 1.01;
  expect_reject(validate(m), Reject::kRateOutOfRange, "rates_body_radps");

  m = valid_plant_state();
  m.flapping_rad()[0] = -1.01;
  expect_reject(validate(m), Reject::kFlappingOutOfRange, "flapping_rad");

  m = valid_plant_state();
  m.servo_rad()[1] = 1.01;
  expect_reject(validate(m), Reject::kBladePitchOutOfRange, "servo_rad");

  m = valid_plant_state();
  m.specific_force_body_mps2()[2] = -kMaxSpecificForceMps2 * 1.01;
  expect_reject(validate(m), Reject::kAccelOutOfRange, "specific_force_body_mps2");

  m = valid_plant_state();
  m.sim_time_s(-0.001);
  expect_reject(validate(m), Reject::kNegativeTime, "sim_time_s");

  m = valid_plant_state();
  m.stamp_ns(-1);
  expect_reject(validate(m), Reject::kNegativeTime, "stamp_ns");
}

TEST(Validate, GivenAnglesExactlyAtBounds_WhenValidated_ThenAccepted) {
  // GIVEN angles exactly at +-pi (roll, yaw) and +-pi/2 (pitch), as wrap_pi and asin produce
  msg::AttitudeReference m;
  to_msg(math::Euler{-math::kPi, 0.5 * math::kPi, math::kPi}, 0.0, m);
  // WHEN validated  THEN accepted
  EXPECT_TRUE(validate(m).ok());
}

TEST(Validate, GivenSensorSampleBad_WhenValidated_ThenReasonPerField) {
  // GIVEN sensor samples with one bad value each  WHEN validated  THEN refused with the field
  msg::SensorSample m = valid_sensor_msg();
  m.gyro_radps()[0] = kNan;
  expect_reject(validate(m), Reject::kNonFinite, "gyro_radps");

  m = valid_sensor_msg();
  m.accel_mps2()[1] = kInf;
  expect_reject(validate(m), Reject::kNonFinite, "accel_mps2");

  m = valid_sensor_msg();
  m.attitude_rad()[2] = -math::kPi - 0.01;
  expect_reject(validate(m), Reject::kAngleOutOfRange, "attitude_rad");

  m = valid_sensor_msg();
  m.sample_time_s()[1] = kNan;
  expect_reject(validate(m), Reject::kNonFinite, "sample_time_s");

  m = valid_sensor_msg();
  m.sample_time_s()[0] = -1.0;
  expect_reject(validate(m), Reject::kNegativeTime, "sample_time_s");

  m = valid_sensor_msg();
  m.gyro_radps()[1] = -kMaxBodyRateRadps * 1.01;
  expect_reject(validate(m), Reject::kRateOutOfRange, "gyro_radps");

  m = valid_sensor_msg();
  m.accel_mps2()[0] = kMaxSpecificForceMps2 * 1.01;
  expect_reject(validate(m), Reject::kAccelOutOfRange, "accel_mps2");

  m = valid_sensor_msg();
  m.fresh_mask(0x08);
  expect_reject(validate(m), Reject::kBadBits, "fresh_mask");

  m = valid_sensor_msg();
  m.dropped_mask(0x80);
  expect_reject(validate(m), Reject::kBadBits, "dropped_mask");
}

TEST(Validate, GivenActuatorCommandBad_WhenValidated_ThenRefused) {
  // GIVEN commands with NaN, out-of-travel pitch or undefined flag bits
  msg::ActuatorCommand m = valid_command_msg();
  m.blade_pitch_rad()[2] = kNan;
  // WHEN validated  THEN each is refused with its reason ("never flown")
  expect_reject(validate(m), Reject::kNonFinite, "blade_pitch_rad");

  m = valid_command_msg();
  m.blade_pitch_rad()[0] = 1.0 + 1e-6;
  expect_reject(validate(m), Reject::kBladePitchOutOfRange, "blade_pitch_rad");

  m = valid_command_msg();
  m.blade_pitch_rad()[3] = -1.5;
  expect_reject(validate(m), Reject::kBladePitchOutOfRange, "blade_pitch_rad");

  m = valid_command_msg();
  m.flags(0x08);
  expect_reject(validate(m), Reject::kBadBits, "flags");

  m = valid_command_msg();
  m.sim_time_s(kInf);
  expect_reject(validate(m), Reject::kNonFinite, "sim_time_s");
}

TEST(Validate, GivenActuatorCommandSensorStamp_WhenValidated_ThenOnlyNegativeRefused) {
  // GIVEN commands answering no sensor sample (0), a sample stamped at 12345 ns, and one at -1
  msg::ActuatorCommand none = valid_command_msg();
  none.sensor_stamp_ns(0);
  msg::ActuatorCommand stamped = valid_command_msg();
  stamped.sensor_stamp_ns(12345);
  msg::ActuatorCommand negative = valid_command_msg();
  negative.sensor_stamp_ns(-1);
  // WHEN validated  THEN 0 and a positive stamp pass, the negative one is a negative time
  EXPECT_TRUE(validate(none).ok());
  EXPECT_TRUE(validate(stamped).ok());
  expect_reject(validate(negative), Reject::kNegativeTime, "sensor_stamp_ns");
}

TEST(Validate, GivenReferenceOrTelemetryBad_WhenValidated_ThenRefused) {
  // GIVEN a reference beyond +-pi and telemetry with a NaN
  msg::AttitudeReference r;
  to_msg(math::Euler{0.0, 0.0, 3.5}, 0.0, r);
  msg::ControllerTelemetry t;
  to_msg(control::ControllerOutput{}, 0.0, t);
  EXPECT_TRUE(validate(t).ok());
  t.disturbance_est()[1] = kNan;
  // WHEN validated  THEN refused
  expect_reject(validate(r), Reject::kAngleOutOfRange, "euler_rad");
  expect_reject(validate(t), Reject::kNonFinite, "disturbance_est");
}

TEST(Validate, GivenReferenceLookAhead_WhenValidated_ThenCheckedLikeTheReference) {
  // GIVEN a reference with a valid look-ahead, one whose look-ahead is beyond +-pi, one with an
  // undefined flag bit, and one without look-ahead carrying a NaN in the unused field
  msg::AttitudeReference ok;
  to_msg(math::Euler{0.1, 0.0, 0.0}, 0.0, ok);
  set_next(math::Euler{0.2, 0.0, 0.0}, ok);
  msg::AttitudeReference far = ok;
  set_next(math::Euler{0.0, 0.0, 3.5}, far);
  msg::AttitudeReference bits = ok;
  bits.flags(static_cast<std::uint8_t>(kReferenceFlagNext | 0x4U));
  msg::AttitudeReference unused_nan;
  to_msg(math::Euler{0.1, 0.0, 0.0}, 0.0, unused_nan);
  unused_nan.next_euler_rad()[0] = kNan;
  // WHEN validated  THEN only the first passes and its look-ahead reads back
  EXPECT_TRUE(validate(ok).ok());
  EXPECT_DOUBLE_EQ(next_from_msg(ok).roll_rad, 0.2);
  expect_reject(validate(far), Reject::kAngleOutOfRange, "next_euler_rad");
  expect_reject(validate(bits), Reject::kBadBits, "flags");
  expect_reject(validate(unused_nan), Reject::kNonFinite, "next_euler_rad");
}

TEST(Validate, GivenEnumOctetsOutOfRange_WhenValidated_ThenBadEnum) {
  // GIVEN heartbeat, mode command and run status with undefined codes
  msg::Heartbeat h;
  h.service(static_cast<std::uint8_t>(ServiceId::kSupervisor));
  h.state(static_cast<std::uint8_t>(ServiceState::kStopping));
  EXPECT_TRUE(validate(h).ok());
  h.service(kServiceIdMax + 1);
  msg::Heartbeat h2;
  h2.state(kServiceStateMax + 1);
  msg::Heartbeat h3;
  h3.period_p99_us(kNan);
  msg::ModeCommand mc;
  mc.mode(static_cast<std::uint8_t>(Mode::kStop));
  mc.clock(static_cast<std::uint8_t>(ClockMode::kLockstep));
  EXPECT_TRUE(validate(mc).ok());
  msg::ModeCommand mc2;
  mc2.mode(kModeMax + 1);
  msg::ModeCommand mc3;
  mc3.clock(kClockModeMax + 1);
  msg::RunStatus rs;
  rs.failsafe(kFailsafeMax + 1);
  msg::RunStatus rs2;
  rs2.state(kRunStateMax + 1);
  // WHEN validated  THEN refused naming the octet
  expect_reject(validate(h), Reject::kBadEnum, "service");
  expect_reject(validate(h2), Reject::kBadEnum, "state");
  expect_reject(validate(h3), Reject::kNonFinite, "period_us");
  expect_reject(validate(mc2), Reject::kBadEnum, "mode");
  expect_reject(validate(mc3), Reject::kBadEnum, "clock");
  expect_reject(validate(rs), Reject::kBadEnum, "failsafe");
  expect_reject(validate(rs2), Reject::kBadEnum, "state");
}

TEST(Stamp, GivenMessage_WhenStamped_ThenSeqSetAndStampFromSteadyClock) {
  // GIVEN a message and the steady clock before
  msg::AttitudeReference m;
  const std::int64_t before = steady_now_ns();
  // WHEN stamped
  stamp(m, 123);
  // THEN seq is set and the stamp is not earlier than before
  EXPECT_EQ(m.seq(), 123U);
  EXPECT_GE(m.stamp_ns(), before);
}

}  // namespace
}  // namespace heli::dds
