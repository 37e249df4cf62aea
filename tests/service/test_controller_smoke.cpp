// service.controller.smoke: heli-controller starts, announces itself (heartbeat, state ready),
// stops cleanly on SIGTERM (exit 0, no Fast DDS file left in /dev/shm). DDS domain 132.
#include <gtest/gtest.h>

#include "smoke.hpp"

namespace heli::test {
namespace {

constexpr int kDomain = 132;

TEST(ControllerSmoke, GivenControllerStarted_WhenSigterm_ThenHeartbeatSeenExitZeroAndNoShmLeft) {
  // GIVEN heli-controller started on its own domain with the paper scenario and no other service
  // WHEN its heartbeat has been seen and it then gets SIGTERM
  const SmokeResult r = run_smoke("heli-controller", dds::ServiceId::kController, kDomain);
  // THEN it announced itself as ready, exited 0 and left no shared-memory files behind
  expect_clean_smoke(r, dds::ServiceId::kController);
}

}  // namespace
}  // namespace heli::test
