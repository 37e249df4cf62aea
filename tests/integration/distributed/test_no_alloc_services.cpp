// integration.distributed.no_alloc_services: every service's loop allocates nothing after
// start-up. heli-launch runs the four services in lockstep and in realtime (domains 145, 146);
// each links the counting operator new (heli_alloc_counter) and its loop probe reports the
// heap allocations made on the loop thread between the end of its warm-up and its last loop
// iteration (cost.allocations_after_warmup_loop_thread in <service>.stats.json).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "launch_process.hpp"

namespace heli::test {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = kDeploy + "/scenarios/bench_hover_1000hz.yaml";
/// [s] simulated: 2000 steps, far more loop iterations than the probe's 100-iteration warm-up.
constexpr const char* kDuration = "2";
constexpr std::uint64_t kMinIterationsAfterWarmup = 1000;

void expect_no_loop_allocations(const std::string& mode, const std::string& domain,
                                const std::string& profile, const std::string& security) {
  // GIVEN the four services on the benchmark scenario over the profile's transport, at the
  // DDS-Security level given
  const fs::path out = fs::path(testing::TempDir()) / ("no_alloc_" + mode + "_" + profile);
  fs::remove_all(out);
  // WHEN a 2 s run completes
  const int rc = run_launch(
      {"--scenario", kScenario, "--mode", mode, "--duration", kDuration, "--domain", domain,
       "--profile", profile, "--security", security, "--out", out.string(), "--no-plots"},
      out.string() + ".txt");
  ASSERT_EQ(rc, 0) << slurp(out.string() + ".txt") << slurp(out / "supervisor.log");
  // THEN every service's loop ran well past its warm-up without a single heap allocation
  for (const char* svc : {"plant", "sensors", "controller", "supervisor"}) {
    const nlohmann::json cost =
        nlohmann::json::parse(slurp(out / (std::string(svc) + ".stats.json"))).at("cost");
    ASSERT_TRUE(cost.at("measured").get<bool>()) << mode << " " << svc;
    EXPECT_GE(cost.at("iterations_after_warmup").get<std::uint64_t>(), kMinIterationsAfterWarmup)
        << mode << " " << svc;
    EXPECT_EQ(cost.at("allocations_after_warmup_loop_thread").get<std::int64_t>(), 0)
        << mode << " " << profile << " " << svc << ": " << cost.dump();
  }
}

TEST(NoAllocServices, GivenLockstepRun_WhenComplete_ThenNoServiceLoopAllocated) {
  expect_no_loop_allocations("lockstep", "145", "shm", "auth");
}

TEST(NoAllocServices, GivenRealtimeRun_WhenComplete_ThenNoServiceLoopAllocated) {
  expect_no_loop_allocations("realtime", "146", "shm", "auth");
}

TEST(NoAllocServices, GivenLockstepRunOverUdpLoopback_WhenComplete_ThenNoServiceLoopAllocated) {
  expect_no_loop_allocations("lockstep", "168", "udp_loopback", "auth");
}

}  // namespace
}  // namespace heli::test
