#include "heli/study/study.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "heli/config/run_yaml.hpp"
#include "heli/math/random.hpp"

namespace heli::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMsToS = 1e-3;
// Random streams of one run, derived from its seed (math::derive_seed): the sensor suite
// and the scenario's Dryden turbulence take their own, the mismatch draw a third.
constexpr std::uint64_t kStreamSensors = 1;
constexpr std::uint64_t kStreamTurbulence = 2;
constexpr std::uint64_t kStreamMismatch = 3;

// Roll, pitch, yaw are moved by lat, lon, pedal: their index in sim::Row::command
// [collective, lon, lat, pedal] and in the controller's [pedal, lon, lat].
constexpr std::array<std::size_t, 3> kRowCommandIndex{2, 1, 3};
constexpr std::array<int, 3> kInputIndex{2, 1, 0};

double first_or_nan(const std::vector<sim::DisturbanceResult>& d,
                    double sim::DisturbanceResult::*f) {
  return d.empty() ? kNaN : d.front().*f;
}

double uniform(math::Rng& rng, double half_width) {
  return 1.0 + half_width * (2.0 * rng.uniform() - 1.0);
}

}  // namespace

const std::array<const char*, kMetricCount> kMetricNames{
    "rms_error_deg",   "max_error_deg",          "overshoot_pct",     "rise_time_s",
    "settling_time_s", "steady_state_error_deg", "eso_rms_error_deg", "dist_peak_deg",
    "dist_recovery_s", "dist_iae_deg_s",         "effort_rms_deg",    "saturation_time_s",
    "final_error_deg"};
const std::array<const char*, kMetricCount> kMetricUnits{
    "deg", "deg", "%", "s", "s", "deg", "deg", "deg", "s", "deg·s", "deg", "s", "deg"};

const char* to_string(Change c) noexcept {
  return util::name_of(kChangeNames, c);
}

Stats stats_of(const std::vector<double>& values) {
  Stats s;
  double sum = 0.0;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -std::numeric_limits<double>::infinity();
  for (double v : values) {
    if (!std::isfinite(v)) {
      ++s.n_nan;
      continue;
    }
    ++s.n;
    sum += v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  if (s.n == 0) {
    s.mean = s.std = s.min = s.max = kNaN;
    return s;
  }
  s.mean = sum / s.n;
  if (s.n > 1) {
    double sq = 0.0;
    for (double v : values) {
      if (std::isfinite(v)) sq += (v - s.mean) * (v - s.mean);
    }
    s.std = std::sqrt(sq / (s.n - 1));
  }
  return s;
}

std::vector<RunSpec> expand(const StudyPlan& plan) {
  std::vector<RunSpec> specs;
  for (std::size_t c = 0; c < plan.controllers.size(); ++c) {
    for (std::size_t k = 0; k < plan.cells.size(); ++k) {
      if (!plan.cells[k].flown_by.at(c)) continue;
      for (int r = 0; r < plan.cells[k].runs; ++r) {
        // The same seeds for every controller: each meets the same noise and the same draws.
        specs.push_back({c, k, r, math::derive_seed(plan.seed, static_cast<std::uint64_t>(r))});
      }
    }
  }
  return specs;
}

run::RunInputs prepare(const StudyPlan& plan, std::size_t controller, std::size_t cell) {
  const Cell& c = plan.cells.at(cell);
  run::RunInputs in =
      config::load_run_inputs(c.scenario_file, plan.controllers.at(controller).preset_file);
  scenario::Scenario& sc = in.scenario;
  sc.name = c.name;
  switch (c.change) {
    case Change::kNone:
    case Change::kRandomMismatch:
      break;
    case Change::kNoiseScale:
      sc.sensor_noise_scale *= c.value;
      break;
    case Change::kOracleFeedforward:
      in.oracle_torque_feedforward = c.value;
      break;
    case Change::kSensorDelayMs:
      in.sensors.gyro.delay_s += c.value * kMsToS;
      in.sensors.attitude.delay_s += c.value * kMsToS;
      break;
    case Change::kInertiaScale:
      in.plant.inertia_kgm2 *= c.value;
      break;
    case Change::kMassScale:
      in.plant.mass_kg *= c.value;
      break;
    case Change::kCyclicTravel:
      for (model::HelicopterParams* p : {&in.plant, &in.nominal}) {
        for (model::ChannelLimits* l : {&p->limits.lon_cyclic, &p->limits.lat_cyclic}) {
          // About the middle of the travel, where the hover trim is.
          const double mid = 0.5 * (l->min_rad + l->max_rad);
          const double half = 0.5 * (l->max_rad - l->min_rad) * c.value;
          l->min_rad = mid - half;
          l->max_rad = mid + half;
        }
      }
      break;
  }
  return in;
}

bool is_random(const run::RunInputs& in, const Cell& cell) {
  if (cell.change == Change::kRandomMismatch) return true;
  for (const auto& d : in.scenario.disturbances) {
    if (d.kind == scenario::DisturbanceKind::kDryden) return true;
  }
  for (const sensors::ChannelConfig* ch :
       {&in.sensors.gyro, &in.sensors.accel, &in.sensors.attitude}) {
    // Dropouts are drawn whatever the noise scale (scale_noise leaves them alone).
    if (ch->enabled && ch->dropout_probability > 0.0) return true;
  }
  if (in.scenario.sensor_noise_scale == 0.0) return false;
  for (const sensors::ChannelConfig* ch :
       {&in.sensors.gyro, &in.sensors.accel, &in.sensors.attitude}) {
    const sensors::AxisNoise& n = ch->noise;
    if (ch->enabled &&
        (n.white_noise_std > 0.0 || n.bias_initial_std > 0.0 || n.bias_random_walk_std > 0.0)) {
      return true;
    }
  }
  return false;
}

std::vector<std::vector<run::RunInputs>> prepare_all(StudyPlan& plan) {
  std::vector<std::vector<run::RunInputs>> prepared(plan.controllers.size(),
                                                    std::vector<run::RunInputs>(plan.cells.size()));
  for (std::size_t k = 0; k < plan.cells.size(); ++k) {
    Cell& cell = plan.cells[k];
    bool random = false;
    for (std::size_t c = 0; c < plan.controllers.size(); ++c) {
      if (!cell.flown_by.at(c)) continue;
      prepared[c][k] = prepare(plan, c, k);
      random = random || is_random(prepared[c][k], cell);
      // Configure once here, so a cell whose change makes the run impossible (no hover trim
      // within the travel, say) is refused before the study starts, naming the cell.
      try {
        sim::ClosedLoop dry;
        dry.configure(prepared[c][k]);
      } catch (const std::exception& e) {
        throw std::invalid_argument(plan.source_file + ": cell '" + cell.name + "' (" +
                                    to_string(cell.change) + " = " + std::to_string(cell.value) +
                                    ") with controller '" + plan.controllers[c].label +
                                    "': " + e.what());
      }
    }
    cell.runs = random ? plan.runs_per_cell : 1;
  }
  return prepared;
}

run::RunInputs inputs_for_run(const run::RunInputs& prepared, const Cell& cell,
                              std::uint64_t seed) {
  run::RunInputs in = prepared;
  in.sensors.seed = math::derive_seed(seed, kStreamSensors);
  std::uint64_t stream = 0;
  for (auto& d : in.scenario.disturbances) {
    if (d.kind == scenario::DisturbanceKind::kDryden) {
      d.seed = math::derive_seed(math::derive_seed(seed, kStreamTurbulence), stream++);
    }
  }
  if (cell.change == Change::kRandomMismatch) {
    math::Rng rng(math::derive_seed(seed, kStreamMismatch));
    for (int i = 0; i < 3; ++i) in.plant.inertia_kgm2[i] *= uniform(rng, cell.value);
    in.plant.mass_kg *= uniform(rng, cell.value * kMassToInertiaSpread);
  }
  return in;
}

void add_effort(const sim::ClosedLoop& loop, RunRecord& record) {
  const auto& rows = loop.rows();
  const control::InputLimits lim = run::input_limits(loop.inputs().nominal);
  const math::Vec3 trim = loop.nominal_model().trim_input_rad;
  const double dt = rows.size() > 1 ? rows[1].t_s - rows[0].t_s : 0.0;
  for (std::size_t c = 0; c < 3; ++c) {
    const int in = kInputIndex[c];
    double sq = 0.0;
    double at_limit_s = 0.0;
    for (const sim::Row& r : rows) {
      const double u = r.command[kRowCommandIndex[c]];
      sq += (u - trim(in)) * (u - trim(in));
      if (u <= lim.min_rad(in) || u >= lim.max_rad(in)) at_limit_s += dt;
    }
    record.channels[c][kEffortRmsDeg] =
        rows.empty() ? kNaN : math::rad_to_deg(std::sqrt(sq / static_cast<double>(rows.size())));
    record.channels[c][kSaturationTimeS] = rows.empty() ? kNaN : at_limit_s;
  }
}

void add_final_error(const std::vector<sim::Row>& rows, RunRecord& record) {
  if (rows.empty()) return;
  const double t0 = rows.back().t_s - kFinalWindowS;
  for (std::size_t c = 0; c < 3; ++c) {
    double sum = 0.0;
    std::size_t n = 0;
    for (auto it = rows.rbegin(); it != rows.rend() && it->t_s >= t0; ++it) {
      // Yaw wraps at +-pi: its error is the short way round.
      sum += std::fabs(math::wrap_pi(it->angle[c] - it->reference[c]));
      ++n;
    }
    record.channels[c][kFinalErrorDeg] = math::rad_to_deg(sum / static_cast<double>(n));
  }
}

RunRecord run_one(const run::RunInputs& inputs, const RunSpec& spec,
                  std::vector<sim::Row>* rows_out) {
  sim::ClosedLoop loop;
  loop.configure(inputs);
  while (loop.step()) {
  }
  const sim::RunSummary s = sim::summarise(loop, 0.0);
  RunRecord r;
  r.spec = spec;
  r.completed = loop.status() == sim::RunStatus::kCompleted;
  r.divergence_reason = loop.divergence_reason();
  for (std::size_t c = 0; c < scenario::kChannelCount; ++c) {
    const sim::ChannelSummary& ch = s.channels[c];
    ChannelMetrics& m = r.channels[c];
    m.fill(kNaN);
    // A diverged run has no tracking figures worth averaging: they stay NaN and the run is
    // counted as diverged instead.
    if (r.completed) {
      m[kRmsErrorDeg] = ch.rms_error_deg;
      m[kMaxErrorDeg] = ch.max_error_deg;
      if (ch.has_step) {
        m[kOvershootPct] = ch.first_step.overshoot_pct;
        m[kRiseTimeS] = ch.first_step.rise_time_s;
        m[kSettlingTimeS] = ch.first_step.settling_time_s;
        m[kSteadyErrorDeg] = ch.first_step.steady_state_error_deg;
      }
      m[kEsoRmsErrorDeg] = ch.eso_rms_error_deg;
      m[kDistPeakDeg] = first_or_nan(ch.disturbances, &sim::DisturbanceResult::peak_deviation_deg);
      m[kDistRecoveryS] = first_or_nan(ch.disturbances, &sim::DisturbanceResult::recovery_time_s);
      m[kDistIaeDegS] = first_or_nan(ch.disturbances, &sim::DisturbanceResult::iae_deg_s);
    }
  }
  if (r.completed) {
    add_effort(loop, r);
    add_final_error(loop.rows(), r);
  }
  if (rows_out != nullptr) *rows_out = loop.rows();
  return r;
}

std::vector<bool> example_cells(const StudyPlan& plan) {
  std::vector<bool> keep(plan.cells.size(), false);
  for (std::size_t k = 0; k < plan.cells.size(); ++k) {
    keep[k] = plan.cells[k].name == plan.targets.tracking_cell ||
              plan.cells[k].name == plan.targets.disturbance_cell;
  }
  return keep;
}

std::vector<RunRecord> run_all(const StudyPlan& plan,
                               const std::vector<std::vector<run::RunInputs>>& prepared,
                               const std::vector<RunSpec>& specs, unsigned jobs,
                               std::vector<std::vector<std::vector<sim::Row>>>& examples,
                               const RunDone& on_done, const RunControl& control) {
  if (!control.skip.empty() && control.skip.size() != specs.size()) {
    throw std::invalid_argument("run_all: skip has " + std::to_string(control.skip.size()) +
                                " entries for " + std::to_string(specs.size()) + " runs");
  }
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (control.skip.empty() || !control.skip[i]) todo.push_back(i);
  }
  std::vector<RunRecord> records(specs.size());
  std::vector<bool> flown(specs.size(), false);
  examples.assign(plan.controllers.size(), std::vector<std::vector<sim::Row>>(plan.cells.size()));
  const std::vector<bool> keep_cell = example_cells(plan);
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex mutex;
  std::string first_error;
  auto worker = [&]() {
    for (;;) {
      if (control.stop != nullptr && control.stop->load()) return;
      const std::size_t n = next.fetch_add(1);
      if (n >= todo.size()) return;
      const std::size_t i = todo[n];
      const RunSpec& s = specs[i];
      try {
        const run::RunInputs in =
            inputs_for_run(prepared[s.controller][s.cell], plan.cells[s.cell], s.seed);
        std::vector<sim::Row>* keep =
            s.run == 0 && keep_cell[s.cell] ? &examples[s.controller][s.cell] : nullptr;
        records[i] = run_one(in, s, keep);
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (first_error.empty()) {
          first_error = plan.controllers[s.controller].label + " x " + plan.cells[s.cell].name +
                        " run " + std::to_string(s.run) + ": " + e.what();
        }
        next.store(todo.size());
        return;
      }
      const std::lock_guard<std::mutex> lock(mutex);
      flown[i] = true;
      ++done;
      if (on_done) on_done(records[i], done, todo.size());
    }
  };
  std::vector<std::thread> threads;
  const unsigned n = std::max(1u, jobs);
  for (unsigned t = 0; t < n; ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (!first_error.empty()) throw std::runtime_error(first_error);
  std::vector<RunRecord> out;
  out.reserve(done);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (flown[i]) out.push_back(std::move(records[i]));
  }
  return out;
}

}  // namespace heli::study
