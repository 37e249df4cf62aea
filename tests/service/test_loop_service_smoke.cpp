// service.loop_smoke: each loop service (plant, sensors, controller) alone starts, announces
// itself (heartbeat, state ready) and stops cleanly on SIGTERM (exit 0, no Fast DDS file left
// in /dev/shm). One case per service, each on its own DDS domain (130-132).
#include <gtest/gtest.h>

#include "smoke.hpp"

namespace heli::test {
namespace {

struct LoopService {
  const char* binary;
  dds::ServiceId id;
  int domain;
};

class LoopServiceSmoke : public ::testing::TestWithParam<LoopService> {};

TEST_P(LoopServiceSmoke, GivenServiceStarted_WhenSigterm_ThenHeartbeatSeenExitZeroAndNoShmLeft) {
  const LoopService& s = GetParam();
  // GIVEN the service started on its own domain with the paper scenario and no other service
  // WHEN its heartbeat has been seen and it then gets SIGTERM
  const SmokeResult r = run_smoke(s.binary, s.id, s.domain);
  // THEN it announced itself as ready, exited 0 and left no shared-memory files behind
  expect_clean_smoke(r, s.id);
}

INSTANTIATE_TEST_SUITE_P(
    Services, LoopServiceSmoke,
    ::testing::Values(LoopService{"heli-plant", dds::ServiceId::kPlant, 130},
                      LoopService{"heli-sensors", dds::ServiceId::kSensors, 131},
                      LoopService{"heli-controller", dds::ServiceId::kController, 132}),
    [](const ::testing::TestParamInfo<LoopService>& p) {
      return std::string(p.param.binary).substr(5);  // "heli-plant"
    });

}  // namespace
}  // namespace heli::test
