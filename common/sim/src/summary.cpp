#include "heli/sim/summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "heli/metrics/metrics.hpp"

namespace heli::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSettlingBand = 0.02;  // the 2 % settling band
constexpr double kSteadyWindowS = 0.5;

// End of the window that starts at t0: just before the earliest event strictly after t0 (a
// reference change of this channel or any disturbance start), so the sample at the event
// itself belongs to the next window; `half_dt` is half the recording interval [s].
double next_event(double t0, const std::vector<double>& changes,
                  const std::vector<scenario::DisturbanceSpec>& dist, double t_end,
                  double half_dt) {
  double next = t_end + half_dt;
  for (double tc : changes) {
    if (tc > t0 + 1e-9) next = std::min(next, tc);
  }
  for (const auto& d : dist) {
    if (d.t_start_s > t0 + 1e-9) next = std::min(next, d.t_start_s);
  }
  return next - half_dt;
}

}  // namespace

double channel_metric(const ChannelSummary& c, const std::string& metric) {
  if (metric == "rms_error_deg") return c.rms_error_deg;
  if (metric == "max_error_deg") return c.max_error_deg;
  if (metric == "eso_rms_error_deg") return c.eso_rms_error_deg;
  if (metric == "overshoot_pct") return c.has_step ? c.first_step.overshoot_pct : kNaN;
  if (metric == "rise_time_s") return c.has_step ? c.first_step.rise_time_s : kNaN;
  if (metric == "settling_time_s") return c.has_step ? c.first_step.settling_time_s : kNaN;
  if (metric == "steady_state_error_deg") {
    return c.has_step ? c.first_step.steady_state_error_deg : kNaN;
  }
  if (metric == "disturbance_peak_deg" || metric == "disturbance_recovery_s") {
    if (c.disturbances.empty()) return kNaN;
    double worst = 0.0;
    for (const auto& d : c.disturbances) {
      const double v =
          metric == "disturbance_peak_deg"
              ? d.peak_deviation_deg
              : (d.recovered ? d.recovery_time_s : std::numeric_limits<double>::infinity());
      if (std::isnan(v)) return kNaN;  // an unmeasured disturbance makes the worst unknown
      worst = std::max(worst, v);
    }
    return worst;
  }
  return kNaN;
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
    metrics::IaeAccumulator iae;
  };
  std::vector<Step> steps;
  std::vector<Disturbance> disturbances;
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
    for (std::size_t c = 0; c < scenario::kChannelCount; ++c) {
      const scenario::ChannelReference& ref = sc.references[c];
      const std::vector<double> changes = ref.change_times();
      for (const auto& seg : ref.segments) {
        if (seg.type != scenario::SignalType::kStep || seg.t_start_s >= t_end) continue;
        const double t1 = next_event(seg.t_start_s, changes, sc.disturbances, t_end, half_dt);
        const double y0 = ref.value(seg.t_start_s - 1e-9);
        const double y1 = ref.value(seg.t_start_s);
        acc[c].steps.push_back(
            {&ref, seg.t_start_s, y0, y1,
             metrics::StepAccumulator(seg.t_start_s, y0, y1, t1, kSettlingBand, kSteadyWindowS)});
      }
      for (const auto& d : sc.disturbances) {
        if (d.kind != scenario::DisturbanceKind::kTorque) continue;
        const double torque = d.vector[static_cast<Eigen::Index>(c)];
        if (torque == 0.0 || d.t_start_s >= t_end) continue;
        const double t1 = next_event(d.t_start_s, changes, sc.disturbances, t_end, half_dt);
        acc[c].disturbances.push_back(
            {d.t_start_s, torque,
             metrics::DisturbanceAccumulator(d.t_start_s, t1, sc.recovery_tolerance_rad),
             metrics::IaeAccumulator(d.t_start_s, t1)});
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
        for (auto& d : a.disturbances) {
          d.acc.add(m.t_s, m.err[c]);
          d.iae.add(m.t_s, m.err[c]);
        }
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
  }

  out.pass = outcome.status == RunStatus::kCompleted;
  for (const auto& pc : sc.criteria) {
    const auto idx = static_cast<std::size_t>(
        std::find(scenario::kChannelNames.begin(), scenario::kChannelNames.end(), pc.channel) -
        scenario::kChannelNames.begin());
    CriterionResult cr;
    cr.criterion = pc;
    cr.value = idx < scenario::kChannelCount ? channel_metric(out.channels[idx], pc.metric) : kNaN;
    // NaN (metric not applicable, e.g. never settled) fails: a criterion must be measurable.
    cr.pass = std::isfinite(cr.value) && cr.value <= pc.max;
    out.pass = out.pass && cr.pass;
    out.criteria.push_back(cr);
  }
  return out;
}

}  // namespace heli::sim
