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

struct Window {
  std::size_t begin{0};  // first index with t >= t_start
  std::size_t end{0};    // one past the last index with t <= t_end
  bool empty() const { return begin >= end; }
};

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

Window window(const std::vector<double>& t_s, double t_start, double t_end) {
  Window w;
  w.begin =
      static_cast<std::size_t>(std::lower_bound(t_s.begin(), t_s.end(), t_start) - t_s.begin());
  w.end = static_cast<std::size_t>(std::upper_bound(t_s.begin(), t_s.end(), t_end) - t_s.begin());
  if (w.end < w.begin) w.end = w.begin;
  return w;
}

// Time at which the segment (ta, xa) -> (tb, xb) reaches level x (xa and xb on either side).
double cross(double ta, double xa, double tb, double xb, double level) {
  if (xb == xa) return tb;
  return ta + (level - xa) / (xb - xa) * (tb - ta);
}

// Index of the first sample in [from, w.end) with s >= level, or w.end.
std::size_t first_at_or_above(const std::vector<double>& s, std::size_t from, const Window& w,
                              double level) {
  for (std::size_t i = from; i < w.end; ++i) {
    if (s[i] >= level) return i;
  }
  return w.end;
}

double crossing_time(const std::vector<double>& t_s, const std::vector<double>& s, std::size_t i,
                     const Window& w, double level) {
  if (i == w.begin) return t_s[i];
  return cross(t_s[i - 1], s[i - 1], t_s[i], s[i], level);
}

// Time after which |dev| stays <= tol for the rest of the window; NaN if the last sample is
// outside. `dev` is |signal - target| per sample.
double enter_for_good(const std::vector<double>& t_s, const std::vector<double>& dev,
                      const Window& w, double tol) {
  std::size_t last_out = w.end;  // none
  for (std::size_t i = w.begin; i < w.end; ++i) {
    if (dev[i] > tol) last_out = i;
  }
  if (last_out == w.end) return t_s[w.begin];
  if (last_out + 1U == w.end) return kNaN;
  return cross(t_s[last_out], dev[last_out], t_s[last_out + 1U], dev[last_out + 1U], tol);
}

}  // namespace

StepMetrics step_metrics(const std::vector<double>& t_s, const std::vector<double>& y,
                         double t_step_s, double y_initial, double y_target, double t_end_s,
                         double band_fraction, double steady_window_s) {
  check_series(t_s, y, "y");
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

  StepMetrics m{0.0, kNaN, kNaN, kNaN, false};
  const Window w = window(t_s, t_step_s, t_end_s);
  if (w.empty()) return m;

  // Steady-state error: defined for any step size.
  const Window tail = window(t_s, std::fmax(t_step_s, t_end_s - steady_window_s), t_end_s);
  if (!tail.empty()) {
    double sum = 0.0;
    for (std::size_t i = tail.begin; i < tail.end; ++i) sum += std::fabs(y[i] - y_target);
    m.steady_state_error = sum / static_cast<double>(tail.end - tail.begin);
  }

  const double step = y_target - y_initial;
  if (std::fabs(step) <= kZeroStepRelative * std::fmax(1.0, std::fabs(y_target))) return m;

  // Normalise so the step goes 0 -> 1 whatever its sign: overshoot and rise are then measured
  // in the direction of the step.
  std::vector<double> s(y.size(), 0.0);
  std::vector<double> dev(y.size(), 0.0);
  double s_max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = w.begin; i < w.end; ++i) {
    s[i] = (y[i] - y_initial) / step;
    dev[i] = std::fabs(y[i] - y_target);
    s_max = std::fmax(s_max, s[i]);
  }
  m.overshoot_pct = std::fmax(0.0, s_max - 1.0) * kPercent;

  const std::size_t i_low = first_at_or_above(s, w.begin, w, kRiseLow);
  if (i_low < w.end) {
    const std::size_t i_high = first_at_or_above(s, i_low, w, kRiseHigh);
    if (i_high < w.end) {
      m.rise_time_s =
          crossing_time(t_s, s, i_high, w, kRiseHigh) - crossing_time(t_s, s, i_low, w, kRiseLow);
    }
  }

  const double t_in = enter_for_good(t_s, dev, w, band_fraction * std::fabs(step));
  m.settled = !std::isnan(t_in);
  m.settling_time_s = m.settled ? t_in - t_step_s : kNaN;
  return m;
}

DisturbanceMetrics disturbance_metrics(const std::vector<double>& t_s,
                                       const std::vector<double>& err, double t_dist_s,
                                       double t_end_s, double tolerance) {
  check_series(t_s, err, "err");
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) {
    std::ostringstream msg;
    msg << "tolerance: got " << tolerance << ", accepted: > 0 and finite";
    throw std::invalid_argument(msg.str());
  }
  DisturbanceMetrics m{kNaN, kNaN, false, kNaN};
  const Window w = window(t_s, t_dist_s, t_end_s);
  if (w.empty()) return m;

  std::vector<double> dev(err.size(), 0.0);
  double peak = -1.0;
  for (std::size_t i = w.begin; i < w.end; ++i) {
    // A non-finite error is no measurement: the whole window has none (NaN, not recovered).
    if (!std::isfinite(err[i])) return m;
    dev[i] = std::fabs(err[i]);
    if (dev[i] > peak) {
      peak = dev[i];
      m.peak_time_s = t_s[i] - t_dist_s;
    }
  }
  m.peak_deviation = peak;

  bool ever_out = false;
  for (std::size_t i = w.begin; i < w.end; ++i) ever_out = ever_out || dev[i] > tolerance;
  if (!ever_out) {
    m.recovered = true;
    m.recovery_time_s = 0.0;
    return m;
  }
  const double t_in = enter_for_good(t_s, dev, w, tolerance);
  m.recovered = !std::isnan(t_in);
  m.recovery_time_s = m.recovered ? t_in - t_dist_s : kNaN;
  return m;
}

double integrated_absolute_error(const std::vector<double>& t_s, const std::vector<double>& err,
                                 double t0, double t1) {
  check_series(t_s, err, "err");
  if (!(t1 > t0)) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i + 1U < t_s.size(); ++i) {
    const double ta = t_s[i];
    const double tb = t_s[i + 1U];
    if (!(tb > ta)) continue;
    const double a = std::fmax(ta, t0);
    const double b = std::fmin(tb, t1);
    if (!(b > a)) continue;
    const double slope = (err[i + 1U] - err[i]) / (tb - ta);
    const double ea = err[i] + slope * (a - ta);
    const double eb = err[i] + slope * (b - ta);
    if (ea * eb >= 0.0) {
      sum += 0.5 * (std::fabs(ea) + std::fabs(eb)) * (b - a);
    } else {
      // The linear piece crosses zero: integrate the two triangles separately.
      const double tz = a + ea / (ea - eb) * (b - a);
      sum += 0.5 * (std::fabs(ea) * (tz - a) + std::fabs(eb) * (b - tz));
    }
  }
  return sum;
}

}  // namespace heli::metrics
