#pragma once
// Loop period statistics from steady_clock stamps: p50 / p99 / max of the last `capacity`
// periods, from a ring preallocated at construction (record() allocates nothing and is O(1);
// summary() sorts a preallocated copy, O(n log n), so call it at the heartbeat rate, not per tick).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace heli::runtime {

struct PeriodSummary {
  double p50_us{0.0};         ///< median period over the window [us]
  double p99_us{0.0};         ///< 99th percentile (nearest rank) [us]
  double max_us{0.0};         ///< largest period in the window [us]
  std::uint64_t count{0};     ///< periods recorded since reset [-]
  std::uint64_t overruns{0};  ///< periods longer than the overrun threshold since reset [-]
};

class LoopStats {
 public:
  /// Default window: 4096 periods, ~4 s at 1 kHz (a few heartbeat windows).
  static constexpr std::size_t kDefaultCapacity = 4096;

  /// capacity >= 1 periods kept; a period > overrun_threshold_ns counts as an overrun
  /// (0 = never). Throws std::invalid_argument for capacity 0 or a negative threshold.
  explicit LoopStats(std::size_t capacity = kDefaultCapacity,
                     std::int64_t overrun_threshold_ns = 0);

  /// Records a loop iteration at steady time now_ns [ns]; the first call after reset() only
  /// sets the origin. Non-increasing stamps are ignored (no negative periods).
  void tick(std::int64_t now_ns) noexcept;
  /// Records one period [ns] directly (ignored if <= 0).
  void add_period_ns(std::int64_t period_ns) noexcept;
  /// Statistics of the periods in the window (all zero before the first period).
  PeriodSummary summary() const noexcept;
  void reset() noexcept;

 private:
  std::vector<std::int64_t> ring_;
  mutable std::vector<std::int64_t> scratch_;
  std::size_t next_{0};
  std::size_t size_{0};
  std::int64_t last_ns_{-1};
  std::int64_t overrun_threshold_ns_{0};
  std::uint64_t count_{0};
  std::uint64_t overruns_{0};
};

}  // namespace heli::runtime
