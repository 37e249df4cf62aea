#pragma once
// The smoke test of one service binary: start it, see its heartbeat (service id, state ready) on
// a test participant, SIGTERM it, expect exit 0 and no Fast DDS file left behind in /dev/shm.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdint>
#include <string>

#include "heli/dds/codes.hpp"
#include "heli/dds/conversions.hpp"
#include "heli/dds/topics.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/runtime/heartbeat.hpp"
#include "service_process.hpp"

namespace heli::test {

struct SmokeResult {
  bool spawned{false};
  bool heartbeat_seen{false};  ///< a valid heartbeat of the right service
  std::uint8_t service{255};   ///< its service id
  std::uint8_t state{255};     ///< its state
  int exit_code{-2};           ///< after SIGTERM
  std::vector<std::string> leftover_shm;
};

// Safety nets only (nothing asserts on time): discovery on a loaded CI machine can be slow.
constexpr auto kHeartbeatTimeout = std::chrono::seconds(30);
constexpr auto kExitTimeout = std::chrono::seconds(30);
constexpr double kWaitSliceS = 0.1;

inline SmokeResult run_smoke(const std::string& binary, dds::ServiceId id, int domain) {
  SmokeResult r;
  const std::set<std::string> before = dds_shm_files();
  {
    dds::WaitSet ws;
    dds::Participant p(test_participant(domain));
    runtime::HeartbeatReader reader(p, runtime::heartbeat_topic(id), dds::kQosHeartbeat);
    ws.attach(reader);
    const pid_t pid = spawn_process(service_binary(binary), service_args(domain));
    r.spawned = pid > 0;
    if (!r.spawned) return r;
    msg::Heartbeat hb;
    const auto end = std::chrono::steady_clock::now() + kHeartbeatTimeout;
    while (!r.heartbeat_seen && std::chrono::steady_clock::now() < end) {
      ws.wait(kWaitSliceS);
      while (reader.take_next(hb)) {
        if (dds::validate(hb).ok() && hb.service() == static_cast<std::uint8_t>(id)) {
          r.heartbeat_seen = true;
          r.service = hb.service();
          r.state = hb.state();
        }
      }
    }
    kill(pid, SIGTERM);
    r.exit_code = wait_process(pid, kExitTimeout);
  }  // the test participant is deleted here, before the /dev/shm comparison
  r.leftover_shm = new_files(before, dds_shm_files());
  return r;
}

/// THEN part shared by the smoke tests: the service announced itself as ready, exited 0 on
/// SIGTERM and left no shared-memory files behind.
inline void expect_clean_smoke(const SmokeResult& r, dds::ServiceId id) {
  ASSERT_TRUE(r.spawned);
  EXPECT_TRUE(r.heartbeat_seen);
  EXPECT_EQ(r.service, static_cast<std::uint8_t>(id));
  EXPECT_EQ(r.state, static_cast<std::uint8_t>(dds::ServiceState::kReady));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.leftover_shm.empty())
      << "first leftover: " << (r.leftover_shm.empty() ? "" : r.leftover_shm.front());
}

}  // namespace heli::test
