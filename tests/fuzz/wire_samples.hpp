#pragma once
// One valid sample of each loop and lifecycle message, built from library values with the
// product's own to_msg() (what a healthy service publishes). The wire targets start every
// decode from it; make_wire_seeds serialises it as the seed corpus.
#include <cstdint>

#include "heli/dds/codes.hpp"
#include "heli/dds/conversions.hpp"

namespace heli::fuzz {

// A plausible instant of a run: 1.5 s in, step 1500, a small bank [rad], a few rates [rad/s].
constexpr double kSimTimeS = 1.5;
constexpr std::uint64_t kStep = 1500;
constexpr std::uint64_t kSeq = 42;
constexpr double kRollRad = 0.1;
constexpr double kRateRadps = 0.2;
constexpr double kGravityMps2 = 9.80665;
constexpr double kPeriodUs = 1000.0;

template <typename Msg>
Msg valid_sample();

template <>
inline msg::PlantState valid_sample<msg::PlantState>() {
  model::StateVector x = model::StateVector::Zero();
  x(model::kQuat) = 1.0;  // level, heading north
  x(model::kOmega) = kRateRadps;
  dds::PlantExtras e;
  e.sim_time_s = kSimTimeS;
  e.step = kStep;
  e.specific_force_body_mps2 = math::Vec3(0.0, 0.0, -kGravityMps2);
  msg::PlantState m;
  dds::to_msg(x, e, m);
  dds::stamp(m, kSeq);
  return m;
}

template <>
inline msg::SensorSample valid_sample<msg::SensorSample>() {
  sensors::SensorSample s;
  s.t_s = kSimTimeS;
  s.seq = kStep;
  s.gyro_radps = math::Vec3(kRateRadps, 0.0, 0.0);
  s.accel_mps2 = math::Vec3(0.0, 0.0, -kGravityMps2);
  s.attitude = math::Euler{kRollRad, 0.0, 0.0};
  s.gyro_sample_t_s = s.accel_sample_t_s = s.attitude_sample_t_s = kSimTimeS;
  s.gyro_fresh = s.accel_fresh = s.attitude_fresh = true;
  msg::SensorSample m;
  dds::to_msg(s, m);
  dds::stamp(m, kSeq);
  return m;
}

template <>
inline msg::ActuatorCommand valid_sample<msg::ActuatorCommand>() {
  msg::ActuatorCommand m;
  dds::to_msg(model::ActuatorCommand{kRollRad, 0.0, 0.0, 0.0}, kStep, dds::kCommandFlagSaturated,
              m);
  m.sim_time_s(kSimTimeS);
  dds::stamp(m, kSeq);
  m.sensor_stamp_ns(m.stamp_ns());
  return m;
}

template <>
inline msg::AttitudeReference valid_sample<msg::AttitudeReference>() {
  msg::AttitudeReference m;
  dds::to_msg(math::Euler{kRollRad, 0.0, 0.0}, kSimTimeS, m);
  dds::set_next(math::Euler{kRollRad, 0.0, 0.0}, m);
  m.step(kStep);
  dds::stamp(m, kSeq);
  return m;
}

template <>
inline msg::ControllerTelemetry valid_sample<msg::ControllerTelemetry>() {
  control::ControllerOutput o;
  o.channel[0].ref_shaped = kRollRad;
  msg::ControllerTelemetry m;
  dds::to_msg(o, kSimTimeS, m);
  m.step(kStep);
  dds::stamp(m, kSeq);
  return m;
}

template <>
inline msg::Heartbeat valid_sample<msg::Heartbeat>() {
  msg::Heartbeat m;
  m.sim_time_s(kSimTimeS);
  m.service(static_cast<std::uint8_t>(dds::ServiceId::kController));
  m.state(static_cast<std::uint8_t>(dds::ServiceState::kRunning));
  m.loop_count(kStep);
  m.period_p50_us(kPeriodUs);
  m.period_p99_us(kPeriodUs);
  m.period_max_us(kPeriodUs);
  dds::stamp(m, kSeq);
  return m;
}

template <>
inline msg::ModeCommand valid_sample<msg::ModeCommand>() {
  msg::ModeCommand m;
  m.sim_time_s(kSimTimeS);
  m.mode(static_cast<std::uint8_t>(dds::Mode::kRun));
  m.clock(static_cast<std::uint8_t>(dds::ClockMode::kLockstep));
  m.run_id(7);
  dds::stamp(m, kSeq);
  return m;
}

template <>
inline msg::RunStatus valid_sample<msg::RunStatus>() {
  msg::RunStatus m;
  m.sim_time_s(kSimTimeS);
  m.state(static_cast<std::uint8_t>(dds::RunState::kRunning));
  m.failsafe(static_cast<std::uint8_t>(dds::Failsafe::kNone));
  m.steps(kStep);
  dds::stamp(m, kSeq);
  return m;
}

}  // namespace heli::fuzz
