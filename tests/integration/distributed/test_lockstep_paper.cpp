// integration.distributed.lockstep_paper: heli-launch --mode lockstep on the paper scenario (four
// processes over DDS, domain 141) must reproduce heli-sim's run of the same scenario: exit 0, every
// row recorded, and every per-channel metric of summary.json equal within kTolerance. The same
// holds with the cascaded PID baseline in the controller service (domain 145).
//
// Why equality is expected: in lockstep each service calls the same library functions in the same
// order as sim::ClosedLoop (trim, sensor suite with the same seed, ADRC reset from the first
// measurement, step k's disturbance computed once, t_k = k * dt), and the messages carry the
// doubles unchanged. Measured: the two timeseries.csv are byte-identical, so the tightest
// tolerance holds: kTolerance = 0 (exact equality, tighter than the 1e-6), and the CSVs
// are compared byte for byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "launch_process.hpp"

namespace heli::test {
namespace {

const std::string kScenario = kDeploy + "/scenarios/paper.yaml";
constexpr const char* kDomain = "141";
constexpr double kTolerance = 0.0;
constexpr const char* kChannels[] = {"roll", "pitch", "yaw"};

nlohmann::json load(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// Compares two JSON values recursively: numbers within kTolerance, everything else equal.
// Returns the number of mismatches, each reported with its path.
int compare(const nlohmann::json& a, const nlohmann::json& b, const std::string& path) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>();
    const double y = b.get<double>();
    const double tol = kTolerance * std::max(1.0, std::abs(x));
    if (!(std::abs(x - y) <= tol) && !(std::isnan(x) && std::isnan(y))) {
      ADD_FAILURE() << path << ": heli-sim " << x << ", distributed " << y;
      return 1;
    }
    return 0;
  }
  if (a.type() != b.type() || a.size() != b.size()) {
    ADD_FAILURE() << path << ": heli-sim " << a.dump() << ", distributed " << b.dump();
    return 1;
  }
  int n = 0;
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!b.contains(it.key())) {
        ADD_FAILURE() << path << "." << it.key() << " missing";
        ++n;
        continue;
      }
      n += compare(it.value(), b.at(it.key()), path + "." + it.key());
    }
  } else if (a.is_array()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      n += compare(a[i], b[i], path + "[" + std::to_string(i) + "]");
    }
  } else if (a != b) {
    ADD_FAILURE() << path << ": heli-sim " << a.dump() << ", distributed " << b.dump();
    ++n;
  }
  return n;
}

TEST(DistributedLockstep, GivenPaperScenario_WhenRunAsFourProcesses_ThenMetricsEqualHeliSim) {
  // GIVEN the paper scenario run in one process by heli-sim
  const auto dir =
      std::filesystem::temp_directory_path() / ("heli_lockstep_paper_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto sim_out = dir / "sim";
  const auto dist_out = dir / "distributed";
  ASSERT_EQ(run_program(kBin + "/heli-sim",
                        {"--scenario", kScenario, "--out", sim_out.string(), "--no-plots", "-q"},
                        dir / "sim.txt"),
            0)
      << slurp(dir / "sim.txt");

  // WHEN heli-launch runs it in lockstep as four processes
  const int code = run_program(kBin + "/heli-launch",
                               {"--scenario", kScenario, "--mode", "lockstep", "--domain", kDomain,
                                "--out", dist_out.string(), "--no-plots"},
                               dir / "launch.txt");

  // THEN it succeeds, every row was recorded, and the per-channel metrics equal heli-sim's
  ASSERT_EQ(code, 0) << slurp(dir / "launch.txt") << slurp(dist_out / "supervisor.log");
  const nlohmann::json sim = load(sim_out / "summary.json");
  const nlohmann::json dist = load(dist_out / "summary.json");
  EXPECT_EQ(dist.at("status"), "completed");
  EXPECT_EQ(dist.at("steps"), sim.at("steps"));
  EXPECT_EQ(dist.at("timing").at("incomplete_rows"), 0);
  EXPECT_EQ(dist.at("sensor_dropouts"), sim.at("sensor_dropouts"));
  EXPECT_EQ(dist.at("rejected_controller_inputs"), sim.at("rejected_controller_inputs"));
  int mismatches = 0;
  for (const char* ch : kChannels) mismatches += compare(sim.at(ch), dist.at(ch), ch);
  mismatches += compare(sim.at("criteria"), dist.at("criteria"), "criteria");
  EXPECT_EQ(mismatches, 0);
  EXPECT_TRUE(slurp(sim_out / "timeseries.csv") == slurp(dist_out / "timeseries.csv"))
      << "timeseries.csv differs from heli-sim's";
  // ... and the heartbeat topics were recorded too, from every service
  const std::string beats = slurp(dist_out / "heartbeats.csv");
  EXPECT_EQ(beats.rfind("t_s,service,seq,state,", 0), 0U) << beats.substr(0, 200);
  for (const char* svc : {"plant", "sensors", "controller"}) {
    EXPECT_TRUE(contains(beats, std::string(",") + svc + ",")) << svc << " has no heartbeat row";
  }
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

TEST(DistributedLockstep, GivenPidPreset_WhenRunAsFourProcesses_ThenTimeseriesEqualsHeliSim) {
  // GIVEN the paper scenario flown by the cascaded PID baseline in one process
  const auto dir =
      std::filesystem::temp_directory_path() / ("heli_lockstep_pid_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto sim_out = dir / "sim";
  const auto dist_out = dir / "distributed";
  const int sim_code = run_program(
      kBin + "/heli-sim",
      {"--scenario", kScenario, "--preset", "pid", "--out", sim_out.string(), "--no-plots", "-q"},
      dir / "sim.txt");
  // WHEN heli-launch runs it with the same preset in the controller service
  const int code = run_program(kBin + "/heli-launch",
                               {"--scenario", kScenario, "--preset", "pid", "--mode", "lockstep",
                                "--domain", "145", "--out", dist_out.string(), "--no-plots"},
                               dir / "launch.txt");
  // THEN both end alike (the PID misses some of the paper's criteria: exit 3 for both), the
  // controller said it flew the PID, and the recordings are byte-identical
  EXPECT_EQ(code, sim_code) << slurp(dir / "launch.txt") << slurp(dist_out / "supervisor.log");
  EXPECT_TRUE(contains(slurp(dist_out / "controller.log"), "cascaded_pid preset 'pid'"));
  const nlohmann::json dist = load(dist_out / "summary.json");
  EXPECT_EQ(dist.at("status"), "completed");
  EXPECT_EQ(dist.at("preset"), "pid");
  EXPECT_TRUE(slurp(sim_out / "timeseries.csv") == slurp(dist_out / "timeseries.csv"))
      << "timeseries.csv differs from heli-sim's";
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace heli::test
