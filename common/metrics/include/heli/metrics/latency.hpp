#pragma once
// Latency distributions for the benchmarks: the percentiles engineers compare (p50, p90, p99,
// p99.9, max) and a log-spaced histogram, from samples in microseconds. Offline: allocates.
#include <cstdint>
#include <vector>

namespace heli::metrics {

/// One histogram bin [lo_us, hi_us) and the samples in it.
struct LatencyBin {
  double lo_us{0.0};
  double hi_us{0.0};
  std::uint64_t count{0};
};

struct LatencySummary {
  std::uint64_t count{0};  ///< samples summarised (finite ones) [-]
  double min_us{0.0};
  double p50_us{0.0};
  double p90_us{0.0};
  double p99_us{0.0};
  double p999_us{0.0};  ///< 99.9th percentile
  double max_us{0.0};
  double mean_us{0.0};
  /// Log-spaced bins, kBinsPerDecade per decade from the decade below min to the one above max;
  /// every finite sample is in exactly one bin.
  std::vector<LatencyBin> histogram;
};

/// Bins per factor of ten of the histogram.
constexpr int kBinsPerDecade = 10;

/// Summarises `samples_us` [us]: percentiles as metrics::percentile (linear interpolation),
/// non-finite samples ignored. An empty (or all non-finite) input gives count 0 and zeros.
/// Samples <= 0 (clock granularity on one host) fall into the lowest bin.
LatencySummary summarise_latency(std::vector<double> samples_us);

}  // namespace heli::metrics
