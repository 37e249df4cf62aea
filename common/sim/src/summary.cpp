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

struct Series {
  std::vector<double> t, err, eso_err, td_err;
};

// Error and angle on the reference's branch, so a yaw that crosses +-180 deg does not count
// as a 360 deg error.
Series channel_series(const std::vector<Row>& rows, std::size_t c) {
  Series s;
  s.t.reserve(rows.size());
  for (const Row& r : rows) {
    const double e = math::wrap_pi(r.angle[c] - r.reference[c]);
    s.t.push_back(r.t_s);
    s.err.push_back(e);
    s.eso_err.push_back(math::wrap_pi(r.z1[c] - r.angle[c]));
    s.td_err.push_back(math::wrap_pi(r.angle[c] - r.td_v1[c]));
  }
  return s;
}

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

RunSummary summarise(const ClosedLoop& loop, double wall_time_s) {
  RunOutcome o;
  o.status = loop.status();
  o.divergence_reason = loop.divergence_reason();
  o.divergence_time_s = loop.divergence_time_s();
  o.steps = loop.steps_done();
  o.rejected_controller_inputs = loop.rejected_controller_inputs();
  o.sensor_dropouts = loop.sensor_dropouts();
  o.wall_time_s = wall_time_s;
  return summarise(loop.inputs().scenario, loop.inputs().controller.preset_name(), loop.rows(), o);
}

RunSummary summarise(const scenario::Scenario& sc, const std::string& preset,
                     const std::vector<Row>& rows, const RunOutcome& outcome) {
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

  const double t_end = rows.empty() ? 0.0 : rows.back().t_s;
  const double half_dt = rows.size() > 1 ? 0.5 * (rows[1].t_s - rows[0].t_s) : 0.0;
  for (std::size_t c = 0; c < scenario::kChannelCount; ++c) {
    ChannelSummary& cs = out.channels[c];
    if (rows.empty()) break;
    const Series s = channel_series(rows, c);
    cs.rms_error_deg = math::rad_to_deg(metrics::rms(s.err));
    cs.max_error_deg = math::rad_to_deg(metrics::max_abs(s.err));
    cs.td_rms_error_deg = math::rad_to_deg(metrics::rms(s.td_err));
    cs.eso_rms_error_deg = math::rad_to_deg(metrics::rms(s.eso_err));

    const scenario::ChannelReference& ref = sc.references[c];
    const std::vector<double> changes = ref.change_times();
    for (const auto& seg : ref.segments) {
      if (seg.type != scenario::SignalType::kStep || seg.t_start_s >= t_end) continue;
      const double t1 = next_event(seg.t_start_s, changes, sc.disturbances, t_end, half_dt);
      const double y0 = ref.value(seg.t_start_s - 1e-9);
      const double y1 = ref.value(seg.t_start_s);
      // The angle relative to trim, on the reference's branch: scenario value + error.
      std::vector<double> y(s.err.size());
      for (std::size_t i = 0; i < y.size(); ++i) y[i] = ref.value(s.t[i]) + s.err[i];
      const metrics::StepMetrics m =
          metrics::step_metrics(s.t, y, seg.t_start_s, y0, y1, t1, kSettlingBand, kSteadyWindowS);
      StepResult r;
      r.t_step_s = seg.t_start_s;
      r.amplitude_deg = math::rad_to_deg(y1 - y0);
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

    for (const auto& d : sc.disturbances) {
      if (d.kind != scenario::DisturbanceKind::kTorque) continue;
      const double torque = d.vector[static_cast<Eigen::Index>(c)];
      if (torque == 0.0 || d.t_start_s >= t_end) continue;
      const double t1 = next_event(d.t_start_s, changes, sc.disturbances, t_end, half_dt);
      const metrics::DisturbanceMetrics m =
          metrics::disturbance_metrics(s.t, s.err, d.t_start_s, t1, sc.recovery_tolerance_rad);
      DisturbanceResult r;
      r.t_start_s = d.t_start_s;
      r.torque_nm = torque;
      r.peak_deviation_deg = math::rad_to_deg(m.peak_deviation);
      r.recovery_time_s = m.recovery_time_s;
      r.recovered = m.recovered;
      r.iae_deg_s =
          math::rad_to_deg(metrics::integrated_absolute_error(s.t, s.err, d.t_start_s, t1));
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
