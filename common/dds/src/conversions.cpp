#include "heli/dds/conversions.hpp"

#include <chrono>
#include <cmath>

#include "heli/dds/codes.hpp"
#include "heli/util/enum_names.hpp"

namespace heli::dds {

namespace {

template <std::size_t N>
void put(std::array<double, N>& dst, const math::Vec3& v) noexcept {
  static_assert(N == 3, "a Vec3 fills a 3-array");
  dst[0] = v.x();
  dst[1] = v.y();
  dst[2] = v.z();
}

math::Vec3 vec(const std::array<double, 3>& a) noexcept {
  return math::Vec3(a[0], a[1], a[2]);
}

std::uint8_t bit_if(bool on, std::uint8_t bit) noexcept {
  return on ? bit : std::uint8_t{0};
}

// Checks run in a fixed order per message; the first failure names the field.
class Checker {
 public:
  bool failed() const noexcept { return !result_.ok(); }
  Validation result() const noexcept { return result_; }

  void fail(Reject r, const char* field) noexcept {
    if (!failed()) {
      result_ = Validation{r, field};
    }
  }
  void finite(double v, const char* field) noexcept {
    if (!std::isfinite(v)) {
      fail(Reject::kNonFinite, field);
    }
  }
  template <std::size_t N>
  void finite(const std::array<double, N>& a, const char* field) noexcept {
    for (double v : a) {
      finite(v, field);
    }
  }
  template <std::size_t N>
  void bounded(const std::array<double, N>& a, double limit, Reject r, const char* field) noexcept {
    for (double v : a) {
      if (std::abs(v) > limit) {
        fail(r, field);
      }
    }
  }
  // Roll and yaw in [-pi, pi], pitch in [-pi/2, pi/2] (ZYX; beyond them the angles alias).
  void euler(const std::array<double, 3>& a, const char* field) noexcept {
    finite(a, field);
    if (failed()) {
      return;
    }
    const double k = math::kPi + kAngleSlackRad;
    if (std::abs(a[0]) > k || std::abs(a[1]) > 0.5 * math::kPi + kAngleSlackRad ||
        std::abs(a[2]) > k) {
      fail(Reject::kAngleOutOfRange, field);
    }
  }
  template <typename Msg>
  void header(const Msg& m) noexcept {
    finite(m.sim_time_s(), "sim_time_s");
    if (!failed() && m.sim_time_s() < 0.0) {
      fail(Reject::kNegativeTime, "sim_time_s");
    }
    if (m.stamp_ns() < 0) {
      fail(Reject::kNegativeTime, "stamp_ns");
    }
  }
  void at_most(std::uint8_t v, std::uint8_t max, const char* field) noexcept {
    if (v > max) {
      fail(Reject::kBadEnum, field);
    }
  }
  void bits(std::uint8_t v, std::uint8_t allowed, const char* field) noexcept {
    if ((v & static_cast<std::uint8_t>(~allowed)) != 0U) {
      fail(Reject::kBadBits, field);
    }
  }

 private:
  Validation result_{};
};

}  // namespace

std::int64_t steady_now_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// --- PlantState ----------------------------------------------------------------------------------

void to_msg(const model::StateVector& x, const PlantExtras& extras, msg::PlantState& out) noexcept {
  out.sim_time_s(extras.sim_time_s);
  out.step(extras.step);
  put(out.position_ned_m(), x.segment<3>(model::kPos));
  put(out.velocity_body_mps(), x.segment<3>(model::kVel));
  for (std::size_t i = 0; i < 4; ++i) {
    out.attitude_wxyz()[i] = x(model::kQuat + static_cast<int>(i));
  }
  put(out.rates_body_radps(), x.segment<3>(model::kOmega));
  out.flapping_rad()[0] = x(model::kA1s);
  out.flapping_rad()[1] = x(model::kB1s);
  for (std::size_t i = 0; i < 4; ++i) {
    out.servo_rad()[i] = x(model::kServo + static_cast<int>(i));
  }
  put(out.specific_force_body_mps2(), extras.specific_force_body_mps2);
  const math::Euler e = model::attitude_euler(x);
  out.euler_rad() = {e.roll_rad, e.pitch_rad, e.yaw_rad};
  put(out.disturbance_torque_body_nm(), extras.disturbance_torque_body_nm);
}

model::StateVector state_from_msg(const msg::PlantState& m) noexcept {
  model::StateVector x;
  x.segment<3>(model::kPos) = vec(m.position_ned_m());
  x.segment<3>(model::kVel) = vec(m.velocity_body_mps());
  for (std::size_t i = 0; i < 4; ++i) {
    x(model::kQuat + static_cast<int>(i)) = m.attitude_wxyz()[i];
  }
  x.segment<3>(model::kOmega) = vec(m.rates_body_radps());
  x(model::kA1s) = m.flapping_rad()[0];
  x(model::kB1s) = m.flapping_rad()[1];
  for (std::size_t i = 0; i < 4; ++i) {
    x(model::kServo + static_cast<int>(i)) = m.servo_rad()[i];
  }
  return x;
}

PlantExtras extras_from_msg(const msg::PlantState& m) noexcept {
  PlantExtras e;
  e.sim_time_s = m.sim_time_s();
  e.step = m.step();
  e.specific_force_body_mps2 = vec(m.specific_force_body_mps2());
  e.disturbance_torque_body_nm = vec(m.disturbance_torque_body_nm());
  return e;
}

sensors::SensorTruth truth_from_msg(const msg::PlantState& m) noexcept {
  sensors::SensorTruth t;
  t.t_s = m.sim_time_s();
  t.rates_body_radps = vec(m.rates_body_radps());
  t.specific_force_body_mps2 = vec(m.specific_force_body_mps2());
  t.euler = math::Euler{m.euler_rad()[0], m.euler_rad()[1], m.euler_rad()[2]};
  return t;
}

// --- SensorSample --------------------------------------------------------------------------------

void to_msg(const sensors::SensorSample& s, msg::SensorSample& out) noexcept {
  out.sim_time_s(s.t_s);
  out.step(s.seq);
  put(out.gyro_radps(), s.gyro_radps);
  put(out.accel_mps2(), s.accel_mps2);
  out.attitude_rad() = {s.attitude.roll_rad, s.attitude.pitch_rad, s.attitude.yaw_rad};
  out.sample_time_s() = {s.gyro_sample_t_s, s.accel_sample_t_s, s.attitude_sample_t_s};
  out.fresh_mask(static_cast<std::uint8_t>(bit_if(s.gyro_fresh, kSensorBitGyro) |
                                           bit_if(s.accel_fresh, kSensorBitAccel) |
                                           bit_if(s.attitude_fresh, kSensorBitAttitude)));
  out.dropped_mask(static_cast<std::uint8_t>(bit_if(s.gyro_dropped, kSensorBitGyro) |
                                             bit_if(s.accel_dropped, kSensorBitAccel) |
                                             bit_if(s.attitude_dropped, kSensorBitAttitude)));
}

sensors::SensorSample from_msg(const msg::SensorSample& m) noexcept {
  sensors::SensorSample s;
  s.t_s = m.sim_time_s();
  s.seq = m.step();
  s.gyro_radps = vec(m.gyro_radps());
  s.accel_mps2 = vec(m.accel_mps2());
  s.attitude = math::Euler{m.attitude_rad()[0], m.attitude_rad()[1], m.attitude_rad()[2]};
  s.gyro_sample_t_s = m.sample_time_s()[0];
  s.accel_sample_t_s = m.sample_time_s()[1];
  s.attitude_sample_t_s = m.sample_time_s()[2];
  s.gyro_fresh = (m.fresh_mask() & kSensorBitGyro) != 0U;
  s.accel_fresh = (m.fresh_mask() & kSensorBitAccel) != 0U;
  s.attitude_fresh = (m.fresh_mask() & kSensorBitAttitude) != 0U;
  s.gyro_dropped = (m.dropped_mask() & kSensorBitGyro) != 0U;
  s.accel_dropped = (m.dropped_mask() & kSensorBitAccel) != 0U;
  s.attitude_dropped = (m.dropped_mask() & kSensorBitAttitude) != 0U;
  return s;
}

// --- ActuatorCommand -----------------------------------------------------------------------------

void to_msg(const model::ActuatorCommand& u, std::uint64_t step, std::uint8_t flags,
            msg::ActuatorCommand& out) noexcept {
  out.step(step);
  out.blade_pitch_rad() = {u.collective_rad, u.lon_cyclic_rad, u.lat_cyclic_rad, u.pedal_rad};
  out.flags(flags);
}

std::uint8_t command_flags(const control::ControllerOutput& o) noexcept {
  return static_cast<std::uint8_t>(bit_if(!o.input_valid, kCommandFlagInputRejected) |
                                   bit_if(o.saturated, kCommandFlagSaturated));
}

model::ActuatorCommand from_msg(const msg::ActuatorCommand& m) noexcept {
  const auto& b = m.blade_pitch_rad();
  return model::ActuatorCommand{b[0], b[1], b[2], b[3]};
}

// --- ControllerTelemetry -------------------------------------------------------------------------

void to_msg(const control::ControllerOutput& o, double sim_time_s,
            msg::ControllerTelemetry& out) noexcept {
  out.sim_time_s(sim_time_s);
  for (std::size_t i = 0; i < 3; ++i) {
    const control::ChannelTelemetry& c = o.channel[i];
    out.ref_shaped()[i] = c.ref_shaped;
    out.ref_shaped_rate()[i] = c.ref_shaped_rate;
    out.angle_est()[i] = c.angle_est;
    out.rate_est()[i] = c.rate_est;
    out.disturbance_est()[i] = c.disturbance_est;
    out.u0()[i] = c.u0;
    out.u()[i] = c.u;
  }
}

std::array<control::ChannelTelemetry, 3> telemetry_from_msg(
    const msg::ControllerTelemetry& m) noexcept {
  std::array<control::ChannelTelemetry, 3> t{};
  for (std::size_t i = 0; i < 3; ++i) {
    t[i] = control::ChannelTelemetry{m.ref_shaped()[i], m.ref_shaped_rate()[i], m.angle_est()[i],
                                     m.rate_est()[i],   m.disturbance_est()[i], m.u0()[i],
                                     m.u()[i]};
  }
  return t;
}

// --- AttitudeReference ---------------------------------------------------------------------------

void to_msg(const math::Euler& e, double sim_time_s, msg::AttitudeReference& out) noexcept {
  out.sim_time_s(sim_time_s);
  out.euler_rad() = {e.roll_rad, e.pitch_rad, e.yaw_rad};
  out.next_euler_rad() = {0.0, 0.0, 0.0};
  out.flags(0);
}

math::Euler from_msg(const msg::AttitudeReference& m) noexcept {
  return math::Euler{m.euler_rad()[0], m.euler_rad()[1], m.euler_rad()[2]};
}

void set_next(const math::Euler& next, msg::AttitudeReference& out) noexcept {
  out.next_euler_rad() = {next.roll_rad, next.pitch_rad, next.yaw_rad};
  out.flags(static_cast<std::uint8_t>(out.flags() | kReferenceFlagNext));
}

math::Euler next_from_msg(const msg::AttitudeReference& m) noexcept {
  return math::Euler{m.next_euler_rad()[0], m.next_euler_rad()[1], m.next_euler_rad()[2]};
}

// --- Validation ----------------------------------------------------------------------------------

constexpr auto kRejectNames = util::enum_names<Reject>(
    "accepted", "non-finite value", "negative time", "angle out of range", "quaternion not unit",
    "body rate out of range", "specific force out of range", "flapping out of range",
    "blade pitch out of range", "undefined bits set", "undefined enum value");

const char* to_string(Reject r) noexcept {
  return util::name_of(kRejectNames, r);
}

Validation validate(const msg::PlantState& m) noexcept {
  Checker c;
  c.header(m);
  c.finite(m.position_ned_m(), "position_ned_m");
  c.finite(m.velocity_body_mps(), "velocity_body_mps");
  c.finite(m.attitude_wxyz(), "attitude_wxyz");
  c.finite(m.rates_body_radps(), "rates_body_radps");
  c.finite(m.flapping_rad(), "flapping_rad");
  c.finite(m.servo_rad(), "servo_rad");
  c.finite(m.specific_force_body_mps2(), "specific_force_body_mps2");
  c.finite(m.disturbance_torque_body_nm(), "disturbance_torque_body_nm");
  c.euler(m.euler_rad(), "euler_rad");
  if (c.failed()) {
    return c.result();
  }
  const auto& q = m.attitude_wxyz();
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
    c.fail(Reject::kQuaternionNorm, "attitude_wxyz");
  }
  c.bounded(m.rates_body_radps(), kMaxBodyRateRadps, Reject::kRateOutOfRange, "rates_body_radps");
  c.bounded(m.flapping_rad(), kMaxFlappingRad, Reject::kFlappingOutOfRange, "flapping_rad");
  c.bounded(m.servo_rad(), kMaxBladePitchRad, Reject::kBladePitchOutOfRange, "servo_rad");
  c.bounded(m.specific_force_body_mps2(), kMaxSpecificForceMps2, Reject::kAccelOutOfRange,
            "specific_force_body_mps2");
  return c.result();
}

Validation validate(const msg::SensorSample& m) noexcept {
  Checker c;
  c.header(m);
  c.finite(m.gyro_radps(), "gyro_radps");
  c.finite(m.accel_mps2(), "accel_mps2");
  c.finite(m.sample_time_s(), "sample_time_s");
  c.euler(m.attitude_rad(), "attitude_rad");
  if (c.failed()) {
    return c.result();
  }
  for (double t : m.sample_time_s()) {
    if (t < 0.0) {
      c.fail(Reject::kNegativeTime, "sample_time_s");
    }
  }
  c.bounded(m.gyro_radps(), kMaxBodyRateRadps, Reject::kRateOutOfRange, "gyro_radps");
  c.bounded(m.accel_mps2(), kMaxSpecificForceMps2, Reject::kAccelOutOfRange, "accel_mps2");
  c.bits(m.fresh_mask(), kSensorMaskAll, "fresh_mask");
  c.bits(m.dropped_mask(), kSensorMaskAll, "dropped_mask");
  return c.result();
}

Validation validate(const msg::ActuatorCommand& m) noexcept {
  Checker c;
  c.header(m);
  if (m.sensor_stamp_ns() < 0) c.fail(Reject::kNegativeTime, "sensor_stamp_ns");
  c.finite(m.blade_pitch_rad(), "blade_pitch_rad");
  c.bounded(m.blade_pitch_rad(), kMaxBladePitchRad, Reject::kBladePitchOutOfRange,
            "blade_pitch_rad");
  c.bits(m.flags(), kCommandFlagsAll, "flags");
  return c.result();
}

Validation validate(const msg::AttitudeReference& m) noexcept {
  Checker c;
  c.header(m);
  c.euler(m.euler_rad(), "euler_rad");
  c.bits(m.flags(), kReferenceFlagsAll, "flags");
  if ((m.flags() & kReferenceFlagNext) != 0U) {
    c.euler(m.next_euler_rad(), "next_euler_rad");
  } else {
    c.finite(m.next_euler_rad(), "next_euler_rad");  // unused, but never carried as NaN / Inf
  }
  return c.result();
}

Validation validate(const msg::ControllerTelemetry& m) noexcept {
  Checker c;
  c.header(m);
  c.finite(m.ref_shaped(), "ref_shaped");
  c.finite(m.ref_shaped_rate(), "ref_shaped_rate");
  c.finite(m.angle_est(), "angle_est");
  c.finite(m.rate_est(), "rate_est");
  c.finite(m.disturbance_est(), "disturbance_est");
  c.finite(m.u0(), "u0");
  c.finite(m.u(), "u");
  return c.result();
}

Validation validate(const msg::Heartbeat& m) noexcept {
  Checker c;
  c.header(m);
  c.at_most(m.service(), kServiceIdMax, "service");
  c.at_most(m.state(), kServiceStateMax, "state");
  const std::array<double, 3> periods{m.period_p50_us(), m.period_p99_us(), m.period_max_us()};
  c.finite(periods, "period_us");
  for (double p : periods) {
    if (p < 0.0) {
      c.fail(Reject::kNegativeTime, "period_us");
    }
  }
  return c.result();
}

Validation validate(const msg::ModeCommand& m) noexcept {
  Checker c;
  c.header(m);
  c.at_most(m.mode(), kModeMax, "mode");
  c.at_most(m.clock(), kClockModeMax, "clock");
  return c.result();
}

Validation validate(const msg::RunStatus& m) noexcept {
  Checker c;
  c.header(m);
  c.at_most(m.state(), kRunStateMax, "state");
  c.at_most(m.failsafe(), kFailsafeMax, "failsafe");
  return c.result();
}

}  // namespace heli::dds
