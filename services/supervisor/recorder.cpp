#include "recorder.hpp"

#include <algorithm>
#include <bitset>
#include <chrono>
#include <cmath>

#include "heli/dds/codes.hpp"
#include "heli/dds/conversions.hpp"
#include "heli/metrics/percentile.hpp"
#include "heli/util/enum_names.hpp"

namespace heli::supervisor {
namespace {

constexpr double kNsPerUs = 1e3;
/// Steps a part may run ahead of the newest plant state taken (the readers keep 64 samples; a
/// sensor sample of step k can be taken before PlantState(k) in one drain) [-].
constexpr std::uint64_t kAheadSteps = 256;
/// Rows the ring holds at least [-]: kReleaseAgeS of a lockstep run at 5 000 steps/s with
/// room to spare (3.5 MB).
constexpr std::uint64_t kMinRingSteps = 8192;

std::int64_t steady_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

sim::Vec3a to_array(const math::Euler& e) {
  return {e.roll_rad, e.pitch_rad, e.yaw_rad};
}

// Nearest-rank percentile (p in [0, 100]) of a histogram of n > 0 values: the middle of its bin.
double nearest_rank(const std::vector<std::uint32_t>& bins, std::uint64_t n, double p) {
  const std::uint64_t rank = metrics::nearest_rank(n, p);
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < bins.size(); ++i) {
    seen += bins[i];
    if (seen >= rank) return (static_cast<double>(i) + 0.5) * kPeriodBinUs;
  }
  return (static_cast<double>(bins.size()) - 0.5) * kPeriodBinUs;
}

// Multiples of `every` in [a, b).
std::uint64_t multiples_in(std::uint64_t a, std::uint64_t b, std::uint64_t every) {
  if (b <= a) return 0;
  return (b + every - 1U) / every - (a + every - 1U) / every;
}

std::size_t ring_size(std::uint64_t window) {
  std::size_t n = 1;
  while (n < std::max(window + kAheadSteps, kMinRingSteps)) n <<= 1U;
  return n;
}

}  // namespace

constexpr auto kLoopTopicNames = util::enum_names<LoopTopic>(
    "plant_state", "sensor_sample", "actuator_command", "controller_telemetry");

const char* to_string(LoopTopic t) noexcept {
  return util::name_of(kLoopTopicNames, t);
}

PeriodFigures period_figures(const TopicTiming& t) {
  PeriodFigures f;
  if (t.periods == 0) return f;
  f.max_us = t.period_max_us;
  f.p50_us = std::min(nearest_rank(t.period_bins, t.periods, 50.0), f.max_us);
  f.p99_us = std::min(nearest_rank(t.period_bins, t.periods, 99.0), f.max_us);
  return f;
}

Recorder::Recorder(const run::RunTiming& timing, sim::RowSink& out)
    : total_steps_(timing.total_steps),
      record_every_(std::max<std::uint64_t>(timing.record_every, 1)),
      controller_every_(std::max<std::uint64_t>(timing.controller_every, 1)),
      run_timing_(timing),
      out_(out),
      window_(std::max<std::uint64_t>(
          kMinWindowSteps, static_cast<std::uint64_t>(std::llround(kWindowS / timing.dt_s)))),
      slots_(ring_size(window_)) {
  for (std::size_t i = 0; i < slots_.size(); ++i) slots_[i].step = i;
  for (TopicTiming& t : timing_) t.period_bins.assign(kPeriodBins, 0U);
}

void Recorder::release_until(std::uint64_t end) noexcept {
  const std::uint64_t held_end = std::min(end, base_ + slots_.size());
  for (std::uint64_t k = base_; k < held_end; ++k) {
    Slot& s = at(k);
    if (k < total_steps_ && recorded(k)) {
      if (s.parts == kPartsAll) {
        out_.take(s.row);
        ++rows_out_;
      } else {
        ++incomplete_out_;
      }
    }
    s.step = k + slots_.size();
    s.parts = 0;
    s.first_ns = 0;
  }
  if (end > held_end) {
    // A jump past every held step: the steps in between never had a part.
    incomplete_out_ += multiples_in(held_end, std::min(end, total_steps_), record_every_);
    for (std::uint64_t k = end; k < end + slots_.size(); ++k) at(k) = Slot{k, 0, 0, {}};
  }
  base_ = std::max(base_, end);
}

void Recorder::finish(std::uint64_t end_step) noexcept {
  release_until(std::min(end_step, total_steps_));
}

Recorder::Slot* Recorder::slot(std::uint64_t k, LoopTopic t) noexcept {
  if (k < base_) {
    ++timing_[index(t)].late;
    return nullptr;
  }
  if (k >= base_ + slots_.size()) release_until(k + 1U - slots_.size());
  return &at(k);
}

void Recorder::release_ready() noexcept {
  const std::int64_t now = steady_ns();
  std::uint64_t end = base_;
  while (end + window_ <= plant_step_ && end < base_ + slots_.size()) {
    const Slot& s = at(end);
    if (s.first_ns != 0 && now - s.first_ns < kReleaseAgeNs) break;
    ++end;
  }
  if (end > base_) release_until(end);
}

bool Recorder::claim(std::uint64_t k, std::uint8_t part, LoopTopic t) noexcept {
  Slot* s = slot(k, t);
  if (s == nullptr) return false;
  if ((s->parts & part) != 0U) return false;
  if (s->parts == 0U) s->first_ns = steady_ns();
  s->parts = static_cast<std::uint8_t>(s->parts | part);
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
  if (tt.last_stamp_ns >= 0 && stamp_ns > tt.last_stamp_ns) {
    const double us = static_cast<double>(stamp_ns - tt.last_stamp_ns) / kNsPerUs;
    const auto bin = static_cast<std::size_t>(
        std::min(us / kPeriodBinUs, static_cast<double>(kPeriodBins - 1U)));
    ++tt.period_bins[bin];
    ++tt.periods;
    tt.period_max_us = std::max(tt.period_max_us, us);
  }
  tt.last_stamp_ns = stamp_ns;
}

bool Recorder::on_plant_state(const msg::PlantState& m) noexcept {
  const std::uint64_t k = m.step();
  if (k > total_steps_) {
    ++timing_[index(LoopTopic::kPlantState)].out_of_range;
    return false;
  }
  const bool fresh = claim(k, kPartPlant, LoopTopic::kPlantState);
  note_arrival(LoopTopic::kPlantState, m.seq(), m.stamp_ns(), fresh);
  if (!fresh) return false;
  if (!plant_seen_ || k > plant_step_) plant_step_ = k;
  plant_seen_ = true;
  sim::Row& r = at(k).row;
  release_ready();
  if (k == total_steps_ || !recorded(k)) return true;
  // The run's own t_k (every role computes it so), not the message's sim_time_s.
  r.t_s = run_timing_.time_s(k);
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
  // Our own output: taken when PlantState(k) is, never late unless that was.
  if (!claim(k, kPartReference, LoopTopic::kPlantState)) return false;
  if (recorded(k)) at(k).row.reference = to_array(reference);
  return true;
}

bool Recorder::on_telemetry(const msg::ControllerTelemetry& m) noexcept {
  const std::uint64_t k = m.step();
  if (k > total_steps_) {
    ++timing_[index(LoopTopic::kControllerTelemetry)].out_of_range;
    return false;
  }
  const bool fresh = claim(k, kPartTelemetry, LoopTopic::kControllerTelemetry);
  note_arrival(LoopTopic::kControllerTelemetry, m.seq(), m.stamp_ns(), fresh);
  if (!fresh || k == total_steps_ || !recorded(k)) return fresh;
  sim::Row& r = at(k).row;
  const auto ch = dds::telemetry_from_msg(m);
  for (std::size_t c = 0; c < 3; ++c) {
    r.ref_shaped[c] = ch[c].ref_shaped;
    r.ref_shaped_rate[c] = ch[c].ref_shaped_rate;
    r.angle_est[c] = ch[c].angle_est;
    r.rate_est[c] = ch[c].rate_est;
    r.disturbance_est[c] = ch[c].disturbance_est;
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
  const bool fresh = claim(k, kPartCommand, LoopTopic::kActuatorCommand);
  note_arrival(LoopTopic::kActuatorCommand, m.seq(), m.stamp_ns(), fresh);
  if (!fresh) return false;
  if (k < total_steps_ && k % controller_every_ == 0 &&
      (m.flags() & dds::kCommandFlagInputRejected) != 0U) {
    ++rejected_inputs_;
  }
  if (k == total_steps_ || !recorded(k)) return true;
  sim::Row& r = at(k).row;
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
  const bool fresh = claim(k, kPartSensor, LoopTopic::kSensorSample);
  note_arrival(LoopTopic::kSensorSample, m.seq(), m.stamp_ns(), fresh);
  if (!fresh) return false;
  if (k < total_steps_) {
    // heli-sim counts the suite's drops over the steps it simulated (0 .. total_steps-1).
    sensor_dropouts_ += std::bitset<8>(m.dropped_mask()).count();
  }
  if (k == total_steps_ || !recorded(k)) return true;
  at(k).row.measured = {m.attitude_rad()[0], m.attitude_rad()[1], m.attitude_rad()[2]};
  return true;
}

std::uint64_t Recorder::incomplete_rows(std::uint64_t end_step) const noexcept {
  std::uint64_t n = incomplete_out_;
  const std::uint64_t end = std::min(end_step, total_steps_);
  const std::uint64_t held_end = std::min(end, base_ + slots_.size());
  for (std::uint64_t k = base_; k < held_end; ++k) {
    if (recorded(k) && slots_[static_cast<std::size_t>(k % slots_.size())].parts != kPartsAll) ++n;
  }
  return n + multiples_in(std::max(held_end, base_), end, record_every_);
}

}  // namespace heli::supervisor
