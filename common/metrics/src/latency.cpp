#include "heli/metrics/latency.hpp"

#include <algorithm>
#include <cmath>

#include "heli/metrics/percentile.hpp"

namespace heli::metrics {
namespace {

/// The histogram never starts below this [us]: one host's steady clock resolves ~0.01 us, and
/// zero or negative one-way times (clock granularity) have to land in a bin too.
constexpr double kHistogramFloorUs = 0.1;

}  // namespace

LatencySummary summarise_latency(std::vector<double> samples_us) {
  samples_us.erase(std::remove_if(samples_us.begin(), samples_us.end(),
                                  [](double v) { return !std::isfinite(v); }),
                   samples_us.end());
  LatencySummary s;
  if (samples_us.empty()) return s;
  std::sort(samples_us.begin(), samples_us.end());
  s.count = samples_us.size();
  s.min_us = samples_us.front();
  s.max_us = samples_us.back();
  s.p50_us = interpolated_percentile(samples_us, 50.0);
  s.p90_us = interpolated_percentile(samples_us, 90.0);
  s.p99_us = interpolated_percentile(samples_us, 99.0);
  s.p999_us = interpolated_percentile(samples_us, 99.9);
  double sum = 0.0;
  for (double v : samples_us) sum += v;
  s.mean_us = sum / static_cast<double>(s.count);

  const double lo = std::max(s.min_us, kHistogramFloorUs);
  const double hi = std::max(s.max_us, kHistogramFloorUs);
  const int first = static_cast<int>(std::floor(std::log10(lo) * kBinsPerDecade));
  const int last = static_cast<int>(std::floor(std::log10(hi) * kBinsPerDecade));
  for (int b = first; b <= last; ++b) {
    s.histogram.push_back({std::pow(10.0, static_cast<double>(b) / kBinsPerDecade),
                           std::pow(10.0, static_cast<double>(b + 1) / kBinsPerDecade), 0});
  }
  for (double v : samples_us) {
    const double x = std::max(v, kHistogramFloorUs);
    int b = static_cast<int>(std::floor(std::log10(x) * kBinsPerDecade)) - first;
    b = std::clamp(b, 0, static_cast<int>(s.histogram.size()) - 1);  // rounding at the edges
    ++s.histogram[static_cast<std::size_t>(b)].count;
  }
  return s;
}

}  // namespace heli::metrics
