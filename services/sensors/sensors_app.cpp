#include "sensors_app.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "heli/dds/conversions.hpp"
#include "heli/dds/topics.hpp"
#include "heli/runtime/stats.hpp"

namespace heli::services {
SensorsApp::SensorsApp(dds::Participant& p, dds::WaitSet& ws, const runtime::ServiceOptions& opts,
                       const run::RunInputs& inputs, std::shared_ptr<spdlog::logger> log)
    : loop_(p, ws, opts, dds::ServiceId::kSensors, "sensors", std::move(log)),
      state_reader_(p, dds::kTopicPlantState, opts.loop_qos),
      sample_writer_(p, dds::kTopicSensorSample, opts.loop_qos,
                     dds::deadline_for_rate(inputs.scenario.plant_rate_hz)) {
  ws.attach(state_reader_);
  loop_.mode().guard_single_writer({{dds::kTopicPlantState, &state_reader_.counters()}});
  const scenario::Scenario& sc = inputs.scenario;
  const run::RunTiming timing = run::make_timing(sc);
  sensors_.configure(inputs, timing);
  const std::size_t cap = runtime::channel_capacity(timing.total_steps);
  hop_ = &probe_.add_channel("plant_to_sensors",
                             "PlantState stamp_ns -> taken by the sensors service [ns]", cap);
  compute_ = &probe_.add_channel("sensor_update", "one SensorStage::sample() [ns]", cap);
  loop_.log().info("sensors: base rate {:.0f} Hz, noise scale {}, seed {}", sc.plant_rate_hz,
                   sc.sensor_noise_scale, inputs.sensors.seed);
}

void SensorsApp::on_state(const msg::PlantState& m) noexcept {
  if (!dds::validate(m).ok()) {
    ++counters_.rejected;
    return;
  }
  if (last_state_seq_ != 0 && m.seq() > last_state_seq_ + 1) {
    loop_.counters().seq_gaps += m.seq() - last_state_seq_ - 1;
  }
  last_state_seq_ = m.seq();
  const std::uint64_t k = m.step();
  if (have_sample_ && k == last_step_) {
    // The plant sent step k again: answer with the same sample (the RNG must not advance twice).
    dds::stamp(sample_msg_, ++seq_);
    sample_writer_.write(sample_msg_);
    ++counters_.republished;
    return;
  }
  if (have_sample_ && k < last_step_) {
    ++counters_.stale;
    return;
  }
  const std::int64_t t0 = dds::steady_now_ns();
  const sensors::SensorSample s = sensors_.sample(dds::truth_from_msg(m));
  const std::int64_t t1 = dds::steady_now_ns();
  compute_->record(t1, t1 - t0);
  dds::to_msg(s, sample_msg_);
  sample_msg_.step(k);
  dds::stamp(sample_msg_, ++seq_);
  sample_writer_.write(sample_msg_);
  last_step_ = k;
  have_sample_ = true;
  ++counters_.samples;
  loop_.periods().tick(sample_msg_.stamp_ns());
  loop_.counters().sim_time_s = m.sim_time_s();
}

bool SensorsApp::lifecycle() noexcept {
  bool changed = false;
  if (!loop_.keep_running(state_reader_.matched() >= 1, &changed)) return false;
  if (changed && loop_.run_commanded() && !running_) {
    running_ = true;
    probe_.start_run(dds::steady_now_ns());
    loop_.set_state(dds::ServiceState::kRunning);
    loop_.log().info("sensors: running; plant state from {} writer(s), samples to {} reader(s)",
                     state_reader_.matched(), sample_writer_.matched());
  }
  return true;
}

int SensorsApp::run() {
  loop_.announce_ready();
  for (;;) {
    loop_.wait();
    if (!lifecycle()) break;
    ++loop_.counters().loop_count;
    if (running_) probe_.iteration();
    while (state_reader_.take_next(state_msg_)) {
      if (running_) {
        const std::int64_t now_ns = dds::steady_now_ns();
        hop_->record(now_ns, now_ns - state_msg_.stamp_ns());
        on_state(state_msg_);
      } else {
        ++counters_.before_run;  // nothing is sampled before the run (the plant re-sends)
      }
    }
    loop_.heartbeat(counters_.rejected, sample_writer_.offered_deadline_missed());
  }
  probe_.end_run(dds::steady_now_ns());
  const runtime::PeriodSummary s = loop_.stopping();
  loop_.log().info(
      "sensors: stopping at step {}; samples {}, republished {}, rejected {}, stale {}, before "
      "run {}, seq gaps {}, sensor dropouts {}, period p50 {:.1f} us p99 {:.1f} us max {:.1f} us",
      last_step_, counters_.samples, counters_.republished, counters_.rejected, counters_.stale,
      counters_.before_run, loop_.counters().seq_gaps, sensors_.dropped_count(), s.p50_us, s.p99_us,
      s.max_us);
  probe_.set_counter("samples", counters_.samples);
  probe_.set_counter("republished", counters_.republished);
  probe_.set_counter("rejected_states", counters_.rejected);
  probe_.set_counter("stale_states", counters_.stale);
  probe_.set_counter("state_seq_gaps", loop_.counters().seq_gaps);
  probe_.set_counter("sample_offered_deadline_missed", sample_writer_.offered_deadline_missed());
  return loop_.exit_code(runtime::write_stats(probe_, loop_.options(), loop_.log()));
}

}  // namespace heli::services
