// integration.dds.pubsub: two processes over Fast DDS. The test binary re-executes itself
// (posix_spawn of /proc/self/exe with --child-publish) as the publisher; the parent subscribes.
// Asserts counts and orderings only, never timing. Domain ids: 110 udp_loopback, 111 shm,
// 112 the SIGTERM clean-stop case.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "dds_test.hpp"
#include "heli/dds/conversions.hpp"
#include "heli/dds/endpoint.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/topics.hpp"
#include "heli/dds/wait_set.hpp"
#include "plant_statePubSubTypes.h"
#include "process.hpp"

extern char** environ;

namespace heli::dds {
namespace {

using PlantWriter = Writer<msg::PlantState, msg::PlantStatePubSubType>;
using PlantReader = Reader<msg::PlantState, msg::PlantStatePubSubType>;

const std::string kProfilesFile = std::string(HELI_DEPLOY_DIR) + "/dds/profiles.xml";
constexpr int kSamples = 200;  // published by the child, at kPlantStateRateHz
// Of those, the parent must see at least this many. The loop profile is KEEP_LAST 1: a parent
// descheduled for a millisecond loses the overwritten samples (137 of 200 seen on a loaded
// 2-core machine), so the bound proves delivery and order, not a loss rate.
constexpr int kMinReceived = 20;
constexpr double kDtS = 1.0 / kPlantStateRateHz;
// Safety nets only (a broken run fails instead of hanging); nothing asserts on time.
constexpr auto kMatchTimeout = std::chrono::seconds(20);
constexpr auto kLingerTimeout = std::chrono::seconds(20);
constexpr auto kReceiveTimeout = std::chrono::seconds(30);
constexpr double kWaitSliceS = 0.1;
constexpr double kReadyRepeatS = 0.01;
// The stream is over when the last sample was seen or nothing came for this many wait slices
// (the last best-effort samples may be lost).
constexpr int kIdleSlicesAfterStream = 10;

// Child exit codes.
constexpr int kChildOk = 0;
constexpr int kChildNoMatch = 2;
constexpr int kChildBadArgs = 3;
constexpr int kChildError = 4;

ParticipantOptions options(const std::string& profile, int domain) {
  ParticipantOptions o;
  o.profiles_file = kProfilesFile;
  o.profile = profile;
  o.domain_id = domain;
  return o;
}

using heli::test::dds_shm_files;
using heli::test::new_files;

// --- Child side ----------------------------------------------------------------------------------

using heli::test::wait_until;

// Publishes kSamples PlantStates at 1 kHz once a reader has matched, then stays until the
// reader has gone, so that nothing is torn down under the parent's feet.
int child_publish(const std::string& profile, int domain) {
  Participant p(options(profile, domain));
  PlantWriter w(p, kTopicPlantState, kQosLoopStream, deadline_for_rate(kPlantStateRateHz));
  if (!wait_until([&] { return w.matched() > 0; }, kMatchTimeout)) {
    std::fprintf(stderr, "child: no reader matched on %s\n", profile.c_str());
    return kChildNoMatch;
  }
  model::StateVector x = model::zero_state();
  msg::PlantState m;
  auto next = std::chrono::steady_clock::now();
  for (int i = 1; i <= kSamples; ++i) {
    const auto k = static_cast<std::uint64_t>(i);
    x(model::kPos) = 0.01 * i;
    PlantExtras e;
    e.sim_time_s = kDtS * i;
    e.step = k;
    to_msg(x, e, m);
    stamp(m, k);
    w.write(m);
    next += std::chrono::microseconds(1000);
    std::this_thread::sleep_until(next);
  }
  wait_until([&] { return w.matched() == 0; }, kLingerTimeout);
  return w.written() == static_cast<std::uint64_t>(kSamples) ? kChildOk : kChildError;
}

// Waits on a WaitSet with SIGTERM/SIGINT routed to it by StopSignals; exits cleanly on the
// signal (entities deleted, so no /dev/shm leftovers).
int child_wait_for_signal(const std::string& profile, int domain) {
  WaitSet ws;
  StopSignals signals(ws);  // before the participant: DDS threads inherit the blocked mask
  Participant p(options(profile, domain));
  PlantWriter w(p, kTopicPlantState, kQosLoopStream);
  PlantReader r(p, kTopicAttitudeReference, kQosLoopStream);
  (void)r;
  // Announce readiness through DDS, repeatedly: matching is not symmetric (this writer can see
  // the reader before the reader has matched this writer), and a best-effort sample sent in
  // between is simply lost.
  if (!wait_until([&] { return w.matched() > 0; }, kMatchTimeout)) {
    return kChildNoMatch;
  }
  msg::PlantState m;
  to_msg(model::zero_state(), PlantExtras{}, m);
  const auto end = std::chrono::steady_clock::now() + kLingerTimeout;
  std::uint64_t seq = 0;
  while (std::chrono::steady_clock::now() < end) {
    stamp(m, ++seq);
    w.write(m);
    if (ws.wait(kReadyRepeatS) == WaitResult::kStopped) {
      return signals.received() == SIGTERM ? kChildOk : kChildError;
    }
  }
  return kChildError;
}

// --- Parent side ---------------------------------------------------------------------------------

pid_t spawn_child(const std::string& mode, const std::string& profile, int domain) {
  const std::string domain_s = std::to_string(domain);
  std::vector<std::string> args{"/proc/self/exe", mode, profile, domain_s};
  std::vector<char*> argv;
  for (std::string& a : args) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), environ) != 0) {
    return -1;
  }
  return pid;
}

int wait_child(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) {
    return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

struct Received {
  std::vector<std::uint64_t> seq;
  std::vector<std::int64_t> stamp_ns;
  std::vector<double> sim_time_s;
  std::vector<std::uint64_t> step;
  std::uint64_t invalid{0};
  std::int64_t parent_start_ns{0};
  std::int64_t parent_end_ns{0};
  int child_exit{-1};
};

// Subscribes, spawns the publishing child, takes every sample until the last one (or the
// safety timeout), then deletes the reader (the child sees it unmatch and exits) and reaps it.
Received receive_from_child(const std::string& profile, int domain) {
  Received got;
  got.parent_start_ns = steady_now_ns();
  pid_t child = -1;
  {
    Participant p(options(profile, domain));
    PlantReader r(p, kTopicPlantState, kQosLoopStream, deadline_for_rate(kPlantStateRateHz));
    WaitSet ws;  // declared after the reader: destroyed (detached) first
    ws.attach(r);
    child = spawn_child("--child-publish", profile, domain);
    if (child <= 0) {
      ADD_FAILURE() << "posix_spawn failed";
      return got;
    }
    msg::PlantState m;
    const auto end = std::chrono::steady_clock::now() + kReceiveTimeout;
    bool last_seen = false;
    int idle_slices = 0;  // consecutive empty waits once the stream has started
    while (!last_seen && idle_slices < kIdleSlicesAfterStream &&
           std::chrono::steady_clock::now() < end) {
      if (ws.wait(kWaitSliceS) == WaitResult::kTimeout && !got.seq.empty()) {
        ++idle_slices;
      } else {
        idle_slices = 0;
      }
      while (r.take_next(m)) {
        if (!validate(m).ok()) {
          ++got.invalid;
          continue;
        }
        got.seq.push_back(m.seq());
        got.stamp_ns.push_back(m.stamp_ns());
        got.sim_time_s.push_back(m.sim_time_s());
        got.step.push_back(m.step());
        last_seen = m.seq() == static_cast<std::uint64_t>(kSamples);
      }
    }
    got.parent_end_ns = steady_now_ns();
  }
  got.child_exit = wait_child(child);
  return got;
}

void check_stream(const Received& got) {
  // THEN at least kMinReceived samples arrived, all valid, seq strictly increasing, each with
  // step == seq and sim_time_s == seq * dt, stamps ordered and inside the parent's run
  ASSERT_GE(got.seq.size(), static_cast<std::size_t>(kMinReceived));
  EXPECT_EQ(got.invalid, 0U);
  for (std::size_t i = 0; i < got.seq.size(); ++i) {
    EXPECT_GE(got.seq[i], 1U);
    EXPECT_LE(got.seq[i], static_cast<std::uint64_t>(kSamples));
    EXPECT_EQ(got.step[i], got.seq[i]);
    EXPECT_EQ(got.sim_time_s[i], kDtS * static_cast<double>(got.seq[i]));
    EXPECT_GT(got.stamp_ns[i], got.parent_start_ns);
    EXPECT_LE(got.stamp_ns[i], got.parent_end_ns);
    if (i > 0) {
      EXPECT_GT(got.seq[i], got.seq[i - 1]) << "at " << i;
      EXPECT_GE(got.stamp_ns[i], got.stamp_ns[i - 1]) << "at " << i;
    }
  }
}

}  // namespace
}  // namespace heli::dds

namespace heli::dds {
namespace {

void run_pubsub(const std::string& profile, int domain) {
  // GIVEN the DDS files in /dev/shm before the run
  const std::set<std::string> before = dds_shm_files();
  // WHEN a child process publishes 200 PlantStates at 1 kHz and this process subscribes
  const Received got = receive_from_child(profile, domain);
  // THEN the child exited cleanly and the stream is complete enough and ordered
  EXPECT_EQ(got.child_exit, kChildOk);
  check_stream(got);
  // AND no new fastrtps_* / fast_datasharing_* file is left once both have exited
  const std::vector<std::string> left = new_files(before, dds_shm_files());
  EXPECT_TRUE(left.empty()) << "left in /dev/shm: " << (left.empty() ? "" : left.front()) << " and "
                            << (left.empty() ? 0 : left.size() - 1) << " more";
  std::printf("[ profile %s ] received %zu of %d\n", profile.c_str(), got.seq.size(), kSamples);
}

TEST(PubSub, GivenUdpLoopbackProfile_WhenChildPublishes200_ThenParentReceivesInOrder) {
  run_pubsub(kProfileUdpLoopback, 110);
}

TEST(PubSub, GivenShmProfile_WhenChildPublishes200_ThenParentReceivesInOrder) {
  run_pubsub(kProfileShm, 111);
}

TEST(PubSub, GivenChildWaiting_WhenSigterm_ThenStopsCleanlyWithoutShmLeftovers) {
  // GIVEN the /dev/shm DDS files before, and a child waiting on its WaitSet on SHM
  constexpr int kDomain = 112;
  const std::set<std::string> before = dds_shm_files();
  int child_exit = -1;
  std::size_t ready_samples = 0;
  {
    Participant p(options(kProfileShm, kDomain));
    PlantReader r(p, kTopicPlantState, kQosLoopStream);
    const pid_t child = spawn_child("--child-wait", kProfileShm, kDomain);
    ASSERT_GT(child, 0);
    // The child announces readiness with samples (it has blocked the signals by then).
    msg::PlantState m;
    const auto end = std::chrono::steady_clock::now() + kReceiveTimeout;
    while (ready_samples == 0 && std::chrono::steady_clock::now() < end) {
      if (r.take_next(m)) {
        ++ready_samples;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    // WHEN SIGTERM is sent
    kill(child, SIGTERM);
    child_exit = wait_child(child);
  }
  // THEN the child saw the signal through StopSignals -> WaitSet and exited 0, leaving no files
  EXPECT_EQ(ready_samples, 1U);  // the loop stops at the first
  EXPECT_EQ(child_exit, kChildOk);
  const std::vector<std::string> left = new_files(before, dds_shm_files());
  EXPECT_TRUE(left.empty()) << "left in /dev/shm: " << (left.empty() ? "" : left.front());
}

}  // namespace
}  // namespace heli::dds

// Own main: the same binary is the parent (GoogleTest) or, with --child-*, the child process.
int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]).rfind("--child-", 0) == 0) {
    if (argc != 4) {
      return heli::dds::kChildBadArgs;
    }
    const std::string mode = argv[1];
    const std::string profile = argv[2];
    const int domain = std::atoi(argv[3]);
    try {
      if (mode == "--child-publish") {
        return heli::dds::child_publish(profile, domain);
      }
      if (mode == "--child-wait") {
        return heli::dds::child_wait_for_signal(profile, domain);
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "child: %s\n", e.what());
      return heli::dds::kChildError;
    }
    return heli::dds::kChildBadArgs;
  }
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
