#include "heli/runtime/loop_stats.hpp"

#include <algorithm>
#include <stdexcept>

#include "heli/metrics/percentile.hpp"

namespace heli::runtime {
namespace {
constexpr double kNsPerUs = 1e3;
// Nearest rank (no interpolation): a reported period was observed.
std::int64_t nearest_rank(const std::vector<std::int64_t>& sorted, std::size_t n, double pct) {
  return sorted[static_cast<std::size_t>(metrics::nearest_rank(n, pct)) - 1U];
}
}  // namespace

LoopStats::LoopStats(std::size_t capacity, std::int64_t overrun_threshold_ns)
    : overrun_threshold_ns_(overrun_threshold_ns) {
  if (capacity == 0) {
    throw std::invalid_argument("LoopStats capacity: got 0, accepted: >= 1");
  }
  if (overrun_threshold_ns < 0) {
    throw std::invalid_argument("LoopStats overrun_threshold_ns: got " +
                                std::to_string(overrun_threshold_ns) + ", accepted: >= 0");
  }
  ring_.assign(capacity, 0);
  scratch_.assign(capacity, 0);
}

void LoopStats::tick(std::int64_t now_ns) noexcept {
  if (last_ns_ >= 0 && now_ns > last_ns_) add_period_ns(now_ns - last_ns_);
  if (now_ns > last_ns_) last_ns_ = now_ns;
}

void LoopStats::add_period_ns(std::int64_t period_ns) noexcept {
  if (period_ns <= 0) return;
  ring_[next_] = period_ns;
  next_ = (next_ + 1) % ring_.size();
  size_ = std::min(size_ + 1, ring_.size());
  ++count_;
  if (overrun_threshold_ns_ > 0 && period_ns > overrun_threshold_ns_) ++overruns_;
}

PeriodSummary LoopStats::summary() const noexcept {
  PeriodSummary s;
  s.count = count_;
  s.overruns = overruns_;
  if (size_ == 0) return s;
  std::copy(ring_.begin(), ring_.begin() + static_cast<std::ptrdiff_t>(size_), scratch_.begin());
  const auto end = scratch_.begin() + static_cast<std::ptrdiff_t>(size_);
  std::sort(scratch_.begin(), end);
  s.p50_us = static_cast<double>(nearest_rank(scratch_, size_, 50.0)) / kNsPerUs;
  s.p99_us = static_cast<double>(nearest_rank(scratch_, size_, 99.0)) / kNsPerUs;
  s.max_us = static_cast<double>(scratch_[size_ - 1]) / kNsPerUs;
  return s;
}

void LoopStats::reset() noexcept {
  next_ = 0;
  size_ = 0;
  last_ns_ = -1;
  count_ = 0;
  overruns_ = 0;
}

}  // namespace heli::runtime
