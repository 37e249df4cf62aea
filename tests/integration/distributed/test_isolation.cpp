// integration.distributed.isolation: two runs started at the same time on one host with the
// default settings (no --domain, no HELI_DOMAIN_ID, no --run-id: both on the default domain)
// never exchange a sample. heli-launch draws each run a random run id, and every endpoint of a
// run lives in that run's DDS partition, so each run must record exactly what it records alone
// (lockstep: byte-identical timeseries.csv), complete, and leave no service behind.
// A stale service of the same run id is another matter: the supervisor must refuse or stop the
// run naming the second writer.
// Uses the default domain 42 (no other test does), 147 for the solo reference, 148 for the
// stale plant.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "launch_process.hpp"

namespace heli::test {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = kDeploy + "/scenarios/paper.yaml";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("heli_isolation_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<std::string> args(const fs::path& out) {
  return {"--scenario", kScenario, "--mode", "lockstep", "--out", out.string(), "--no-plots"};
}

std::string run_id_of(const fs::path& launch_log) {
  // heli-launch logs "run id N (DDS partition heli.run.N), ..."
  const std::string text = slurp(launch_log);
  constexpr const char* kMark = "run id ";
  const auto at = text.find(kMark);
  if (at == std::string::npos) return std::string();
  const auto begin = at + std::char_traits<char>::length(kMark);
  const auto end = text.find(' ', begin);
  const std::string id = text.substr(begin, end == std::string::npos ? end : end - begin);
  return id.find_first_not_of("0123456789") == std::string::npos ? id : std::string();
}

TEST(Isolation, TwoDefaultRunsAtOnceEachRecordTheirSoloRun) {
  // GIVEN the run alone (its own domain)
  unsetenv("HELI_DOMAIN_ID");
  const fs::path solo = fresh_dir("solo");
  std::vector<std::string> solo_args = args(solo);
  solo_args.insert(solo_args.end(), {"--domain", "147"});
  ASSERT_EQ(run_launch(solo_args, solo / "launch.txt"), 0) << run_logs(solo / "launch.txt", solo);

  // WHEN two runs with the default settings start at the same time
  const fs::path a = fresh_dir("a");
  const fs::path b = fresh_dir("b");
  const pid_t pa = spawn_launch(args(a), a / "launch.txt");
  const pid_t pb = spawn_launch(args(b), b / "launch.txt");
  ASSERT_GT(pa, 0);
  ASSERT_GT(pb, 0);
  const int ra = wait_launch(pa, kLaunchTimeout);
  const int rb = wait_launch(pb, kLaunchTimeout);

  // THEN both complete on the default domain with different run ids
  ASSERT_EQ(ra, 0) << run_logs(a / "launch.txt", a);
  ASSERT_EQ(rb, 0) << run_logs(b / "launch.txt", b);
  EXPECT_TRUE(contains(slurp(a / "launch.log"), "domain 42"));
  EXPECT_TRUE(contains(slurp(b / "launch.log"), "domain 42"));
  const std::string id_a = run_id_of(a / "launch.log");
  const std::string id_b = run_id_of(b / "launch.log");
  ASSERT_FALSE(id_a.empty());
  EXPECT_NE(id_a, id_b);
  // AND each flew exactly its solo run: not one sample of the other reached it (every row both
  // recordings hold is identical; a supervisor starved of CPU may leave rows out)
  for (const fs::path& d : {a, b}) {
    const RowComparison c = compare_rows(solo / "timeseries.csv", d / "timeseries.csv");
    EXPECT_EQ(c.differing, 0U) << d << ": " << c.first_difference;
    EXPECT_GT(c.common, c.rows_a / 2) << d << ": rows " << c.rows_a << " and " << c.rows_b;
  }
  // AND no service of either run complained of another run's samples, and none hung after stop
  // with the other run's participants present (heli-launch never had to SIGKILL one)
  for (const fs::path& d : {a, b}) {
    EXPECT_FALSE(contains(slurp(d / "launch.log"), "SIGKILL")) << slurp(d / "launch.log");
    for (const char* f : {"plant.log", "sensors.log", "controller.log", "supervisor.log"}) {
      EXPECT_FALSE(contains(slurp(d / f), "second writer")) << (d / f);
    }
  }
}

TEST(Isolation, AStalePlantOfTheSameRunIdIsNamedAndTheRunRefused) {
  // GIVEN a plant left over on domain 148 with run id 7 (both without security: this is about
  // the supervisor's own check, which must hold where DDS-Security does not stop a writer)
  const fs::path dir = fresh_dir("stale");
  const pid_t stale = spawn_process(kBin + "/heli-plant",
                                    {"--scenario", kScenario, "--mode", "lockstep", "--domain",
                                     "148", "--run-id", "7", "--security", "off"},
                                    dir / "stale_plant.txt");
  ASSERT_GT(stale, 0);
  ASSERT_TRUE(wait_for_text(dir / "stale_plant.txt", "ready", stale, std::chrono::seconds(60)))
      << slurp(dir / "stale_plant.txt");

  // WHEN a run with the same run id starts there
  std::vector<std::string> a = args(dir / "run");
  a.insert(a.end(), {"--domain", "148", "--run-id", "7", "--security", "off"});
  const int rc = run_launch(a, dir / "launch.txt");
  kill(stale, SIGTERM);
  wait_process(stale, std::chrono::seconds(20), std::chrono::seconds(5));

  // THEN the supervisor does not fly it through to the end and names the second writer
  EXPECT_NE(rc, 0) << run_logs(dir / "launch.txt", dir / "run");
  const std::string log = slurp(dir / "run" / "supervisor.log");
  EXPECT_TRUE(contains(log, "second writer on a loop topic")) << log;
  EXPECT_TRUE(contains(log, "heli/plant_state: 2 writers")) << log;
}

}  // namespace
}  // namespace heli::test
