#pragma once
// Realtime pacing with steady_clock::sleep_until on a fixed plan: tick n is due at
// start + n * period, so a late tick does not shift the following ones (no drift). A tick that is
// already overdue by more than one period is counted as missed and the plan skips ahead instead
// of bursting to catch up.
#include <chrono>
#include <cstdint>

namespace heli::runtime {

/// Timer slack [ns] of a service's threads. Linux lets a sleep or timed wait end up to the
/// thread's slack late (50 us by default) to batch wake-ups; at a 1 ms period that is 5 % of
/// the period as jitter on every tick and every wait-set timeout.
constexpr unsigned long kTimerSlackNs = 1;
/// Sets the calling thread's timer slack to kTimerSlackNs (prctl PR_SET_TIMERSLACK). Threads
/// created afterwards inherit it, so call it before the DDS participant exists. Returns false
/// if the kernel refused.
bool set_timer_slack() noexcept;

/// Highest SCHED_FIFO priority accepted by --rt-priority (Linux: 1..99).
constexpr int kMaxRtPriority = 99;
/// Puts the calling thread under SCHED_FIFO at `priority` (1..kMaxRtPriority; 0 leaves the
/// normal scheduler). Threads created afterwards inherit it, so call it before the DDS
/// participant exists. Throws std::runtime_error naming --rt-priority and the reason (e.g.
/// EPERM without root or CAP_SYS_NICE). The kernel's RT throttling (sched_rt_runtime_us) still
/// leaves other tasks 5 % of each second.
void set_rt_priority(int priority);

class Pacer {
 public:
  using Clock = std::chrono::steady_clock;

  /// rate_hz > 0 and finite; throws std::invalid_argument otherwise.
  explicit Pacer(double rate_hz);

  /// Sets tick 0 to now; the first wait_next() returns at now + period.
  void start() noexcept;
  /// Sleeps until the next planned tick. Returns the lateness of this wake-up [ns] (>= 0)
  /// measured from the planned time (no coordinated omission).
  std::int64_t wait_next() noexcept;
  /// The planned time of the next tick.
  Clock::time_point next_deadline() const noexcept { return next_; }

  std::chrono::nanoseconds period() const noexcept { return period_; }
  std::uint64_t ticks() const noexcept { return ticks_; }
  /// Planned ticks skipped because the loop was more than one period late [-].
  std::uint64_t missed() const noexcept { return missed_; }
  /// Largest wake-up lateness seen [ns].
  std::int64_t max_lateness_ns() const noexcept { return max_lateness_ns_; }

 private:
  std::chrono::nanoseconds period_;
  Clock::time_point next_{};
  std::uint64_t ticks_{0};
  std::uint64_t missed_{0};
  std::int64_t max_lateness_ns_{0};
};

}  // namespace heli::runtime
