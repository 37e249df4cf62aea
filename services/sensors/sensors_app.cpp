#include "sensors_app.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "heli/dds/conversions.hpp"
#include "heli/dds/topics.hpp"
#include "heli/runtime/stats.hpp"

namespace heli::services {
namespace {
constexpr double kMinWaitS = 1e-4;  // WaitSet::wait needs a timeout > 0 [s]
}  // namespace

SensorsApp::SensorsApp(dds::Participant& p, dds::WaitSet& ws, const runtime::ServiceOptions& opts,
                       const run::RunInputs& inputs, std::shared_ptr<spdlog::logger> log)
    : ws_(ws),
      opts_(opts),
      log_(std::move(log)),
      heartbeat_(p, dds::ServiceId::kSensors),
      mode_(p, ws, opts.run_id),
      state_reader_(p, dds::kTopicPlantState, opts.loop_qos),
      sample_writer_(p, dds::kTopicSensorSample, opts.loop_qos,
                     dds::deadline_for_rate(inputs.scenario.plant_rate_hz)) {
  ws_.attach(state_reader_);
  mode_.guard_single_writer({{dds::kTopicPlantState, &state_reader_.counters()}});
  const scenario::Scenario& sc = inputs.scenario;
  const run::RunTiming timing = run::make_timing(sc);
  sensors_.configure(inputs, timing);
  const std::size_t cap = runtime::channel_capacity(timing.total_steps);
  hop_ = &probe_.add_channel("plant_to_sensors",
                             "PlantState stamp_ns -> taken by the sensors service [ns]", cap);
  compute_ = &probe_.add_channel("sensor_update", "one SensorStage::sample() [ns]", cap);
  log_->info("sensors: base rate {:.0f} Hz, noise scale {}, seed {}", sc.plant_rate_hz,
             sc.sensor_noise_scale, inputs.sensors.seed);
}

void SensorsApp::on_state(const msg::PlantState& m) noexcept {
  if (!dds::validate(m).ok()) {
    ++counters_.rejected;
    return;
  }
  if (last_state_seq_ != 0 && m.seq() > last_state_seq_ + 1) {
    heartbeat_.counters().seq_gaps += m.seq() - last_state_seq_ - 1;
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
  periods_.tick(sample_msg_.stamp_ns());
  heartbeat_.counters().sim_time_s = m.sim_time_s();
}

bool SensorsApp::lifecycle() noexcept {
  bool changed = false;
  if (!mode_.keep_running(ws_, *log_, "sensors", &changed)) return false;
  runtime::acknowledge_arm(mode_, heartbeat_, state_reader_.matched() >= 1);
  if (changed && mode_.mode() == dds::Mode::kRun && !running_) {
    running_ = true;
    probe_.start_run(dds::steady_now_ns());
    heartbeat_.set_state(dds::ServiceState::kRunning);
    heartbeat_.publish_now(&periods_);
    log_->info("sensors: running; plant state from {} writer(s), samples to {} reader(s)",
               state_reader_.matched(), sample_writer_.matched());
  }
  return true;
}

int SensorsApp::run() {
  heartbeat_.set_state(dds::ServiceState::kReady);
  heartbeat_.publish_now();
  log_->info("sensors: ready on domain {} ({}), waiting for mode=run of run {}", opts_.domain_id,
             opts_.profile, opts_.run_id);
  for (;;) {
    ws_.wait(std::max(kMinWaitS, heartbeat_.seconds_until_due(dds::steady_now_ns())));
    if (!lifecycle()) break;
    ++heartbeat_.counters().loop_count;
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
    heartbeat_.counters().rejected_inputs = counters_.rejected;
    heartbeat_.counters().deadline_missed = sample_writer_.offered_deadline_missed();
    heartbeat_.publish_if_due(dds::steady_now_ns(), &periods_);
  }
  probe_.end_run(dds::steady_now_ns());
  heartbeat_.set_state(dds::ServiceState::kStopping);
  heartbeat_.publish_now(&periods_);
  const runtime::PeriodSummary s = periods_.summary();
  log_->info(
      "sensors: stopping at step {}; samples {}, republished {}, rejected {}, stale {}, before "
      "run {}, seq gaps {}, sensor dropouts {}, period p50 {:.1f} us p99 {:.1f} us max {:.1f} us",
      last_step_, counters_.samples, counters_.republished, counters_.rejected, counters_.stale,
      counters_.before_run, heartbeat_.counters().seq_gaps, sensors_.dropped_count(), s.p50_us,
      s.p99_us, s.max_us);
  probe_.set_counter("samples", counters_.samples);
  probe_.set_counter("republished", counters_.republished);
  probe_.set_counter("rejected_states", counters_.rejected);
  probe_.set_counter("stale_states", counters_.stale);
  probe_.set_counter("state_seq_gaps", heartbeat_.counters().seq_gaps);
  probe_.set_counter("sample_offered_deadline_missed", sample_writer_.offered_deadline_missed());
  return mode_.exit_code(runtime::write_stats(probe_, opts_, *log_));
}

}  // namespace heli::services
