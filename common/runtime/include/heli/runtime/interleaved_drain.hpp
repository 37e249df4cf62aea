#pragma once
// The order in which a reader loop takes a stream that drives the loop (a lockstep step) and
// the streams it only records. Taking a driving sample answers it, and the answer lets the other
// services produce the next step; when this thread is slower than that round trip (CPU load),
// the next driving sample is already there at the next take. Driving samples taken in a row
// then let the loop run on unboundedly while the recorded streams wait in KEEP_LAST histories,
// which overwrite their oldest samples without any DDS status (not lost, not rejected): the
// recorded backlog must be taken before each driving sample, not once per wake-up.
#include <cstdint>

namespace heli::runtime {

/// Takes every pending recorded sample (`drain_recorded()`), then one driving sample at a time
/// (`take_driving()`, true when it took one) with the recorded ones taken again after each, so
/// no recorded stream waits for more than one driving round. Returns the driving samples taken.
/// Allocates nothing.
template <typename DrainRecorded, typename TakeDriving>
std::uint64_t drain_interleaved(DrainRecorded&& drain_recorded, TakeDriving&& take_driving) {
  std::uint64_t driving = 0;
  drain_recorded();
  while (take_driving()) {
    ++driving;
    drain_recorded();
  }
  return driving;
}

}  // namespace heli::runtime
