#include "heli/metrics/step_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace heli::metrics {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRiseLow = 0.1;  // 10-90 % rise time (Ogata, Modern Control Eng., 5.3)
constexpr double kRiseHigh = 0.9;
constexpr double kPercent = 100.0;
// A step smaller than this (relative to max(1, |target|)) is treated as no step at all.
constexpr double kZeroStepRelative = 1e-12;

void check_series(const std::vector<double>& t_s, const std::vector<double>& x, const char* what) {
  if (t_s.size() != x.size()) {
    std::ostringstream msg;
    msg << what << ": got " << x.size() << " samples and " << t_s.size()
        << " times, accepted: equal lengths";
    throw std::invalid_argument(msg.str());
  }
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    if (!(t_s[i] >= t_s[i - 1])) {
      std::ostringstream msg;
      msg << "t_s[" << i << "]: got " << t_s[i] << " after " << t_s[i - 1]
          << ", accepted: non-decreasing times";
      throw std::invalid_argument(msg.str());
    }
  }
}

// t in [t_start, t_end], as lower_bound(t_start) .. upper_bound(t_end) select on sorted times.
bool in_window(double t, double t_start, double t_end) noexcept {
  return !(t < t_start) && !(t_end < t);
}

// Time at which the segment (ta, xa) -> (tb, xb) reaches level x (xa and xb on either side).
double cross(double ta, double xa, double tb, double xb, double level) noexcept {
  if (xb == xa) return tb;
  return ta + (level - xa) / (xb - xa) * (tb - ta);
}

}  // namespace

void SettleTracker::add(double t, double dev) noexcept {
  if (!any_) t_first_ = t;
  any_ = true;
  if (need_next_) {
    t_next_ = t;
    dev_next_ = dev;
    need_next_ = false;
  }
  if (dev > tol_) {
    out_ = true;
    t_out_ = t;
    dev_out_ = dev;
    need_next_ = true;
  }
}

double SettleTracker::entry_time() const noexcept {
  if (!out_) return t_first_;
  if (need_next_) return kNaN;  // the last sample is outside
  return cross(t_out_, dev_out_, t_next_, dev_next_, tol_);
}

StepAccumulator::StepAccumulator(double t_step_s, double y_initial, double y_target, double t_end_s,
                                 double band_fraction, double steady_window_s)
    : t_step_(t_step_s),
      y0_(y_initial),
      y1_(y_target),
      t_end_(t_end_s),
      tail_start_(std::fmax(t_step_s, t_end_s - steady_window_s)),
      step_(y_target - y_initial),
      zero_step_(std::fabs(y_target - y_initial) <=
                 kZeroStepRelative * std::fmax(1.0, std::fabs(y_target))),
      s_max_(-std::numeric_limits<double>::infinity()),
      settle_(band_fraction * std::fabs(y_target - y_initial)) {
  if (!(band_fraction > 0.0 && band_fraction < 1.0)) {
    std::ostringstream msg;
    msg << "band_fraction: got " << band_fraction << ", accepted: 0 < band_fraction < 1";
    throw std::invalid_argument(msg.str());
  }
  if (!(steady_window_s > 0.0)) {
    std::ostringstream msg;
    msg << "steady_window_s: got " << steady_window_s << ", accepted: > 0";
    throw std::invalid_argument(msg.str());
  }
}

void StepAccumulator::add(double t, double y) noexcept {
  if (!in_window(t, t_step_, t_end_)) return;
  const bool first = n_ == 0;
  ++n_;
  // Steady-state error: defined for any step size.
  if (in_window(t, tail_start_, t_end_)) {
    tail_sum_ += std::fabs(y - y1_);
    ++tail_n_;
  }
  if (zero_step_) return;
  // Normalised so the step goes 0 -> 1 whatever its sign: overshoot and rise are then measured
  // in the direction of the step.
  const double s = (y - y0_) / step_;
  s_max_ = std::fmax(s_max_, s);
  // First 10 % and 90 % crossings, interpolated from the window's previous sample.
  if (!low_found_ && s >= kRiseLow) {
    low_found_ = true;
    t_low_ = first ? t : cross(prev_t_, prev_s_, t, s, kRiseLow);
  }
  if (low_found_ && !high_found_ && s >= kRiseHigh) {
    high_found_ = true;
    t_high_ = first ? t : cross(prev_t_, prev_s_, t, s, kRiseHigh);
  }
  settle_.add(t, std::fabs(y - y1_));
  prev_t_ = t;
  prev_s_ = s;
}

StepMetrics StepAccumulator::result() const noexcept {
  StepMetrics m{0.0, kNaN, kNaN, kNaN, false};
  if (n_ == 0) return m;
  if (tail_n_ > 0) m.steady_state_error = tail_sum_ / static_cast<double>(tail_n_);
  if (zero_step_) return m;
  m.overshoot_pct = std::fmax(0.0, s_max_ - 1.0) * kPercent;
  if (high_found_) m.rise_time_s = t_high_ - t_low_;
  const double t_in = settle_.entry_time();
  m.settled = !std::isnan(t_in);
  m.settling_time_s = m.settled ? t_in - t_step_ : kNaN;
  return m;
}

DisturbanceAccumulator::DisturbanceAccumulator(double t_dist_s, double t_end_s, double tolerance)
    : t_dist_(t_dist_s), t_end_(t_end_s), tol_(tolerance), peak_time_(kNaN), settle_(tolerance) {
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) {
    std::ostringstream msg;
    msg << "tolerance: got " << tolerance << ", accepted: > 0 and finite";
    throw std::invalid_argument(msg.str());
  }
}

void DisturbanceAccumulator::add(double t, double err) noexcept {
  if (!in_window(t, t_dist_, t_end_)) return;
  ++n_;
  if (non_finite_) return;
  // A non-finite error is no measurement: the whole window has none (NaN, not recovered).
  if (!std::isfinite(err)) {
    non_finite_ = true;
    return;
  }
  const double dev = std::fabs(err);
  if (dev > peak_) {
    peak_ = dev;
    peak_time_ = t - t_dist_;
  }
  ever_out_ = ever_out_ || dev > tol_;
  settle_.add(t, dev);
}

DisturbanceMetrics DisturbanceAccumulator::result() const noexcept {
  DisturbanceMetrics m{kNaN, kNaN, false, kNaN};
  if (n_ == 0) return m;
  m.peak_time_s = peak_time_;  // as far as the samples before a non-finite one
  if (non_finite_) return m;
  m.peak_deviation = peak_;
  if (!ever_out_) {
    m.recovered = true;
    m.recovery_time_s = 0.0;
    return m;
  }
  const double t_in = settle_.entry_time();
  m.recovered = !std::isnan(t_in);
  m.recovery_time_s = m.recovered ? t_in - t_dist_ : kNaN;
  return m;
}

void IaeAccumulator::add(double t_s, double err) noexcept {
  const double ta = prev_t_;
  const double err_a = prev_e_;
  const bool first = !any_;
  any_ = true;
  prev_t_ = t_s;
  prev_e_ = err;
  if (first) return;
  const double tb = t_s;
  if (!(tb > ta)) return;
  const double a = std::fmax(ta, t0_);
  const double b = std::fmin(tb, t1_);
  if (!(b > a)) return;
  const double slope = (err - err_a) / (tb - ta);
  const double ea = err_a + slope * (a - ta);
  const double eb = err_a + slope * (b - ta);
  if (ea * eb >= 0.0) {
    sum_ += 0.5 * (std::fabs(ea) + std::fabs(eb)) * (b - a);
  } else {
    // The linear piece crosses zero: integrate the two triangles separately.
    const double tz = a + ea / (ea - eb) * (b - a);
    sum_ += 0.5 * (std::fabs(ea) * (tz - a) + std::fabs(eb) * (b - tz));
  }
}

StepMetrics step_metrics(const std::vector<double>& t_s, const std::vector<double>& y,
                         double t_step_s, double y_initial, double y_target, double t_end_s,
                         double band_fraction, double steady_window_s) {
  check_series(t_s, y, "y");
  StepAccumulator acc(t_step_s, y_initial, y_target, t_end_s, band_fraction, steady_window_s);
  for (std::size_t i = 0; i < t_s.size(); ++i) acc.add(t_s[i], y[i]);
  return acc.result();
}

DisturbanceMetrics disturbance_metrics(const std::vector<double>& t_s,
                                       const std::vector<double>& err, double t_dist_s,
                                       double t_end_s, double tolerance) {
  check_series(t_s, err, "err");
  DisturbanceAccumulator acc(t_dist_s, t_end_s, tolerance);
  for (std::size_t i = 0; i < t_s.size(); ++i) acc.add(t_s[i], err[i]);
  return acc.result();
}

double integrated_absolute_error(const std::vector<double>& t_s, const std::vector<double>& err,
                                 double t0, double t1) {
  check_series(t_s, err, "err");
  IaeAccumulator acc(t0, t1);
  for (std::size_t i = 0; i < t_s.size(); ++i) acc.add(t_s[i], err[i]);
  return acc.result();
}

}  // namespace heli::metrics
