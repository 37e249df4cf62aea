// service.plant.smoke: heli-plant starts, announces itself (heartbeat, state ready), stops cleanly
// on SIGTERM (exit 0, no Fast DDS file left in /dev/shm). DDS domain 130.
#include <gtest/gtest.h>

#include "smoke.hpp"

namespace heli::test {
namespace {

constexpr int kDomain = 130;

TEST(PlantSmoke, GivenPlantStarted_WhenSigterm_ThenHeartbeatSeenExitZeroAndNoShmLeft) {
  // GIVEN heli-plant started on its own domain with the paper scenario and no other service
  // WHEN its heartbeat has been seen and it then gets SIGTERM
  const SmokeResult r = run_smoke("heli-plant", dds::ServiceId::kPlant, kDomain);
  // THEN it announced itself as ready, exited 0 and left no shared-memory files behind
  expect_clean_smoke(r, dds::ServiceId::kPlant);
}

}  // namespace
}  // namespace heli::test
