#include "recorder.hpp"

#include <algorithm>
#include <bitset>
#include <cmath>

#include "heli/dds/codes.hpp"
#include "heli/dds/conversions.hpp"

namespace heli::supervisor {
namespace {

constexpr double kNsPerUs = 1e3;

sim::Vec3a to_array(const math::Euler& e) {
  return {e.roll_rad, e.pitch_rad, e.yaw_rad};
}

// Nearest-rank percentile of a sorted, non-empty list (p in [0, 100]).
double nearest_rank(const std::vector<double>& sorted, double p) {
  const double rank = std::ceil(p / 100.0 * static_cast<double>(sorted.size()));
  const auto i = static_cast<std::size_t>(std::max(rank, 1.0)) - 1U;
  return sorted[std::min(i, sorted.size() - 1U)];
}

}  // namespace

const char* to_string(LoopTopic t) noexcept {
  switch (t) {
    case LoopTopic::kPlantState:
      return "plant_state";
    case LoopTopic::kSensorSample:
      return "sensor_sample";
    case LoopTopic::kActuatorCommand:
      return "actuator_command";
    case LoopTopic::kControllerTelemetry:
      return "controller_telemetry";
  }
  return "?";
}

PeriodFigures period_figures(const std::vector<double>& periods_us) {
  PeriodFigures f;
  if (periods_us.empty()) return f;
  std::vector<double> sorted = periods_us;
  std::sort(sorted.begin(), sorted.end());
  f.p50_us = nearest_rank(sorted, 50.0);
  f.p99_us = nearest_rank(sorted, 99.0);
  f.max_us = sorted.back();
  return f;
}

Recorder::Recorder(std::uint64_t total_steps, std::uint64_t record_every, double dt_s)
    : total_steps_(total_steps),
      record_every_(std::max<std::uint64_t>(record_every, 1)),
      dt_s_(dt_s),
      rows_(static_cast<std::size_t>(total_steps)),
      parts_(static_cast<std::size_t>(total_steps) + 1U, 0U),
      rejected_(static_cast<std::size_t>(total_steps) + 1U, 0U) {
  for (TopicTiming& t : timing_) {
    // Retransmits aside, each topic carries at most one new sample per step.
    t.periods_us.reserve(static_cast<std::size_t>(total_steps) + 1U);
  }
}

bool Recorder::claim(std::uint64_t k, std::uint8_t part) noexcept {
  std::uint8_t& p = parts_[static_cast<std::size_t>(k)];
  if ((p & part) != 0U) return false;
  p = static_cast<std::uint8_t>(p | part);
  return true;
}

void Recorder::note_arrival(LoopTopic t, std::uint64_t seq, std::int64_t stamp_ns,
                            bool fresh) noexcept {
  TopicTiming& tt = timing_[index(t)];
  if (tt.any && seq > tt.last_seq + 1U) tt.seq_gaps += seq - tt.last_seq - 1U;
  if (!tt.any || seq > tt.last_seq) tt.last_seq = seq;
  tt.any = true;
  if (!fresh) {
    ++tt.duplicates;
    return;
  }
  ++tt.samples;
  if (tt.last_stamp_ns >= 0 && stamp_ns > tt.last_stamp_ns &&
      tt.periods_us.size() < tt.periods_us.capacity()) {
    tt.periods_us.push_back(static_cast<double>(stamp_ns - tt.last_stamp_ns) / kNsPerUs);
  }
  tt.last_stamp_ns = stamp_ns;
}

bool Recorder::on_plant_state(const msg::PlantState& m) noexcept {
  const std::uint64_t k = m.step();
  if (k > total_steps_) {
    ++timing_[index(LoopTopic::kPlantState)].out_of_range;
    return false;
  }
  const bool fresh = claim(k, kPartPlant);
  note_arrival(LoopTopic::kPlantState, m.seq(), m.stamp_ns(), fresh);
  if (!fresh) return false;
  if (!plant_seen_ || k > plant_step_) plant_step_ = k;
  plant_seen_ = true;
  if (k == total_steps_ || !recorded(k)) return true;
  sim::Row& r = rows_[static_cast<std::size_t>(k)];
  // The same time expression as ClosedLoop::record (step * dt), not the message's sim_time_s.
  r.t_s = static_cast<double>(k) * dt_s_;
  const math::Euler e{m.euler_rad()[0], m.euler_rad()[1], m.euler_rad()[2]};
  r.angle = to_array(e);
  const math::Vec3 w(m.rates_body_radps()[0], m.rates_body_radps()[1], m.rates_body_radps()[2]);
  // Euler-angle rates from body rates, eta_dot = W(phi, theta) * omega, as heli-sim records.
  const math::Vec3 er = math::euler_rate_matrix(e.roll_rad, e.pitch_rad) * w;
  for (std::size_t c = 0; c < 3; ++c) {
    r.body_rate[c] = w[static_cast<Eigen::Index>(c)];
    r.euler_rate[c] = er[static_cast<Eigen::Index>(c)];
    r.disturbance_torque[c] = m.disturbance_torque_body_nm()[c];
  }
  for (std::size_t i = 0; i < 4; ++i) r.servo[i] = m.servo_rad()[i];
  return true;
}

bool Recorder::on_reference(std::uint64_t k, const math::Euler& reference) noexcept {
  if (k >= total_steps_) return false;
  if (!claim(k, kPartReference)) return false;
  if (recorded(k)) rows_[static_cast<std::size_t>(k)].reference = to_array(reference);
  return true;
}

bool Recorder::on_telemetry(const msg::ControllerTelemetry& m) noexcept {
  const std::uint64_t k = m.step();
  if (k > total_steps_) {
    ++timing_[index(LoopTopic::kControllerTelemetry)].out_of_range;
    return false;
  }
  const bool fresh = claim(k, kPartTelemetry);
  note_arrival(LoopTopic::kControllerTelemetry, m.seq(), m.stamp_ns(), fresh);
  if (!fresh || k == total_steps_ || !recorded(k)) return fresh;
  sim::Row& r = rows_[static_cast<std::size_t>(k)];
  const auto ch = dds::telemetry_from_msg(m);
  for (std::size_t c = 0; c < 3; ++c) {
    r.td_v1[c] = ch[c].v1;
    r.td_v2[c] = ch[c].v2;
    r.z1[c] = ch[c].z1;
    r.z2[c] = ch[c].z2;
    r.z3[c] = ch[c].z3;
    r.u0[c] = ch[c].u0;
    r.u[c] = ch[c].u;
  }
  return true;
}

bool Recorder::on_command(const msg::ActuatorCommand& m) noexcept {
  const std::uint64_t k = m.step();
  if (k > total_steps_) {
    ++timing_[index(LoopTopic::kActuatorCommand)].out_of_range;
    return false;
  }
  const bool fresh = claim(k, kPartCommand);
  note_arrival(LoopTopic::kActuatorCommand, m.seq(), m.stamp_ns(), fresh);
  if (!fresh) return false;
  rejected_[static_cast<std::size_t>(k)] =
      (m.flags() & dds::kCommandFlagInputRejected) != 0U ? 1U : 0U;
  if (k == total_steps_ || !recorded(k)) return true;
  sim::Row& r = rows_[static_cast<std::size_t>(k)];
  // blade_pitch_rad is collective, lon, lat, pedal: the CSV's command order.
  for (std::size_t i = 0; i < 4; ++i) r.command[i] = m.blade_pitch_rad()[i];
  return true;
}

bool Recorder::on_sensor(const msg::SensorSample& m) noexcept {
  const std::uint64_t k = m.step();
  if (k > total_steps_) {
    ++timing_[index(LoopTopic::kSensorSample)].out_of_range;
    return false;
  }
  const bool fresh = claim(k, kPartSensor);
  note_arrival(LoopTopic::kSensorSample, m.seq(), m.stamp_ns(), fresh);
  if (!fresh) return false;
  if (k < total_steps_) {
    // heli-sim counts the suite's drops over the steps it simulated (0 .. total_steps-1).
    sensor_dropouts_ += std::bitset<8>(m.dropped_mask()).count();
  }
  if (k == total_steps_ || !recorded(k)) return true;
  rows_[static_cast<std::size_t>(k)].measured = {m.attitude_rad()[0], m.attitude_rad()[1],
                                                 m.attitude_rad()[2]};
  return true;
}

std::vector<sim::Row> Recorder::complete_rows(std::uint64_t end_step) const {
  std::vector<sim::Row> out;
  const std::uint64_t end = std::min(end_step, total_steps_);
  out.reserve(static_cast<std::size_t>(end / record_every_ + 1U));
  for (std::uint64_t k = 0; k < end; k += record_every_) {
    if (parts_[static_cast<std::size_t>(k)] == kPartsAll) {
      out.push_back(rows_[static_cast<std::size_t>(k)]);
    }
  }
  return out;
}

std::uint64_t Recorder::incomplete_rows(std::uint64_t end_step) const noexcept {
  std::uint64_t n = 0;
  const std::uint64_t end = std::min(end_step, total_steps_);
  for (std::uint64_t k = 0; k < end; k += record_every_) {
    if (parts_[static_cast<std::size_t>(k)] != kPartsAll) ++n;
  }
  return n;
}

std::uint64_t Recorder::rejected_controller_inputs(std::uint64_t controller_every) const noexcept {
  const std::uint64_t every = std::max<std::uint64_t>(controller_every, 1);
  std::uint64_t n = 0;
  for (std::uint64_t k = 0; k < total_steps_; k += every) {
    n += rejected_[static_cast<std::size_t>(k)];
  }
  return n;
}

}  // namespace heli::supervisor
