// integration.distributed.faults: heli-launch under faults (domains 150-159). A service killed
// with SIGKILL mid-run must end in the supervisor's failsafe (exit 3, status "aborted", the lost
// service named); in realtime the controller must hold the nominal trim when its sensor data
// stops; a SIGTERM to the supervisor must stop the run with exit 3 and keep what was recorded;
// a torque no rotor can hold must end in the plant's divergence failsafe (status "diverged",
// exit 3); bad input must be refused with exit 1 naming what is wrong; --preset must reach the
// controller; a clean realtime run must fill summary.json's timing section.
//
// Nothing here asserts on timing: the waits are safety nets (a broken service fails the test
// instead of hanging it), and the "run is under way" points are read from the services' logs.
//
// /dev/shm: a process that exits cleanly deletes its Fast DDS files, so after the clean tests no
// new file of ours may be left. The machine is shared with other test runs, so "ours" excludes
// files a live process holds and port files of other domains (see left_behind()). A SIGKILLed
// process cannot clean up: after those tests exactly the new files of ours are removed and
// nothing is asserted on them.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fault_helpers.hpp"
#include "launch_process.hpp"

namespace heli::test {
namespace {

namespace fs = std::filesystem;

// heli::dds::kTopicSensorSample (this test links no heli library).
const std::string kTopicSensorSample = "heli/sensor_sample";

// Safety nets only (see the header comment).
constexpr std::chrono::seconds kUnderWayTimeout{30};  // the brief's poll limit for "run under way"
// How long a realtime run records before the supervisor is stopped: not asserted on, it only lets
// the recording grow past its first rows (the run it interrupts has 9 s more).
constexpr std::chrono::seconds kRecordBeforeStop{1};

constexpr long kFirstDomain = 150;  // this file's domains: 150-159
constexpr long kLastDomain = 159;

class DistributedFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_test_dir("heli_faults_");
    shm_before_ = dds_shm_files();
  }

  void TearDown() override {
    const std::vector<std::string> left = left_behind(shm_before_, kFirstDomain, kLastDomain);
    if (killed_) {
      // The SIGKILLed service could not delete its files: remove exactly the new, unheld ones.
      for (const std::string& f : left) fs::remove(fs::path("/dev/shm") / f);
    } else {
      std::string names;
      for (const std::string& f : left) names += f + " ";
      EXPECT_TRUE(left.empty()) << "left in /dev/shm: " << names;
    }
    if (!HasFailure()) fs::remove_all(dir_);
  }

  /// Starts heli-launch on a 10 s copy of the paper scenario in realtime on `domain`, writing to
  /// `out`; -1 on failure.
  pid_t spawn_realtime_flight(const std::string& domain, const fs::path& out) const {
    const fs::path scenario =
        paper_variant(dir_, "paper_10s.yaml", "duration_s: 20.0", "duration_s: 10.0");
    return spawn_launch({"--scenario", scenario.string(), "--mode", "realtime", "--domain", domain,
                         "--out", out.string(), "--no-plots"},
                        dir_ / "launch.txt");
  }

  /// Waits until the run is under way and the controller flies on sensor data (it logs its
  /// controller reset at its first valid sample); false if that never came.
  static bool flight_under_way(const fs::path& out, pid_t launch) {
    return wait_for_text(out / "supervisor.log", "mode -> run", launch, kUnderWayTimeout) &&
           wait_for_text(out / "controller.log", "controller: reset to the first measured attitude",
                         launch, kUnderWayTimeout);
  }

  /// What signal_mid_run() did.
  struct MidRun {
    std::optional<pid_t> pid;  ///< the service's pid as heli-launch logged it
    bool sent{false};          ///< the signal reached it
    int code{-1};              ///< heli-launch's exit code
  };

  /// The WHEN of the mid-run tests: sends `sig` to heli-<service> if the run got under way (else
  /// SIGTERM to the launch, so that nothing hangs), then waits for heli-launch's exit code.
  MidRun signal_mid_run(pid_t launch, bool under_way, const fs::path& out,
                        const std::string& service, int sig) {
    MidRun r;
    r.pid = service_pid(out / "launch.log", service);
    r.sent = under_way && r.pid && kill_service(*r.pid, service, sig);
    if (sig == SIGKILL) killed_ = r.sent;
    if (!r.sent) kill(launch, SIGTERM);
    r.code = wait_launch(launch, kLaunchTimeout);
    return r;
  }

  /// The THEN of the bad-input tests: heli-launch exited 1 before starting any service, and its
  /// output names every one of `what`.
  void expect_refused_before_start(int code, const std::vector<std::string>& what) const {
    const std::string text = slurp(dir_ / "launch.txt");
    EXPECT_EQ(code, 1) << text;
    for (const std::string& w : what) EXPECT_TRUE(contains(text, w)) << w << "\n" << text;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "supervisor.log")) << "no service may have started";
  }

  /// Everything the run wrote, for failure messages.
  std::string logs() const { return fault_logs(dir_); }

  fs::path dir_;
  std::set<std::string> shm_before_;
  bool killed_{false};
};

TEST_F(DistributedFaults, GivenControllerKilledMidRun_WhenRunning_ThenSupervisorFailsafeAndExit3) {
  // GIVEN heli-launch running the paper scenario in lockstep
  const fs::path out = dir_ / "out";
  const pid_t launch = spawn_launch({"--scenario", kPaper, "--mode", "lockstep", "--domain", "150",
                                     "--out", out.string(), "--no-plots"},
                                    dir_ / "launch.txt");
  ASSERT_GT(launch, 0);
  const bool under_way =
      wait_for_text(out / "supervisor.log", "mode -> run", launch, kUnderWayTimeout);

  // WHEN the controller is killed with SIGKILL once the run is under way
  const MidRun r = signal_mid_run(launch, under_way, out, "controller", SIGKILL);
  ASSERT_TRUE(under_way) << logs();
  ASSERT_TRUE(r.pid.has_value()) << logs();
  ASSERT_TRUE(r.sent) << "heli-controller (pid " << *r.pid << ") not killed\n" << logs();

  // THEN the supervisor stops the run in failsafe naming the controller, and the launch exits 3
  EXPECT_EQ(r.code, 3) << logs();
  const std::string sup = slurp(out / "supervisor.log");
  EXPECT_TRUE(contains(sup, "FAILSAFE")) << sup;
  EXPECT_TRUE(line_with_both(sup, "FAILSAFE", "controller")) << sup;
  EXPECT_TRUE(contains(slurp(out / "launch.log"), "controller exited with code 137"))  // 128 + 9
      << logs();
  ASSERT_TRUE(fs::exists(out / "summary.json")) << logs();
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary.at("status"), "aborted");
  EXPECT_TRUE(contains(summary.at("abort_reason").get<std::string>(), "controller"))
      << summary.dump(2);
}

TEST_F(DistributedFaults,
       GivenSensorsKilledMidRun_WhenRealtime_ThenControllerHoldsAndSupervisorReportsLoss) {
  // GIVEN heli-launch running a 10 s copy of the paper scenario in realtime, the controller
  // flying on sensor data
  const fs::path out = dir_ / "out";
  const pid_t launch = spawn_realtime_flight("151", out);
  ASSERT_GT(launch, 0);
  const bool under_way = flight_under_way(out, launch);

  // WHEN the sensors service is killed with SIGKILL
  const MidRun r = signal_mid_run(launch, under_way, out, "sensors", SIGKILL);
  ASSERT_TRUE(under_way) << logs();
  ASSERT_TRUE(r.pid.has_value()) << logs();
  ASSERT_TRUE(r.sent) << "heli-sensors (pid " << *r.pid << ") not killed\n" << logs();

  // THEN the launch fails, the supervisor names the sensors as lost, and the controller held
  // the nominal trim (its failsafe) rather than flying without data
  EXPECT_NE(r.code, 0) << logs();
  EXPECT_EQ(r.code, 3) << logs();
  const std::string sup = slurp(out / "supervisor.log");
  EXPECT_TRUE(line_with_both(sup, "FAILSAFE", "sensors")) << sup;
  const std::string ctl = slurp(out / "controller.log");
  EXPECT_TRUE(contains(ctl, "FAILSAFE no valid sensor sample")) << ctl;
  EXPECT_TRUE(contains(ctl, "holding nominal trim")) << ctl;
  EXPECT_FALSE(contains(ctl, "failsafe hold released")) << "no sensor data can come back\n" << ctl;
  ASSERT_TRUE(fs::exists(out / "summary.json")) << logs();
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary.at("status"), "aborted");
  // ... the supervisor's sensor_sample reader (realtime deadline 5 ms) missed its deadline while
  // the run went on until the heartbeat watch stopped it, and said so in its log
  const nlohmann::json& timing = summary.at("timing");
  const int missed =
      timing.at("topics").at("sensor_sample").at("requested_deadline_missed").get<int>();
  EXPECT_GE(missed, 1) << timing.dump(2);
  // (the last such line carries the final total, whatever the once-a-second limit held back)
  EXPECT_TRUE(contains(
      sup, "deadline missed on " + kTopicSensorSample + ": " + std::to_string(missed) + " total"))
      << sup;
  // ... and it reported the lost heartbeat: its liveliness (0.5 s lease), or, should the lease
  // report come late, the silence backstop that then stops the run
  const bool liveliness_lost = line_with_both(sup, "heartbeat of sensors", "liveliness lost");
  EXPECT_TRUE(liveliness_lost || line_with_both(sup, "FAILSAFE", "sensors: no heartbeat")) << sup;
  const nlohmann::json& services = timing.at("services");
  EXPECT_EQ(services.at("sensors").at("liveliness_lost").get<int>() >= 1, liveliness_lost)
      << services.dump(2);
  // (The plant's heartbeat may lapse too: its writes to the dead sensors' data-sharing reader
  // block until Fast DDS gives up on the lock, 1 s each; the FAILSAFE line above names the
  // sensors, which is what must be reported.)
}

TEST_F(DistributedFaults, GivenSupervisorSigtermMidRun_WhenRealtime_ThenExit3AndRecordingWritten) {
  // GIVEN heli-launch running a 10 s copy of the paper scenario in realtime, the controller
  // flying on sensor data
  const fs::path out = dir_ / "out";
  const pid_t launch = spawn_realtime_flight("155", out);
  ASSERT_GT(launch, 0);
  const bool under_way = flight_under_way(out, launch);
  if (under_way) std::this_thread::sleep_for(kRecordBeforeStop);

  // WHEN the supervisor alone gets SIGTERM (an operator's stop)
  const MidRun r = signal_mid_run(launch, under_way, out, "supervisor", SIGTERM);
  ASSERT_TRUE(under_way) << logs();
  ASSERT_TRUE(r.pid.has_value()) << logs();
  ASSERT_TRUE(r.sent) << "heli-supervisor (pid " << *r.pid << ") not signalled\n" << logs();

  // THEN it stops the services cleanly and exits 3 (the launch passes its code on) ...
  EXPECT_EQ(r.code, 3) << logs();
  EXPECT_TRUE(contains(slurp(out / "supervisor.log"), "stop signal received")) << logs();
  const std::string launch_log = slurp(out / "launch.log");
  for (const char* service : {"plant", "sensors", "controller"}) {
    EXPECT_TRUE(contains(launch_log, std::string(service) + " exited with code 0")) << launch_log;
  }
  // ... and keeps what it had recorded: an aborted summary saying why, and the rows so far
  ASSERT_TRUE(fs::exists(out / "summary.json")) << logs();
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary.at("status"), "aborted") << summary.dump(2);
  EXPECT_TRUE(contains(summary.at("abort_reason").get<std::string>(), "stop signal"))
      << summary.dump(2);
  EXPECT_GT(summary.at("steps").get<std::uint64_t>(), 0U) << summary.dump(2);
  ASSERT_TRUE(fs::exists(out / "timeseries.csv")) << logs();
  std::ifstream csv(out / "timeseries.csv");
  std::size_t lines = 0;
  for (std::string line; std::getline(csv, line);) lines += line.empty() ? 0U : 1U;
  EXPECT_GE(lines, 2U) << "a header and at least one recorded row";
}

TEST_F(DistributedFaults, GivenMalformedProfile_WhenLaunched_ThenExit1NamingProfile) {
  // GIVEN a participant profile that profiles.xml does not define
  // WHEN heli-launch is started with it
  const int code = run_launch({"--scenario", kPaper, "--domain", "152", "--profile", "nonexistent",
                               "--out", (dir_ / "out").string(), "--no-plots"},
                              dir_ / "launch.txt");
  // THEN it refuses before starting anything: exit 1 naming the option, the value and the
  // profiles that exist
  expect_refused_before_start(code, {"--profile", "nonexistent", "shm", "udp_loopback"});
}

TEST_F(DistributedFaults, GivenUnknownPreset_WhenLaunched_ThenExit1NamingPresetAndTheNames) {
  // GIVEN a controller preset that is neither a file nor one of deploy/config/controller/
  // WHEN heli-launch is started with it
  const int code = run_launch({"--scenario", kPaper, "--domain", "156", "--preset", "fancy",
                               "--out", (dir_ / "out").string(), "--no-plots"},
                              dir_ / "launch.txt");
  // THEN it refuses before starting anything: exit 1 naming the option, the value and the
  // presets that exist
  expect_refused_before_start(code, {"--preset", "fancy", "paper", "tuned"});
}

TEST_F(DistributedFaults, GivenPresetPaper_WhenLaunched_ThenControllerAndSummaryFlyIt) {
  // GIVEN a 2 s copy of the paper scenario, whose own controller is the tuned preset
  const fs::path scenario =
      paper_variant(dir_, "paper_2s.yaml", "duration_s: 20.0", "duration_s: 2.0");
  ASSERT_TRUE(contains(slurp(scenario), "tuned.yaml")) << slurp(scenario);
  const fs::path out = dir_ / "out";
  // WHEN heli-launch runs it in lockstep with --preset paper
  const int code = run_launch({"--scenario", scenario.string(), "--mode", "lockstep", "--domain",
                               "157", "--preset", "paper", "--out", out.string(), "--no-plots"},
                              dir_ / "launch.txt");
  // THEN the controller flew the paper preset and the summary says so (exit 3 is accepted: the
  // paper's gains limit-cycle and may miss the criteria)
  EXPECT_TRUE(code == 0 || code == 3) << "exit " << code << "\n" << logs();
  EXPECT_TRUE(contains(slurp(out / "controller.log"), "preset 'paper'")) << logs();
  ASSERT_TRUE(fs::exists(out / "summary.json")) << logs();
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary.at("preset"), "paper") << summary.dump(2);
  EXPECT_EQ(summary.at("status"), "completed") << summary.dump(2);
}

TEST_F(DistributedFaults, GivenTorqueNoRotorCanHold_WhenFlown_ThenPlantStopsAndRunEndsDiverged) {
  // GIVEN a 3 s copy of the paper scenario with a 200 N·m roll torque from 0.5 s: two orders of
  // magnitude beyond what the cyclic can answer (the shipped disturbances are 1 N·m)
  const fs::path scenario =
      paper_variant(dir_, "paper_diverging.yaml", "duration_s: 20.0",
                    "duration_s: 3.0\ndisturbances:\n"
                    "  - {type: torque, t_start_s: 0.5, torque_body_nm: [200.0, 0.0, 0.0]}");
  const fs::path out = dir_ / "out";
  // WHEN the four services fly it in lockstep
  const int code = run_launch({"--scenario", scenario.string(), "--mode", "lockstep", "--domain",
                               "158", "--out", out.string(), "--no-plots"},
                              dir_ / "launch.txt");
  // THEN the plant's divergence failsafe (README) ends the run: the plant says why and stops
  // stepping, the supervisor records a diverged run with the plant's reason, exit 3 ...
  EXPECT_EQ(code, 3) << logs();
  const std::string plant = slurp(out / "plant.log");
  EXPECT_TRUE(contains(plant, "plant diverged at step")) << logs();
  EXPECT_TRUE(contains(plant, "plant: stopping at step")) << logs();
  ASSERT_TRUE(fs::exists(out / "summary.json")) << logs();
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  ASSERT_EQ(summary.at("status"), "diverged") << summary.dump(2);
  EXPECT_FALSE(summary.at("pass").get<bool>());
  const nlohmann::json& why = summary.at("divergence");
  EXPECT_TRUE(contains(why.at("reason").get<std::string>(), "beyond")) << why.dump();
  EXPECT_GT(why.at("t_s").get<double>(), 0.5) << "before the torque began: " << why.dump();
  EXPECT_LT(why.at("t_s").get<double>(), 3.0) << why.dump();
  EXPECT_TRUE(contains(plant, why.at("reason").get<std::string>())) << logs();
  // ... and the other services stop on the supervisor's mode = stop, cleanly (exit 0), long
  // before the scenario's end: the recording ends where the plant stopped.
  const std::string launch = slurp(out / "launch.log");
  for (const char* svc : {"plant", "sensors", "controller"}) {
    EXPECT_TRUE(contains(launch, std::string(svc) + " exited with code 0")) << svc << "\n"
                                                                            << logs();
  }
  EXPECT_LT(summary.at("steps").get<std::uint64_t>(), 3000u) << summary.dump(2);
}

TEST_F(DistributedFaults, GivenScenarioWithTypoKey_WhenLaunched_ThenExit1NamingKey) {
  // GIVEN the paper scenario with "duration_s" misspelt
  const fs::path scenario =
      paper_variant(dir_, "paper_typo.yaml", "duration_s: 20.0", "duraton_s: 20.0");
  const fs::path out = dir_ / "out";
  // WHEN heli-launch runs it
  const int code = run_launch(
      {"--scenario", scenario.string(), "--domain", "153", "--out", out.string(), "--no-plots"},
      dir_ / "launch.txt");
  // THEN heli-launch itself refuses it before starting a service: exit 1, its terminal names
  // the file and the unknown key
  expect_refused_before_start(code, {scenario.string() + ": duraton_s: unknown field"});
  EXPECT_FALSE(fs::exists(out / "summary.json")) << logs();
}

TEST_F(DistributedFaults, GivenRealtimeRun_WhenCompleted_ThenTimingSectionFilled) {
  // GIVEN a 3 s copy of the paper scenario
  const fs::path scenario =
      paper_variant(dir_, "paper_3s.yaml", "duration_s: 20.0", "duration_s: 3.0");
  const fs::path out = dir_ / "out";
  // WHEN heli-launch runs it in realtime
  const int code = run_launch({"--scenario", scenario.string(), "--mode", "realtime", "--domain",
                               "154", "--out", out.string(), "--no-plots"},
                              dir_ / "launch.txt");
  // THEN the run completed (exit 3 is accepted: a loaded machine may miss a criterion) and the
  // timing section has samples and ordered period percentiles for every loop topic
  EXPECT_TRUE(code == 0 || code == 3) << "exit " << code << "\n" << logs();
  ASSERT_TRUE(fs::exists(out / "summary.json")) << logs();
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary.at("status"), "completed") << summary.dump(2);
  const nlohmann::json& timing = summary.at("timing");
  EXPECT_EQ(timing.at("clock"), "realtime");
  const nlohmann::json& topics = timing.at("topics");
  ASSERT_TRUE(topics.is_object());
  EXPECT_EQ(topics.size(), 4U) << topics.dump(2);
  for (auto it = topics.begin(); it != topics.end(); ++it) {
    const nlohmann::json& t = it.value();
    EXPECT_GT(t.at("samples").get<std::uint64_t>(), 0U) << it.key();
    const double p50 = t.at("period_p50_us").get<double>();
    const double p99 = t.at("period_p99_us").get<double>();
    const double max = t.at("period_max_us").get<double>();
    EXPECT_GT(p50, 0.0) << it.key();
    EXPECT_LE(p50, p99) << it.key();
    EXPECT_LE(p99, max) << it.key();
  }
}

}  // namespace
}  // namespace heli::test
