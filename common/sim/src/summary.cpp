#include "heli/sim/summary.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>

#include "heli/metrics/metrics.hpp"

namespace heli::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSettlingBand = 0.02;  // the 2 % settling band
constexpr double kSteadyWindowS = 0.5;

// Just before a reference is sampled at a jump: its value before the jump [s].
constexpr double kBeforeS = 1e-9;
// A reference change across kBeforeS smaller than this is no jump [rad]: a ramp or sine of any
// slope below 1000 rad/s moves less.
constexpr double kMinJumpRad = 1e-6;

// End of the window that starts at t0: just before the earliest time strictly after t0 in any
// of `events`, so the sample at the event itself belongs to the next window; `half_dt` is half
// the recording interval [s].
double window_end(double t0, std::initializer_list<const std::vector<double>*> events, double t_end,
                  double half_dt) {
  double next = t_end + half_dt;
  for (const std::vector<double>* times : events) {
    for (double t : *times) {
      if (t > t0 + kBeforeS) next = std::min(next, t);
    }
  }
  return next - half_dt;
}

// The times at which a reference jumps (steps, doublet edges), not where it only bends.
std::vector<double> jump_times(const scenario::ChannelReference& ref) {
  std::vector<double> out;
  for (double t : ref.change_times()) {
    if (std::fabs(ref.value(t) - ref.value(t - kBeforeS)) > kMinJumpRad) out.push_back(t);
  }
  return out;
}

// The worst value over `events` (largest; NaN, where a figure does not exist, is worse than
// any) with the start time and the name of its event.
template <typename Event, typename Value, typename Start, typename Name>
MetricValue worst_of(const std::vector<Event>& events, Value value, Start start, Name name) {
  MetricValue w;
  for (const Event& e : events) {
    const double v = value(e);
    if (std::isnan(v)) return {kNaN, start(e), name(e)};
    if (std::isnan(w.value) || v > w.value) w = {v, start(e), name(e)};
  }
  return w;
}

}  // namespace

MetricValue channel_metric(const ChannelSummary& c, const std::string& metric) {
  const auto whole_run = [](double v) { return MetricValue{v, kNaN, ""}; };
  if (metric == "rms_error_deg") return whole_run(c.rms_error_deg);
  if (metric == "max_error_deg") return whole_run(c.max_error_deg);
  if (metric == "eso_rms_error_deg") return whole_run(c.eso_rms_error_deg);
  const auto step_start = [](const StepResult& s) { return s.t_step_s; };
  const auto step_name = [](const StepResult&) { return std::string("step"); };
  const auto step_worst = [&](double StepResult::*field) {
    return worst_of(
        c.steps, [field](const StepResult& s) { return s.*field; }, step_start, step_name);
  };
  if (metric == "overshoot_pct") return step_worst(&StepResult::overshoot_pct);
  if (metric == "rise_time_s") return step_worst(&StepResult::rise_time_s);
  if (metric == "settling_time_s") return step_worst(&StepResult::settling_time_s);
  if (metric == "steady_state_error_deg") return step_worst(&StepResult::steady_state_error_deg);
  const auto dist_start = [](const DisturbanceResult& d) { return d.t_start_s; };
  const auto dist_name = [](const DisturbanceResult&) { return std::string("disturbance"); };
  if (metric == "disturbance_peak_deg") {
    return worst_of(
        c.disturbances, [](const DisturbanceResult& d) { return d.peak_deviation_deg; }, dist_start,
        dist_name);
  }
  if (metric == "disturbance_recovery_s") {
    return worst_of(
        c.disturbances,
        [](const DisturbanceResult& d) {
          return d.recovered ? d.recovery_time_s : std::numeric_limits<double>::infinity();
        },
        dist_start, dist_name);
  }
  if (metric == "coupling_pct") {
    return worst_of(
        c.couplings, [](const CouplingResult& k) { return k.coupling_pct; },
        [](const CouplingResult& k) { return k.t_s; },
        [](const CouplingResult& k) {
          return "coupling from " + std::string(scenario::kChannelNames[k.from]);
        });
  }
  return {};
}

namespace {
RunOutcome outcome_of(const ClosedLoop& loop, double wall_time_s) {
  RunOutcome o;
  o.status = loop.status();
  o.divergence_reason = loop.divergence_reason();
  o.divergence_time_s = loop.divergence_time_s();
  o.steps = loop.steps_done();
  o.rejected_controller_inputs = loop.rejected_controller_inputs();
  o.sensor_dropouts = loop.sensor_dropouts();
  o.wall_time_s = wall_time_s;
  return o;
}
}  // namespace

RunSummary summarise(const ClosedLoop& loop, double wall_time_s) {
  return summarise(loop.inputs().scenario, loop.inputs().controller.preset_name(), loop.rows(),
                   outcome_of(loop, wall_time_s));
}

RunSummary summarise(const ClosedLoop& loop, const SeriesView& series, double wall_time_s) {
  return summarise(loop.inputs().scenario, loop.inputs().controller.preset_name(), series,
                   outcome_of(loop, wall_time_s));
}

MetricSample metric_sample(const Row& r) noexcept {
  MetricSample m;
  m.t_s = r.t_s;
  for (std::size_t c = 0; c < 3; ++c) {
    m.err[c] = math::wrap_pi(r.angle[c] - r.reference[c]);
    m.eso_err[c] = math::wrap_pi(r.angle_est[c] - r.angle[c]);
    m.td_err[c] = math::wrap_pi(r.angle[c] - r.ref_shaped[c]);
  }
  return m;
}

RunSummary summarise(const scenario::Scenario& sc, const std::string& preset,
                     const std::vector<Row>& rows, const RunOutcome& outcome) {
  SeriesView v;
  v.count = rows.size();
  if (!rows.empty()) {
    v.t_first_s = rows.front().t_s;
    v.t_second_s = rows.size() > 1 ? rows[1].t_s : rows.front().t_s;
    v.t_last_s = rows.back().t_s;
  }
  v.replay = [&rows](const std::function<void(const MetricSample&)>& f) {
    for (const Row& r : rows) f(metric_sample(r));
  };
  return summarise(sc, preset, v, outcome);
}

namespace {

// Sum of squares and largest |value| of one series, as metrics::rms and metrics::max_abs
// compute them (same order of operations, so the same bits).
struct RmsMax {
  double sum_sq{0.0};
  double max_abs{0.0};
  bool nan{false};
  void add(double v) noexcept {
    sum_sq += v * v;
    if (std::isnan(v)) nan = true;
    if (!nan) max_abs = std::max(max_abs, std::fabs(v));
  }
  double rms(std::size_t n) const noexcept {
    return n == 0 ? kNaN : std::sqrt(sum_sq / static_cast<double>(n));
  }
  double max(std::size_t n) const noexcept { return n == 0 || nan ? kNaN : max_abs; }
};

// The metrics of one channel, fed one sample at a time.
struct ChannelAccumulators {
  RmsMax err, td_err, eso_err;
  struct Step {
    const scenario::ChannelReference* ref;
    double t_step_s, y0, y1;
    metrics::StepAccumulator acc;
  };
  struct Disturbance {
    double t_start_s, torque_nm;
    metrics::DisturbanceAccumulator acc;
    metrics::IaeAccumulator iae;  // of the error's change from its last value before the onset
    bool have_base{false};
    double base{0.0};
    void add(double t, double err) noexcept {
      acc.add(t, err);
      if (t < t_start_s - kBeforeS || !have_base) {
        have_base = true;
        base = err;
      }
      iae.add(t, err - base);
    }
  };
  struct Coupling {
    double t_s, amplitude_rad;
    std::size_t from;
    double t_end_s;
    bool have_base{false};
    double base{0.0}, max_dev{0.0};
    // The error at the jump's first sample is the base: what the channel was doing already.
    void add(double t, double err) noexcept {
      if (t < t_s - kBeforeS || t > t_end_s) return;
      if (!have_base) {
        have_base = true;
        base = err;
      }
      max_dev = std::max(max_dev, std::fabs(err - base));
    }
  };
  std::vector<Step> steps;
  std::vector<Disturbance> disturbances;
  std::vector<Coupling> couplings;
};

}  // namespace

RunSummary summarise(const scenario::Scenario& sc, const std::string& preset,
                     const SeriesView& series, const RunOutcome& outcome) {
  RunSummary out;
  out.scenario = sc.name;
  out.preset = preset;
  out.status = to_string(outcome.status);
  out.divergence_reason = outcome.divergence_reason;
  out.divergence_time_s = outcome.divergence_time_s;
  out.steps = outcome.steps;
  out.plant_rate_hz = sc.plant_rate_hz;
  out.controller_rate_hz = sc.controller_rate_hz;
  out.sim_time_s = static_cast<double>(out.steps) / sc.plant_rate_hz;
  out.wall_time_s = outcome.wall_time_s;
  out.rejected_controller_inputs = outcome.rejected_controller_inputs;
  out.sensor_dropouts = outcome.sensor_dropouts;

  const double t_end = series.count == 0 ? 0.0 : series.t_last_s;
  const double half_dt = series.count > 1 ? 0.5 * (series.t_second_s - series.t_first_s) : 0.0;
  std::array<ChannelAccumulators, scenario::kChannelCount> acc;
  if (series.count > 0) {
    std::array<std::vector<double>, scenario::kChannelCount> jumps;
    for (std::size_t c = 0; c < scenario::kChannelCount; ++c)
      jumps[c] = jump_times(sc.references[c]);
    std::vector<double> dist_starts;
    for (const auto& d : sc.disturbances) dist_starts.push_back(d.t_start_s);
    for (std::size_t c = 0; c < scenario::kChannelCount; ++c) {
      const scenario::ChannelReference& ref = sc.references[c];
      const std::vector<double> changes = ref.change_times();
      // Other channels' jumps end this channel's windows: what follows is their coupling.
      std::vector<double> other_jumps;
      for (std::size_t o = 0; o < scenario::kChannelCount; ++o) {
        if (o != c) other_jumps.insert(other_jumps.end(), jumps[o].begin(), jumps[o].end());
      }
      const auto end_of = [&](double t0) {
        return window_end(t0, {&changes, &dist_starts, &other_jumps}, t_end, half_dt);
      };
      for (const auto& seg : ref.segments) {
        if (seg.type != scenario::SignalType::kStep || seg.t_start_s >= t_end) continue;
        const double y0 = ref.value(seg.t_start_s - kBeforeS);
        const double y1 = ref.value(seg.t_start_s);
        acc[c].steps.push_back(
            {&ref, seg.t_start_s, y0, y1,
             metrics::StepAccumulator(seg.t_start_s, y0, y1, end_of(seg.t_start_s), kSettlingBand,
                                      kSteadyWindowS)});
      }
      for (const auto& d : sc.disturbances) {
        if (d.kind != scenario::DisturbanceKind::kTorque) continue;
        const double torque = d.vector[static_cast<Eigen::Index>(c)];
        if (torque == 0.0 || d.t_start_s >= t_end) continue;
        const double t1 = end_of(d.t_start_s);
        acc[c].disturbances.push_back(
            {d.t_start_s, torque,
             metrics::DisturbanceAccumulator(d.t_start_s, t1, sc.recovery_tolerance_rad),
             metrics::IaeAccumulator(d.t_start_s, t1)});
      }
      for (std::size_t o = 0; o < scenario::kChannelCount; ++o) {
        if (o == c) continue;
        const scenario::ChannelReference& other = sc.references[o];
        for (double tj : jumps[o]) {
          // A jump together with a change of this channel's own reference is no coupling: the
          // two responses cannot be told apart, and this channel's steps are judged there.
          const bool own_change = std::any_of(changes.begin(), changes.end(), [tj](double t) {
            return std::fabs(t - tj) <= kBeforeS;
          });
          if (tj >= t_end || own_change) continue;
          acc[c].couplings.push_back(
              {tj, other.value(tj) - other.value(tj - kBeforeS), o, end_of(tj), false, 0.0, 0.0});
        }
      }
    }
    series.replay([&acc](const MetricSample& m) {
      for (std::size_t c = 0; c < scenario::kChannelCount; ++c) {
        ChannelAccumulators& a = acc[c];
        a.err.add(m.err[c]);
        a.td_err.add(m.td_err[c]);
        a.eso_err.add(m.eso_err[c]);
        // The angle relative to trim, on the reference's branch: scenario value + error.
        for (auto& st : a.steps) st.acc.add(m.t_s, st.ref->value(m.t_s) + m.err[c]);
        for (auto& d : a.disturbances) d.add(m.t_s, m.err[c]);
        for (auto& k : a.couplings) k.add(m.t_s, m.err[c]);
      }
    });
  }
  for (std::size_t c = 0; c < scenario::kChannelCount; ++c) {
    ChannelSummary& cs = out.channels[c];
    if (series.count == 0) break;
    const ChannelAccumulators& a = acc[c];
    cs.rms_error_deg = math::rad_to_deg(a.err.rms(series.count));
    cs.max_error_deg = math::rad_to_deg(a.err.max(series.count));
    cs.td_rms_error_deg = math::rad_to_deg(a.td_err.rms(series.count));
    cs.eso_rms_error_deg = math::rad_to_deg(a.eso_err.rms(series.count));
    for (const auto& st : a.steps) {
      const metrics::StepMetrics m = st.acc.result();
      StepResult r;
      r.t_step_s = st.t_step_s;
      r.amplitude_deg = math::rad_to_deg(st.y1 - st.y0);
      r.overshoot_pct = m.overshoot_pct;
      r.rise_time_s = m.rise_time_s;
      r.settling_time_s = m.settling_time_s;
      r.steady_state_error_deg = math::rad_to_deg(m.steady_state_error);
      r.settled = m.settled;
      cs.steps.push_back(r);
    }
    if (!cs.steps.empty()) {
      cs.has_step = true;
      cs.first_step = cs.steps.front();
    }
    for (const auto& d : a.disturbances) {
      const metrics::DisturbanceMetrics m = d.acc.result();
      DisturbanceResult r;
      r.t_start_s = d.t_start_s;
      r.torque_nm = d.torque_nm;
      r.peak_deviation_deg = math::rad_to_deg(m.peak_deviation);
      r.recovery_time_s = m.recovery_time_s;
      r.recovered = m.recovered;
      r.iae_deg_s = math::rad_to_deg(d.iae.result());
      cs.disturbances.push_back(r);
    }
    for (const auto& k : a.couplings) {
      CouplingResult r;
      r.t_s = k.t_s;
      r.from = k.from;
      r.amplitude_deg = math::rad_to_deg(k.amplitude_rad);
      r.deviation_deg = k.have_base ? math::rad_to_deg(k.max_dev) : kNaN;
      r.coupling_pct = k.have_base ? 100.0 * k.max_dev / std::fabs(k.amplitude_rad) : kNaN;
      cs.couplings.push_back(r);
    }
  }

  out.pass = outcome.status == RunStatus::kCompleted;
  for (const auto& pc : sc.criteria) {
    const auto idx = static_cast<std::size_t>(
        std::find(scenario::kChannelNames.begin(), scenario::kChannelNames.end(), pc.channel) -
        scenario::kChannelNames.begin());
    CriterionResult cr;
    cr.criterion = pc;
    if (idx < scenario::kChannelCount) cr.value = channel_metric(out.channels[idx], pc.metric);
    // NaN (metric not applicable, e.g. never settled) fails: a criterion must be measurable.
    cr.pass = std::isfinite(cr.value.value) && cr.value.value <= pc.max;
    out.pass = out.pass && cr.pass;
    out.criteria.push_back(cr);
  }
  return out;
}

}  // namespace heli::sim
