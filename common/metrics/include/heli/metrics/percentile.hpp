#pragma once
// The two percentile definitions of the project, each written once:
//  - interpolated (Hyndman & Fan 1996 definition 7, NumPy's default "linear"): for metrics and
//    latency summaries, where a value between two samples is a fair estimate;
//  - nearest rank: for loop periods, where the figure reported must be one that was observed.
// Both are noexcept and allocate nothing; callers sort (or bin) the values first.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace heli::metrics {

/// p-th percentile, p in [0, 100], of `sorted` (ascending, non-empty, indexable, size()):
/// linear interpolation between the order statistics around rank (n - 1) p / 100 (0-based).
template <typename Sorted>
double interpolated_percentile(const Sorted& sorted, double p) noexcept {
  const double h = static_cast<double>(sorted.size() - 1U) * p / 100.0;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min<std::size_t>(lo + 1U, sorted.size() - 1U);
  const double frac = h - static_cast<double>(lo);
  const auto a = static_cast<double>(sorted[lo]);
  return a + frac * (static_cast<double>(sorted[hi]) - a);
}

/// The 1-based nearest rank of the p-th percentile, p in [0, 100], of n > 0 values:
/// ceil(p / 100 * n), at least 1 and at most n.
inline std::uint64_t nearest_rank(std::uint64_t n, double p) noexcept {
  const double rank = std::ceil(p / 100.0 * static_cast<double>(n));
  if (rank < 1.0) return 1U;
  const auto r = static_cast<std::uint64_t>(rank);
  return std::min(r, n);
}

}  // namespace heli::metrics
