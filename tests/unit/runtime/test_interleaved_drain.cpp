// unit.runtime.interleaved_drain: the take order of a loop-driving stream and the streams that
// are only recorded (the supervisor's plant state and its three recorded loop topics).
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "heli/runtime/interleaved_drain.hpp"

namespace heli::runtime {
namespace {

/// A lockstep loop whose round trip is always faster than the taking thread (the worst case
/// under CPU load): answering driving sample k makes recorded sample k and driving sample k + 1
/// available before the next take. The recorded stream sits in a KEEP_LAST history of `depth`.
class FastLoop {
 public:
  FastLoop(std::size_t depth, std::uint64_t steps) : depth_(depth), steps_(steps) {
    driving_.push_back(0);
  }

  bool take_driving() {
    if (driving_.empty()) return false;
    const std::uint64_t k = driving_.front();
    driving_.pop_front();
    // The answer to step k lets the other services write step k's record and step k + 1.
    push_recorded(k);
    if (k + 1 < steps_) driving_.push_back(k + 1);
    return true;
  }

  void drain_recorded() {
    while (!recorded_.empty()) {
      taken_.push_back(recorded_.front());
      recorded_.pop_front();
    }
  }

  const std::vector<std::uint64_t>& taken() const { return taken_; }
  std::uint64_t overwritten() const { return overwritten_; }

 private:
  void push_recorded(std::uint64_t k) {
    if (recorded_.size() == depth_) {
      recorded_.pop_front();  // KEEP_LAST: the oldest goes, without any status
      ++overwritten_;
    }
    recorded_.push_back(k);
  }

  std::size_t depth_;
  std::uint64_t steps_;
  std::deque<std::uint64_t> driving_;
  std::deque<std::uint64_t> recorded_;
  std::vector<std::uint64_t> taken_;
  std::uint64_t overwritten_{0};
};

TEST(InterleavedDrain, ARecordedStreamLosesNothingWhileTheLoopRunsOn) {
  // GIVEN a loop that runs 200 steps within one drain and a recorded history 4 deep
  FastLoop loop(4, 200);
  // WHEN drained with the recorded stream taken before each driving sample
  const std::uint64_t driving = drain_interleaved([&loop] { loop.drain_recorded(); },
                                                  [&loop] { return loop.take_driving(); });
  // THEN all 200 steps are taken, every record in order, none overwritten
  EXPECT_EQ(driving, 200U);
  EXPECT_EQ(loop.overwritten(), 0U);
  ASSERT_EQ(loop.taken().size(), 200U);
  for (std::size_t i = 0; i < loop.taken().size(); ++i) EXPECT_EQ(loop.taken()[i], i);
}

TEST(InterleavedDrain, DrivingSamplesTakenInARowOverflowTheRecordedHistory) {
  // GIVEN the same loop and history
  FastLoop loop(4, 200);
  // WHEN the recorded stream is taken only once per wake-up, after every driving sample
  std::uint64_t driving = 0;
  while (loop.take_driving()) ++driving;
  loop.drain_recorded();
  // THEN the history kept only the last 4 records: what the interleaving prevents
  EXPECT_EQ(driving, 200U);
  EXPECT_EQ(loop.overwritten(), 196U);
  EXPECT_EQ(loop.taken(), (std::vector<std::uint64_t>{196, 197, 198, 199}));
}

TEST(InterleavedDrain, WithoutADrivingSampleTheRecordedAreTakenOnce) {
  // GIVEN no driving sample pending
  int recorded_passes = 0;
  // WHEN drained
  const std::uint64_t driving =
      drain_interleaved([&recorded_passes] { ++recorded_passes; }, [] { return false; });
  // THEN the recorded streams were taken once and no driving sample counted
  EXPECT_EQ(driving, 0U);
  EXPECT_EQ(recorded_passes, 1);
}

}  // namespace
}  // namespace heli::runtime
