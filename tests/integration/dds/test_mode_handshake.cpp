// integration.dds.mode_handshake: runtime::acknowledge_arm, the service side of the arm
// handshake (the supervisor sends mode=run only once every service reports armed). One process,
// shm profile, domain 117: a latched mode writer (the supervisor's), a ModeFollower and a
// heartbeat publisher (a service's), and a heartbeat reader that sees what the supervisor sees.
// Only states and counts are asserted; waits are safety timeouts.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include "dds_test.hpp"
#include "heli/dds/codes.hpp"
#include "heli/dds/conversions.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/topics.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/runtime/heartbeat.hpp"
#include "heli/runtime/mode_follower.hpp"

namespace heli::runtime {
namespace {

constexpr int kDomain = 117;
constexpr std::uint32_t kRunId = 7;
constexpr std::chrono::seconds kSafetyTimeout{10};

bool wait_until(const std::function<bool()>& pred) {
  return test::wait_until(pred, kSafetyTimeout);
}

/// The supervisor's mode writer and heartbeat reader, and one service's follower and heartbeat.
struct Handshake : ::testing::Test {
  dds::Participant p{test::participant_options("shm", kDomain)};
  dds::WaitSet ws;
  ModeWriter mode_writer{p, dds::kTopicModeCommand, dds::kQosLatched};
  HeartbeatReader beats{p, heartbeat_topic(dds::ServiceId::kPlant), dds::kQosHeartbeat};
  HeartbeatPublisher hb{p, dds::ServiceId::kPlant};
  ModeFollower mode{p, ws, kRunId};
  std::uint64_t seq = 0;

  void SetUp() override {
    ASSERT_TRUE(
        wait_until([&] { return mode_writer.matched() >= 1 && hb.writer().matched() >= 1; }));
  }

  void send(dds::Mode m, std::uint32_t run_id) {
    msg::ModeCommand cmd;
    cmd.mode(static_cast<std::uint8_t>(m));
    cmd.clock(static_cast<std::uint8_t>(dds::ClockMode::kRealtime));
    cmd.run_id(run_id);
    dds::stamp(cmd, ++seq);
    ASSERT_TRUE(mode_writer.write(cmd));
  }

  /// Polls the follower until it has taken `n` commands of any run (valid or not), then
  /// acknowledges as a service's lifecycle() does.
  void deliver(std::uint64_t commands, bool inputs_matched = true) {
    ASSERT_TRUE(wait_until([&] {
      mode.poll();
      return mode.reader().taken() >= commands;
    }));
    acknowledge_arm(mode, hb, inputs_matched);
  }

  /// The newest heartbeat state the supervisor side has received, or -1 when none.
  int last_beat_state() {
    msg::Heartbeat h;
    int state = -1;
    while (beats.take_next(h)) state = h.state();
    return state;
  }
};

TEST_F(Handshake, GivenReadyService_WhenArmOfItsRunArrives_ThenArmedIsPublishedAtOnce) {
  // GIVEN a service in state ready
  hb.set_state(dds::ServiceState::kReady);
  // WHEN mode=arm of its run arrives and it acknowledges
  send(dds::Mode::kArm, kRunId);
  deliver(1);
  // THEN its state is armed, and a heartbeat saying so reached the supervisor's reader
  EXPECT_EQ(hb.state(), dds::ServiceState::kArmed);
  int seen = -1;
  ASSERT_TRUE(wait_until([&] {
    const int s = last_beat_state();
    if (s >= 0) seen = s;
    return seen == static_cast<int>(dds::ServiceState::kArmed);
  }));
  EXPECT_EQ(hb.published(), 1u);
}

TEST_F(Handshake, GivenReadyService_WhenArmOfAnotherRunArrives_ThenStaysReadyAndPublishesNothing) {
  // GIVEN a service in state ready
  hb.set_state(dds::ServiceState::kReady);
  // WHEN mode=arm of another run arrives
  send(dds::Mode::kArm, kRunId + 1);
  deliver(1);
  // THEN it ignored it: still ready, nothing published, the command counted as another run's
  EXPECT_EQ(hb.state(), dds::ServiceState::kReady);
  EXPECT_EQ(hb.published(), 0u);
  EXPECT_EQ(mode.other_run(), 1u);
}

TEST_F(Handshake, GivenServiceNotYetReady_WhenArmArrives_ThenStateUntouched) {
  // GIVEN a service still starting (state starting, the publisher's initial state)
  ASSERT_EQ(hb.state(), dds::ServiceState::kStarting);
  // WHEN arm arrives
  send(dds::Mode::kArm, kRunId);
  deliver(1);
  // THEN acknowledging does nothing: only a ready service can become armed
  EXPECT_EQ(hb.state(), dds::ServiceState::kStarting);
  EXPECT_EQ(hb.published(), 0u);
}

TEST_F(Handshake, GivenArmedService_WhenAcknowledgedAgain_ThenPublishesOnlyOnce) {
  // GIVEN a service that acknowledged arm
  hb.set_state(dds::ServiceState::kReady);
  send(dds::Mode::kArm, kRunId);
  deliver(1);
  ASSERT_EQ(hb.state(), dds::ServiceState::kArmed);
  // WHEN its lifecycle acknowledges on every further pass
  for (int i = 0; i < 5; ++i) acknowledge_arm(mode, hb, true);
  // THEN the state change was published once, not per pass
  EXPECT_EQ(hb.published(), 1u);
}

TEST_F(Handshake, GivenReadyServiceWhoseInputsAreNotMatched_WhenArmArrives_ThenStaysReady) {
  // GIVEN a ready service whose loop inputs have no writer yet
  hb.set_state(dds::ServiceState::kReady);
  // WHEN arm of its run arrives
  send(dds::Mode::kArm, kRunId);
  deliver(1, /*inputs_matched=*/false);
  // THEN it does not report armed: the supervisor would otherwise run a loop it cannot close
  EXPECT_EQ(hb.state(), dds::ServiceState::kReady);
  EXPECT_EQ(hb.published(), 0u);
  // AND once the inputs match, the next pass arms it
  acknowledge_arm(mode, hb, true);
  EXPECT_EQ(hb.state(), dds::ServiceState::kArmed);
}

}  // namespace
}  // namespace heli::runtime
