#pragma once
// Step-response and disturbance-rejection metrics of recorded time series (offline: these
// allocate and may throw).
//
// Conventions shared by every function here:
//  - t_s is non-decreasing [s] and has the same length as the signal; otherwise
//    std::invalid_argument is thrown.
//  - Only samples with t in [t_start, t_end] are used: the segment of one reference step up to
//    the next reference change.
//  - Crossing times are interpolated linearly between samples, so results are accurate to a
//    small fraction of the sample period rather than rounded to it.
//  - A quantity that does not exist (never settles, no samples, zero-size step) is NaN, never a
//    made-up number such as t_end - t_step: NaN cannot be mistaken for a measurement in a table.
#include <cstddef>
#include <vector>

namespace heli::metrics {

/// Metrics of a step from y_initial to y_target. All are measured in the direction of the
/// step, so a negative step (y_target < y_initial) is handled like a positive one.
struct StepMetrics {
  /// [%] max excursion beyond the target in the step's direction, relative to |step|; 0 if
  /// the response never passes the target. 0 for a zero-size step.
  double overshoot_pct{0.0};
  /// [s] time from 10 % to 90 % of the step (first crossings); NaN if 90 % is never reached
  /// or the step is zero.
  double rise_time_s{0.0};
  /// [s] from t_step until |y - y_target| <= band_fraction*|step| for good; NaN if not settled.
  double settling_time_s{0.0};
  /// [unit of y] mean |y - y_target| over the last steady_window_s of the segment (the whole
  /// segment if it is shorter); NaN if there are no samples.
  double steady_state_error{0.0};
  /// true if the last sample of the segment is inside the band (and the step is non-zero).
  bool settled{false};
};

/// Step metrics of y(t) for a reference step at t_step_s, evaluated up to t_end_s.
/// band_fraction in (0, 1), steady_window_s > 0 (else std::invalid_argument).
/// A zero-size step (|y_target - y_initial| <= 1e-12 * max(1, |y_target|)) has no band and no
/// rise: overshoot 0, rise and settling NaN, settled false; use disturbance_metrics for it.
StepMetrics step_metrics(const std::vector<double>& t_s, const std::vector<double>& y,
                         double t_step_s, double y_initial, double y_target, double t_end_s,
                         double band_fraction = 0.02, double steady_window_s = 0.5);

/// Response of a regulation error to a disturbance applied at t_dist_s.
struct DisturbanceMetrics {
  /// [unit of err] max |err| in [t_dist_s, t_end_s]; NaN if there are no samples.
  double peak_deviation{0.0};
  /// [s] from t_dist_s until |err| <= tolerance for good; 0 if it never left; NaN if not
  /// recovered by t_end_s.
  double recovery_time_s{0.0};
  /// true if the last sample of the segment is within tolerance.
  bool recovered{false};
  /// [s] time after t_dist_s at which peak_deviation occurs; NaN if there are no samples.
  double peak_time_s{0.0};
};

/// err = y - reference [unit]; tolerance > 0 [unit of err] (else std::invalid_argument).
DisturbanceMetrics disturbance_metrics(const std::vector<double>& t_s,
                                       const std::vector<double>& err, double t_dist_s,
                                       double t_end_s, double tolerance);

/// Integral of |err| dt over [t0, t1] [unit*s], for err linear between samples (the integrand
/// is split at zero crossings and the ends interpolated, so it is exact for piecewise-linear
/// data). Parts of [t0, t1] outside the recorded time span contribute nothing; 0 if t1 <= t0.
double integrated_absolute_error(const std::vector<double>& t_s, const std::vector<double>& err,
                                 double t0, double t1);

// Streaming forms of the three functions above: the samples of the whole series are fed one
// at a time, in time order, with O(1) memory (a recording of any length is summarised without
// holding it). The vector functions above are these accumulators fed every sample, so both give
// the same bits. add() is noexcept and allocates nothing.

/// Time after which |dev| stays <= tol for the rest of a window, from the window's samples.
class SettleTracker {
 public:
  explicit SettleTracker(double tol) noexcept : tol_(tol) {}
  void add(double t, double dev) noexcept;
  /// The entry time; NaN if the last sample is outside. Only meaningful after one add().
  double entry_time() const noexcept;

 private:
  double tol_;
  double t_first_{0.0};
  bool any_{false};
  bool out_{false};        // a sample outside was seen
  bool need_next_{false};  // the last sample seen was outside
  double t_out_{0.0}, dev_out_{0.0}, t_next_{0.0}, dev_next_{0.0};
};

/// step_metrics() on a stream. The constructor checks band_fraction and steady_window_s as
/// step_metrics() does (std::invalid_argument).
class StepAccumulator {
 public:
  StepAccumulator(double t_step_s, double y_initial, double y_target, double t_end_s,
                  double band_fraction = 0.02, double steady_window_s = 0.5);
  /// Sample y at t_s; samples outside [t_step_s, t_end_s] are ignored.
  void add(double t_s, double y) noexcept;
  StepMetrics result() const noexcept;

 private:
  double t_step_, y0_, y1_, t_end_, tail_start_, step_;
  bool zero_step_;
  std::size_t n_{0}, tail_n_{0};
  double tail_sum_{0.0};
  double s_max_;
  bool low_found_{false}, high_found_{false};
  double t_low_{0.0}, t_high_{0.0};
  double prev_t_{0.0}, prev_s_{0.0};
  SettleTracker settle_;
};

/// disturbance_metrics() on a stream (tolerance checked as there).
class DisturbanceAccumulator {
 public:
  DisturbanceAccumulator(double t_dist_s, double t_end_s, double tolerance);
  /// Error err at t_s; samples outside [t_dist_s, t_end_s] are ignored.
  void add(double t_s, double err) noexcept;
  DisturbanceMetrics result() const noexcept;

 private:
  double t_dist_, t_end_, tol_;
  std::size_t n_{0};
  bool non_finite_{false};
  double peak_{-1.0};
  double peak_time_;
  bool ever_out_{false};
  SettleTracker settle_;
};

/// integrated_absolute_error() on a stream: every sample of the series (not only those in
/// [t0, t1]), in order.
class IaeAccumulator {
 public:
  IaeAccumulator(double t0, double t1) noexcept : t0_(t0), t1_(t1) {}
  void add(double t_s, double err) noexcept;
  double result() const noexcept { return t1_ > t0_ ? sum_ : 0.0; }

 private:
  double t0_, t1_;
  double sum_{0.0};
  bool any_{false};
  double prev_t_{0.0}, prev_e_{0.0};
};

}  // namespace heli::metrics
