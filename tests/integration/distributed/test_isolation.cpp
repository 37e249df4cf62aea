// integration.distributed.isolation: two runs started at the same time on one host with the
// default settings (no --domain, no HELI_DOMAIN_ID, no --run-id: both on the default domain)
// never exchange a sample. heli-launch draws each run a random run id, and every endpoint of a
// run lives in that run's DDS partition, so each run must record exactly what it records alone
// (lockstep: byte-identical timeseries.csv), complete, and leave no service behind.
// A stale service of the same run id is another matter: the supervisor must refuse or stop the
// run naming the second writer.
// Each service guards its own inputs the same way, with no supervisor needed to notice.
// Uses the default domain 42 (no other test does), 147 for the solo reference, 148 for the
// stale plant, 149 for the services' own guard.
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
  const fs::path solo = fresh_dir("heli_isolation_solo");
  std::vector<std::string> solo_args = args(solo);
  solo_args.insert(solo_args.end(), {"--domain", "147"});
  ASSERT_EQ(run_launch(solo_args, solo / "launch.txt"), 0) << run_logs(solo / "launch.txt", solo);

  // WHEN two runs with the default settings start at the same time
  const fs::path a = fresh_dir("heli_isolation_a");
  const fs::path b = fresh_dir("heli_isolation_b");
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
  const fs::path dir = fresh_dir("heli_isolation_stale");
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

  // THEN the run is refused, not started again, and the second writer is named by the reader
  // that saw it first: the sensors (whose input it is; they stop on their own) or the
  // supervisor (which records it)
  EXPECT_NE(rc, 0) << run_logs(dir / "launch.txt", dir / "run");
  const std::string launch = slurp(dir / "launch.txt");
  EXPECT_FALSE(contains(launch, "attempt 2")) << launch;
  const std::string logs =
      slurp(dir / "run" / "sensors.log") + slurp(dir / "run" / "supervisor.log");
  EXPECT_TRUE(contains(logs, "second writer")) << logs;
  EXPECT_TRUE(contains(logs, "heli/plant_state: 2 writers")) << logs;
}

TEST(Isolation, AServiceThatSeesTwoWritersOfItsInputStopsOnItsOwn) {
  // GIVEN two plants of run 9 on domain 149, no supervisor (without security: the guard must
  // hold where DDS-Security does not stop a writer)
  const fs::path dir = fresh_dir("heli_isolation_guard");
  const std::vector<std::string> common = {"--scenario", kScenario, "--mode",   "lockstep",
                                           "--domain",   "149",     "--run-id", "9",
                                           "--security", "off"};
  std::vector<pid_t> plants;
  for (const char* name : {"plant_a.txt", "plant_b.txt"}) {
    plants.push_back(spawn_process(kBin + "/heli-plant", common, dir / name));
    ASSERT_GT(plants.back(), 0);
  }

  // WHEN the sensors service of the same run starts
  const pid_t sensors = spawn_process(kBin + "/heli-sensors", common, dir / "sensors.txt");
  ASSERT_GT(sensors, 0);
  const int rc = wait_process(sensors, std::chrono::seconds(60), std::chrono::seconds(5));
  for (const pid_t p : plants) {
    kill(p, SIGTERM);
    wait_process(p, std::chrono::seconds(20), std::chrono::seconds(5));
  }

  // THEN it stops before flying, as a failsafe (exit 3), naming the topic and both writers
  const std::string log = slurp(dir / "sensors.txt");
  EXPECT_EQ(rc, 3) << log;
  EXPECT_TRUE(contains(log, "FAILSAFE second writer in run 9")) << log;
  EXPECT_TRUE(contains(log, "heli/plant_state: 2 writers")) << log;
}

}  // namespace
}  // namespace heli::test
