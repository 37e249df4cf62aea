// Every command-line tool as a hostile user runs it: a bad option exits 1 naming it; an output
// folder that cannot be written exits 4 naming the path and the OS error before anything flies;
// a failed re-run leaves no earlier summary.json behind; heli-launch shows the failing
// service's own error line and claims no results that are not there.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "process.hpp"

namespace {

namespace fs = std::filesystem;

// DDS domain of the heli-launch runs here (this test's range is 180-189).
constexpr int kDomain = 181;

using Result = heli::test::ShellResult;

Result sh(const std::string& command) {
  return heli::test::run_shell(command);
}

std::string bin(const std::string& tool) {
  return std::string(HELI_BIN_DIR) + "/" + tool;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("tool_outputs_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A 0.2 s scenario on the shipped files (absolute paths), with `extra` lines appended.
std::string scenario(const fs::path& dir, const std::string& name, const std::string& extra = "") {
  const std::string cfg = std::string(HELI_DEPLOY_DIR) + "/config/";
  const fs::path p = dir / name;
  std::ofstream(p) << "name: short\nduration_s: 0.2\n"
                   << "rates: {plant_hz: 1000, controller_hz: 1000, record_hz: 1000}\n"
                   << "helicopter: " << cfg << "helicopter/xcell60.yaml\n"
                   << "sensors: " << cfg << "sensors/default.yaml\n"
                   << "controller: " << cfg << "controller/tuned.yaml\n"
                   << extra;
  return p.string();
}

// The command line of `tool` with `out` as its output folder and what else it requires.
std::string with_out(const std::string& tool, const std::string& sc, const std::string& out) {
  if (tool == "heli-study" || tool == "heli-bench") return bin(tool) + " --out " + out;
  if (tool == "heli-sim") return bin(tool) + " --scenario " + sc + " --out " + out + " --no-plots";
  return bin(tool) + " --scenario " + sc + " --out " + out + " --domain " + std::to_string(kDomain);
}

const std::vector<std::string> kOutTools{"heli-sim", "heli-launch", "heli-supervisor", "heli-study",
                                         "heli-bench"};

// Runs `command` where `dir` is a read-only folder: as root in a private mount namespace on a
// read-only tmpfs (gone with the namespace), else with the folder's write bit cleared. Returns
// nothing when neither can be arranged here.
std::optional<Result> in_read_only(const fs::path& dir, const std::string& command) {
  if (geteuid() != 0) {
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    const Result r = sh(command);
    fs::permissions(dir, fs::perms::owner_all);
    return r;
  }
  const std::string mount =
      "mount -t tmpfs -o size=1m tmpfs " + dir.string() + " && mount -o remount,ro " + dir.string();
  if (sh("unshare -m sh -c '" + mount + "'").code != 0) return std::nullopt;
  return sh("unshare -m sh -c '" + mount + " && exec " + command + "'");
}

TEST(ToolOutputs, GivenUnknownOptionOrBadValue_WhenEachToolRuns_ThenExit1NamingTheOption) {
  // GIVEN every tool and service with its required options and one none of them has
  const fs::path d = fresh_dir("options");
  const std::string sc = scenario(d, "short.yaml");
  const std::string out = (d / "out").string();
  for (const std::string tool :
       {"heli-sim", "heli-launch", "heli-study", "heli-bench", "heli-supervisor", "heli-plant",
        "heli-sensors", "heli-controller", "heli-plant-linear"}) {
    const bool has_out = std::find(kOutTools.begin(), kOutTools.end(), tool) != kOutTools.end();
    const std::string line =
        has_out ? with_out(tool, sc, out)
                : bin(tool) + " --scenario " + sc + " --domain " + std::to_string(kDomain);
    // WHEN run THEN exit 1 (not CLI11's 109) and the option is named
    const Result r = sh(line + " --no-such-option");
    EXPECT_EQ(r.code, 1) << tool << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "--no-such-option")) << tool << ": " << r.output;
  }
  // AND a value of the wrong type (CLI11's 105) and a missing required option (106) give 1
  const Result bad_value = sh(bin("heli-launch") + " --scenario x --out y --domain abc");
  EXPECT_EQ(bad_value.code, 1) << bad_value.output;
  EXPECT_TRUE(contains(bad_value.output, "--domain")) << bad_value.output;
  const Result missing = sh(bin("heli-sim") + " --out y");
  EXPECT_EQ(missing.code, 1) << missing.output;
  EXPECT_TRUE(contains(missing.output, "--scenario")) << missing.output;
}

TEST(ToolOutputs, GivenOutUnderARegularFile_WhenEachToolRuns_ThenExit4BeforeFlying) {
  // GIVEN a regular file where a folder is expected
  const fs::path d = fresh_dir("enotdir");
  const std::string sc = scenario(d, "short.yaml");
  std::ofstream(d / "file") << "x";
  for (const std::string& tool : kOutTools) {
    const std::string out = (d / "file" / "run").string();
    // WHEN run with --out below it
    const Result r = sh(with_out(tool, sc, out));
    // THEN exit 4, the path and the OS error named, and nothing started or flown
    EXPECT_EQ(r.code, 4) << tool << ": " << r.output;
    EXPECT_TRUE(contains(r.output, out)) << tool << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "Not a directory")) << tool << ": " << r.output;
    EXPECT_FALSE(contains(r.output, "scenario '")) << tool << ": " << r.output;
    EXPECT_FALSE(contains(r.output, "started")) << tool << ": " << r.output;
  }
}

TEST(ToolOutputs, GivenReadOnlyOut_WhenEachToolRuns_ThenExit4NamingPathNoAbort) {
  // GIVEN an existing folder that cannot be written (spdlog used to throw on its log: 134)
  const fs::path d = fresh_dir("readonly");
  const std::string sc = scenario(d, "short.yaml");
  const fs::path ro = d / "ro";
  fs::create_directories(ro);
  for (const std::string& tool : kOutTools) {
    // WHEN run with --out there
    const auto r = in_read_only(ro, with_out(tool, sc, ro.string()));
    if (!r) GTEST_SKIP() << "no read-only folder here (root without mount namespaces)";
    // THEN exit 4 naming the folder, before any run output
    EXPECT_EQ(r->code, 4) << tool << ": " << r->output;
    EXPECT_TRUE(contains(r->output, ro.string() + ": not writable")) << tool << ": " << r->output;
    EXPECT_FALSE(contains(r->output, "scenario '")) << tool << ": " << r->output;
  }
}

TEST(ToolOutputs, GivenFullDiskAtTheEnd_WhenHeliSimWritesResults_ThenExit4AndNoClaim) {
  // GIVEN a 64 KiB file system: the log fits, the 0.2 s recording (~150 KiB) does not
  if (geteuid() != 0) GTEST_SKIP() << "needs root for a small tmpfs";
  const fs::path d = fresh_dir("full");
  const std::string sc = scenario(d, "short.yaml");
  const fs::path full = d / "full";
  fs::create_directories(full);
  const std::string mount = "mount -t tmpfs -o size=64k tmpfs " + full.string();
  if (sh("unshare -m sh -c '" + mount + "'").code != 0) GTEST_SKIP() << "no mount namespace";
  // WHEN heli-sim flies and writes there
  const Result r =
      sh("unshare -m sh -c '" + mount + " && " + with_out("heli-sim", sc, full.string()) +
         "; rc=$?; ls " + full.string() + "; exit $rc'");
  // THEN exit 4 naming the file and the OS error, no summary.json, no "results in"
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_TRUE(contains(r.output, "timeseries.csv: write error: No space left on device"))
      << r.output;
  EXPECT_FALSE(contains(r.output, "summary.json")) << r.output;
  EXPECT_FALSE(contains(r.output, "results in")) << r.output;
}

TEST(ToolOutputs, GivenEarlierPassingRun_WhenReRunFails_ThenItsResultsAreGoneUserFilesKept) {
  // GIVEN a passing heli-sim run in a folder, plus a file of the user's
  const fs::path d = fresh_dir("stale");
  const fs::path out = d / "out";
  const Result first = sh(with_out("heli-sim", scenario(d, "short.yaml"), out.string()));
  ASSERT_EQ(first.code, 0) << first.output;
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  std::ofstream(out / "notes.txt") << "mine";
  // WHEN a re-run into the same folder fails on a duplicated key
  const std::string bad = scenario(d, "dup.yaml", "duration_s: 5\n");
  const Result second = sh(with_out("heli-sim", bad, out.string()));
  // THEN exit 1 naming file, field and lines; no summary.json or timeseries.csv; notes kept
  EXPECT_EQ(second.code, 1) << second.output;
  EXPECT_TRUE(contains(second.output, bad + ": duration_s: given twice (lines 2 and 7)"))
      << second.output;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(out / "notes.txt"));
}

TEST(ToolOutputs, GivenBadScenario_WhenHeliLaunchRuns_ThenTerminalNamesFieldAndClaimsNothing) {
  // GIVEN a scenario shorter than one plant step, and an earlier run's summary in the folder
  const fs::path d = fresh_dir("launch_bad");
  const fs::path out = d / "out";
  fs::create_directories(out);
  std::ofstream(out / "summary.json") << "{\"pass\": true}\n";
  const std::string bad = scenario(d, "tiny.yaml");
  // WHEN heli-launch runs it with --duration 0.0004 (0 steps at 1000 Hz)
  const Result r = sh(with_out("heli-launch", bad, out.string()) + " --duration 0.0004");
  // THEN exit 1, the field, value and accepted range on its own output; no services started;
  // no summary.json left or claimed
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "duration_s: got 0.0004, accepted: at least one plant step"))
      << r.output;
  EXPECT_FALSE(contains(r.output, "started")) << r.output;
  EXPECT_FALSE(contains(r.output, "summary.json")) << r.output;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST(ToolOutputs, GivenPlantThatFailsOnItsOwnInput_WhenLaunched_ThenItsErrorLineIsShown) {
  // GIVEN a plant program that refuses its (hardware) configuration and exits 1
  const fs::path d = fresh_dir("launch_plant");
  const fs::path plant = d / "bad-plant";
  std::ofstream(plant) << "#!/bin/sh\n"
                       << "echo '[00:00:00.000] [bridge] [error] /etc/bridge.yaml: port: got "
                          "ttyX9, accepted: a serial device'\n"
                       << "echo 'bye'\nexit 1\n";
  fs::permissions(plant, fs::perms::owner_all);
  const fs::path out = d / "out";
  // WHEN heli-launch runs it (the supervisor gives up on the missing heartbeat after 2 s)
  const Result r = sh(with_out("heli-launch", scenario(d, "short.yaml"), out.string()) +
                      " --plant " + plant.string() + " --startup-timeout 2");
  // THEN the plant's error line is on heli-launch's output, the start is not tried again (the
  // plant would refuse its input again), and no results are claimed
  EXPECT_EQ(r.code, 2) << r.output;  // the supervisor's: a service did not start
  EXPECT_FALSE(contains(r.output, "attempt 2")) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "plant exited with code 1: [00:00:00.000] [bridge] [error] "
                       "/etc/bridge.yaml: port: got ttyX9"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "no results in")) << r.output;
  EXPECT_FALSE(contains(r.output, "[info] results in")) << r.output;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST(ToolOutputs, GivenAPlantThatNeverReports_WhenLaunched_ThenStartedAgainKeepingTheFirst) {
  // GIVEN a plant program that never sends a heartbeat and ends as told (SIGTERM): the picture
  // of a lost DDS pair
  const fs::path d = fresh_dir("launch_silent");
  const fs::path plant = d / "silent-plant";
  std::ofstream(plant) << "#!/bin/sh\necho 'silent plant up'\nexec sleep 60\n";
  fs::permissions(plant, fs::perms::owner_all);
  const fs::path out = d / "out";
  // WHEN heli-launch runs it with two starts (the supervisor gives up after 2 s each)
  const Result r = sh(with_out("heli-launch", scenario(d, "short.yaml"), out.string()) +
                      " --plant " + plant.string() + " --startup-timeout 2 --start-attempts 2");
  // THEN it started twice and gave up with the supervisor's exit 2
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "attempt 2 of 2")) << r.output;
  EXPECT_FALSE(contains(r.output, "attempt 3")) << r.output;
  // AND the first start's files are kept beside the second's, which are whole
  EXPECT_TRUE(contains(slurp(out / "attempt-1.supervisor.log"), "no heartbeat from plant"));
  EXPECT_TRUE(contains(slurp(out / "attempt-1.plant.log"), "silent plant up"));
  EXPECT_TRUE(contains(slurp(out / "supervisor.log"), "no heartbeat from plant"));
  EXPECT_FALSE(fs::exists(out / "attempt-2.supervisor.log"));
}

TEST(ToolOutputs, GivenStartAttemptsOutOfRange_WhenLaunched_ThenRefusedWithTheRange) {
  // GIVEN --start-attempts 0 and 11 (accepted: 1 to 10)
  const fs::path d = fresh_dir("launch_attempts");
  const std::string sc = scenario(d, "short.yaml");
  for (const char* n : {"0", "11"}) {
    // WHEN heli-launch is asked for them
    const Result r =
        sh(with_out("heli-launch", sc, (d / "out").string()) + " --start-attempts " + n);
    // THEN exit 1, naming the option, the value and what is accepted; nothing started
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_TRUE(
        contains(r.output, std::string("--start-attempts: got ") + n + ", accepted: 1 to 10"))
        << r.output;
    EXPECT_FALSE(contains(r.output, "started")) << r.output;
  }
}

}  // namespace
