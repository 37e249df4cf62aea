#pragma once
// Summary statistics of recorded signals (offline: these allocate and may throw).
#include <vector>

namespace heli::metrics {

/// Root mean square sqrt(mean(x^2)) [unit of x]; NaN for an empty input.
double rms(const std::vector<double>& values);

/// max |x| [unit of x]; NaN for an empty input.
double max_abs(const std::vector<double>& values);

/// Arithmetic mean [unit of x]; NaN for an empty input.
double mean(const std::vector<double>& values);

/// p-th percentile, p in [0, 100], linear interpolation between order statistics at rank
/// p/100 * (n - 1) (Hyndman & Fan 1996 definition 7, NumPy's default "linear"): the
/// 50th percentile of 1..100 is 50.5. NaN for an empty input. Throws std::invalid_argument
/// for p outside [0, 100] or not finite. NaN entries are ignored.
double percentile(std::vector<double> values, double p);

}  // namespace heli::metrics
