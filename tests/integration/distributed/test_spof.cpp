// integration.distributed.spof: no single point of failure (domains 190-198). Each of the five
// processes of a realtime run (plant, sensors, controller, supervisor, heli-launch) is killed
// with SIGKILL, and each service is frozen with SIGSTOP for longer than the heartbeat lease and
// then resumed with SIGCONT. After each: what must be on disk (timeseries.csv in whole lines
// with rows up to at most 1 s before the fault; summary.json where the supervisor lives on),
// the exit codes, that no process of the run outlives the fault by more than kStopBound, and
// that no Fast DDS file of the run's processes is left in /dev/shm.
//
// Timing: the runs are realtime (paced) so that "1 s before the fault" means something, but the
// assertions hold with generous margins: kStopBound is the 2 s requirement plus 2 s for a loaded
// CI machine, and the recording's lag is measured against the plant's own heartbeat as the
// supervisor logged it before the fault (itself up to a writer period late).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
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
using Clock = std::chrono::steady_clock;

constexpr long kFirstDomain = 190;  // this file's domains: 190-199
constexpr long kLastDomain = 199;
constexpr std::chrono::seconds kUnderWayTimeout{30};  // safety net
/// How long the run records before the fault (not asserted on).
constexpr std::chrono::seconds kRecordBeforeFault{1};
/// The heartbeat QoS's liveliness lease [s] (deploy/dds/profiles.xml).
constexpr double kHeartbeatLeaseS = 0.5;
/// How long a SIGSTOPped process stays stopped: three heartbeat leases.
constexpr std::chrono::milliseconds kFrozen{1500};
/// No process of the run may outlive a fault by more than this: the 2 s requirement plus 2 s
/// of margin for a loaded CI machine (measured: see the README's failsafe table).
constexpr double kStopBound = 4.0;
/// The recording may lag the fault by this [s] (the requirement: rows up to <= 1 s before).
constexpr double kRecordingLagS = 1.0;
/// Exit codes (heli/runtime/options.hpp; this test links no heli library).
constexpr int kExitRuntime = 2;
constexpr int kExitFailsafe = 3;
constexpr int kExitSupervisorLost = 5;
constexpr int kKilledBySigkill = 128 + SIGKILL;

const std::vector<std::string> kServices{"plant", "sensors", "controller", "supervisor"};

/// Size of the tmpfs of the full-disk case: the 20 s paper run records ~11 MB.
constexpr const char* kSmallDiskOptions = "size=2m";
constexpr int kExitOutput = 4;

/// A tmpfs mounted on `dir` for the life of the object (root only).
struct SmallDisk {
  explicit SmallDisk(const fs::path& d) : dir(d) {
    fs::create_directories(dir);
    mounted = mount("heli_spof_tmpfs", dir.c_str(), "tmpfs", 0, kSmallDiskOptions) == 0;
  }
  ~SmallDisk() {
    if (mounted) umount2(dir.c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  fs::path dir;
  bool mounted{false};
};

/// timeseries.csv as a reader sees it.
struct Csv {
  bool whole_lines{false};  ///< ends with a newline, every line has the header's field count
  std::size_t rows{0};
  double last_t_s{-1.0};
};

Csv read_csv(const fs::path& p) {
  Csv c;
  const std::string text = slurp(p);
  if (text.empty() || text.back() != '\n') return c;
  std::istringstream in(text);
  std::string header;
  std::getline(in, header);
  const auto fields = [](const std::string& l) { return std::count(l.begin(), l.end(), ','); };
  const auto n = fields(header);
  c.whole_lines = n > 0;
  for (std::string line; std::getline(in, line);) {
    if (fields(line) != n) c.whole_lines = false;
    c.last_t_s = std::stod(line.substr(0, line.find(',')));
    ++c.rows;
  }
  return c;
}

/// The plant's last sim_time_s in heartbeats.csv [s]; -1 when none.
double plant_heartbeat_time(const fs::path& heartbeats_csv) {
  std::istringstream in(slurp(heartbeats_csv));
  double t = -1.0;
  for (std::string line; std::getline(in, line);) {
    if (line.find(",plant,") == std::string::npos || line.back() == ',') continue;
    std::vector<std::string> f;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) f.push_back(cell);
    if (f.size() > 4) t = std::stod(f[4]);  // t_s, service, seq, state, sim_time_s
  }
  return t;
}

/// True while `pid` runs (a zombie has ended).
bool alive(pid_t pid) {
  const std::string stat = slurp("/proc/" + std::to_string(pid) + "/stat");
  if (stat.empty()) return false;
  const auto close_paren = stat.rfind(')');
  return close_paren != std::string::npos && close_paren + 2 < stat.size() &&
         stat[close_paren + 2] != 'Z';
}

class SinglePointFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_test_dir("heli_spof_");
    out_ = dir_ / "out";
    shm_before_ = dds_shm_files();
  }

  void TearDown() override {
    // Every process of the run is gone by now; whatever it left in /dev/shm is a leftover,
    // whether it exited cleanly or was killed (heli-launch removes a killed child's files).
    const std::vector<std::string> left = left_behind(shm_before_, kFirstDomain, kLastDomain);
    std::string names;
    for (const std::string& f : left) names += f + " ";
    EXPECT_TRUE(left.empty()) << "left in /dev/shm: " << names << "\n" << logs();
    for (const std::string& f : left) fs::remove(fs::path("/dev/shm") / f);
    if (launch_ > 0 && alive(launch_)) {
      kill(launch_, SIGKILL);
      waitpid(launch_, nullptr, 0);
    }
    if (!HasFailure()) fs::remove_all(dir_);
  }

  /// GIVEN of every case: an 8 s realtime copy of the paper scenario flying under heli-launch on
  /// `domain` for kRecordBeforeFault; false if it never got under way.
  bool fly(const std::string& domain) {
    const fs::path scenario =
        paper_variant(dir_, "paper_8s.yaml", "duration_s: 20.0", "duration_s: 8.0");
    launch_ = spawn_launch({"--scenario", scenario.string(), "--mode", "realtime", "--domain",
                            domain, "--out", out_.string(), "--no-plots"},
                           dir_ / "launch.txt");
    if (launch_ <= 0) return false;
    const bool under_way =
        wait_for_text(out_ / "supervisor.log", "mode -> run", launch_, kUnderWayTimeout) &&
        wait_for_text(out_ / "controller.log", "controller: reset to the first measured attitude",
                      launch_, kUnderWayTimeout);
    if (!under_way) return false;
    std::this_thread::sleep_for(kRecordBeforeFault);
    for (const std::string& s : kServices) {
      const std::optional<pid_t> pid = service_pid(out_ / "launch.log", s);
      if (!pid) return false;
      pids_[s] = *pid;
    }
    pids_["launch"] = launch_;
    return true;
  }

  /// Sends `sig` to the run's process `who` ("launch" or a service); records what the recording
  /// held of the plant just before.
  bool signal(const std::string& who, int sig) {
    sim_time_before_fault_ = plant_heartbeat_time(out_ / "heartbeats.csv");
    fault_at_ = Clock::now();
    if (who == "launch") return kill(launch_, sig) == 0;
    return kill_service(pids_.at(who), who, sig);
  }

  /// Seconds from the fault until every process of the run had ended; -1 if some process still
  /// ran after the launch's safety timeout.
  double seconds_until_all_gone() {
    const auto end = Clock::now() + kLaunchTimeout;
    while (Clock::now() < end) {
      int status = 0;
      if (launch_ > 0 && waitpid(launch_, &status, WNOHANG) == launch_) {
        launch_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        launch_ = -1;
      }
      bool any = launch_ > 0;
      for (const auto& [name, pid] : pids_) any = any || (name != "launch" && alive(pid));
      if (!any) {
        const double s = std::chrono::duration<double>(Clock::now() - fault_at_).count();
        std::printf("[ measured ] every process of the run gone %.2f s after the fault\n", s);
        return s;
      }
      std::this_thread::sleep_for(kPollPeriod);
    }
    return -1.0;
  }

  /// THEN shared by every case: timeseries.csv in whole lines, holding the rows up to
  /// kRecordingLagS before the fault.
  void expect_recording_kept() const {
    const Csv csv = read_csv(out_ / "timeseries.csv");
    EXPECT_TRUE(csv.whole_lines) << "timeseries.csv not parseable\n" << logs();
    EXPECT_GT(csv.rows, 0U) << logs();
    EXPECT_GT(sim_time_before_fault_, 0.0) << "no plant heartbeat logged before the fault";
    EXPECT_GE(csv.last_t_s, sim_time_before_fault_ - kRecordingLagS)
        << "rows end at t = " << csv.last_t_s << " s, the plant was at " << sim_time_before_fault_
        << " s before the fault\n"
        << logs();
  }

  /// The exit code heli-launch logged for `service` in its last start, -1 if none.
  int service_code(const std::string& service) const {
    const std::string text = slurp(out_ / "launch.log");
    const std::string key = service + " exited with code ";
    const auto at = text.rfind(key);  // of the last start (heli-launch may start twice)
    if (at == std::string::npos) return -1;
    return std::stoi(text.substr(at + key.size()));
  }

  nlohmann::json summary() const {
    return nlohmann::json::parse(slurp(out_ / "summary.json"), nullptr, false);
  }

  std::string logs() const { return fault_logs(dir_); }

  /// `service`'s longest loop period [s] as its log states it at the end ("... max X us");
  /// -1 if none.
  double loop_period_max_s(const std::string& service) const {
    const std::string log = slurp(out_ / (service + ".log"));
    const std::string key = " us max ";
    const auto at = log.rfind(key);
    if (at == std::string::npos) return -1.0;
    return std::stod(log.substr(at + key.size())) * 1e-6;  // logged in [us]
  }

  /// The plant's largest pacer lateness [s] as its log states it at the end; -1 if none.
  double plant_max_lateness_s() const {
    const std::string log = slurp(out_ / "plant.log");
    const std::string key = "max lateness ";
    const auto at = log.rfind(key);
    if (at == std::string::npos) return -1.0;
    return std::stod(log.substr(at + key.size())) * 1e-6;  // logged in [us]
  }

  /// The cases where the supervisor survives a service fault: it fails safe naming `service`,
  /// keeps the recording and an aborted summary, and the launch exits 3.
  void expect_supervisor_failsafe(const std::string& service, double gone_s) const {
    EXPECT_GE(gone_s, 0.0) << "a process of the run outlived the launch's safety timeout";
    EXPECT_LE(gone_s, kStopBound) << logs();
    EXPECT_EQ(launch_code_, kExitFailsafe) << logs();
    EXPECT_EQ(service_code("supervisor"), kExitFailsafe) << logs();
    EXPECT_TRUE(line_with_both(slurp(out_ / "supervisor.log"), "FAILSAFE", service)) << logs();
    const nlohmann::json s = summary();
    ASSERT_TRUE(s.is_object()) << "summary.json missing or unparseable\n" << logs();
    EXPECT_EQ(s.value("status", ""), "aborted") << s.dump(2);
    EXPECT_TRUE(contains(s.value("abort_reason", ""), service)) << s.dump(2);
    expect_recording_kept();
  }

  /// `service` stopped without its supervisor: exit 5 after logging the loss, or exit 2 when
  /// a Fast DDS thread of it was lost first on a lock the stopped or killed supervisor held
  /// (Fast DDS 2.9.1, see the README: it then stops as on SIGTERM).
  void expect_stopped_on_its_own(const std::string& service) const {
    const int code = service_code(service);
    const std::string log = slurp(out_ / (service + ".log"));
    if (code == kExitRuntime && contains(log, "a Fast DDS thread")) return;
    EXPECT_EQ(code, kExitSupervisorLost) << service << "\n" << logs();
    // Either of ModeFollower's two losses: the lease lapsed, or no heartbeat for 1 s (a
    // service whose liveliness event came late, e.g. under a sanitizer, sees the second first).
    EXPECT_TRUE(line_with_both(log, "FAILSAFE", "supervisor heartbeat")) << service << "\n"
                                                                         << logs();
  }

  fs::path dir_, out_;
  std::set<std::string> shm_before_;
  pid_t launch_{-1};
  int launch_code_{-1};
  std::map<std::string, pid_t> pids_;
  double sim_time_before_fault_{-1.0};
  Clock::time_point fault_at_{};
};

TEST_F(SinglePointFaults, GivenPlantSigkill_WhenFlying_ThenSupervisorFailsafeAndRecordingKept) {
  // GIVEN a realtime run under way
  ASSERT_TRUE(fly("190")) << logs();
  // WHEN the plant is killed with SIGKILL
  ASSERT_TRUE(signal("plant", SIGKILL)) << logs();
  const double gone_s = seconds_until_all_gone();
  // THEN the supervisor fails safe naming the plant, results on disk, every process ended
  expect_supervisor_failsafe("plant", gone_s);
  EXPECT_EQ(service_code("plant"), kKilledBySigkill) << logs();
}

TEST_F(SinglePointFaults, GivenSensorsSigkill_WhenFlying_ThenSupervisorFailsafeAndRecordingKept) {
  ASSERT_TRUE(fly("191")) << logs();
  ASSERT_TRUE(signal("sensors", SIGKILL)) << logs();
  const double gone_s = seconds_until_all_gone();
  expect_supervisor_failsafe("sensors", gone_s);
  EXPECT_EQ(service_code("sensors"), kKilledBySigkill) << logs();
}

TEST_F(SinglePointFaults,
       GivenControllerSigkill_WhenFlying_ThenPlantHoldsAndSupervisorFailsafeAndRecordingKept) {
  ASSERT_TRUE(fly("192")) << logs();
  ASSERT_TRUE(signal("controller", SIGKILL)) << logs();
  const double gone_s = seconds_until_all_gone();
  expect_supervisor_failsafe("controller", gone_s);
  EXPECT_EQ(service_code("controller"), kKilledBySigkill) << logs();
  // ... and the plant flagged the missing commands on its own, holding the last one
  EXPECT_TRUE(contains(slurp(out_ / "plant.log"), "FAILSAFE no valid command")) << logs();
}

TEST_F(SinglePointFaults, GivenSupervisorSigkill_WhenFlying_ThenServicesStopOnTheirOwnWithExit5) {
  // GIVEN a realtime run under way
  ASSERT_TRUE(fly("193")) << logs();
  // WHEN the supervisor is killed with SIGKILL
  ASSERT_TRUE(signal("supervisor", SIGKILL)) << logs();
  const double gone_s = seconds_until_all_gone();
  // THEN plant, sensors and controller stop on their own (supervisor lost: exit 5) well before
  // heli-launch's own SIGTERM (10 s after the supervisor), and the launch passes the
  // supervisor's code on
  EXPECT_GE(gone_s, 0.0) << logs();
  EXPECT_LE(gone_s, kStopBound) << logs();
  for (const char* s : {"plant", "sensors", "controller"}) expect_stopped_on_its_own(s);
  EXPECT_EQ(launch_code_, kKilledBySigkill) << logs();
  // ... and the recording streamed so far is on disk (there is no summary: nobody wrote it)
  expect_recording_kept();
  EXPECT_FALSE(fs::exists(out_ / "summary.json"));
}

TEST_F(SinglePointFaults, GivenLaunchSigkill_WhenFlying_ThenNoServiceOutlivesItAndResultsWritten) {
  // GIVEN a realtime run under way
  ASSERT_TRUE(fly("194")) << logs();
  // WHEN heli-launch itself is killed with SIGKILL
  ASSERT_TRUE(signal("launch", SIGKILL)) << logs();
  const double gone_s = seconds_until_all_gone();
  // THEN every service got its parent-death SIGTERM and stopped as on a stop request: none
  // outlived the launcher, the supervisor wrote an aborted summary and the recording
  EXPECT_GE(gone_s, 0.0) << logs();
  EXPECT_LE(gone_s, kStopBound) << logs();
  EXPECT_EQ(launch_code_, kKilledBySigkill);
  EXPECT_TRUE(contains(slurp(out_ / "supervisor.log"), "stop signal received")) << logs();
  const nlohmann::json s = summary();
  ASSERT_TRUE(s.is_object()) << logs();
  EXPECT_EQ(s.value("status", ""), "aborted") << s.dump(2);
  expect_recording_kept();
}

TEST_F(SinglePointFaults, GivenPlantStopped_WhenResumed_ThenSupervisorFailsafeAndAllExit) {
  // GIVEN a realtime run under way
  ASSERT_TRUE(fly("195")) << logs();
  // WHEN the plant is frozen (SIGSTOP) for three heartbeat leases, then resumed (SIGCONT)
  ASSERT_TRUE(signal("plant", SIGSTOP)) << logs();
  std::this_thread::sleep_for(kFrozen);
  kill_service(pids_.at("plant"), "plant", SIGCONT);
  const double gone_s = seconds_until_all_gone();
  // THEN the supervisor failed safe on the silent plant, and the plant, resumed, stopped: on
  // the stop command, or on the supervisor's heartbeat lapsed while it was frozen itself
  expect_supervisor_failsafe("plant", gone_s);
  const int plant = service_code("plant");
  EXPECT_TRUE(plant == 0 || plant == kExitSupervisorLost) << plant << "\n" << logs();
}

TEST_F(SinglePointFaults, GivenSensorsStopped_WhenResumed_ThenControllerHeldAndSupervisorFailsafe) {
  ASSERT_TRUE(fly("196")) << logs();
  ASSERT_TRUE(signal("sensors", SIGSTOP)) << logs();
  std::this_thread::sleep_for(kFrozen);
  kill_service(pids_.at("sensors"), "sensors", SIGCONT);
  const double gone_s = seconds_until_all_gone();
  // Fast DDS 2.9.1 can block the plant's write of PlantState inside the frozen reader's shared
  // memory (it stopped holding a lock of it): the plant's own loop then stalls past its lease,
  // and the supervisor may name the plant, whose heartbeat it lost first. Only then.
  const bool plant_stalled = plant_max_lateness_s() > kHeartbeatLeaseS;
  const bool names_plant = line_with_both(slurp(out_ / "supervisor.log"), "FAILSAFE", "plant");
  std::printf("[ measured ] plant max lateness %.3f s\n", plant_max_lateness_s());
  expect_supervisor_failsafe(plant_stalled && names_plant ? "plant" : "sensors", gone_s);
  EXPECT_TRUE(contains(slurp(out_ / "controller.log"), "FAILSAFE no valid sensor sample"))
      << logs();
}

TEST_F(SinglePointFaults, GivenControllerStopped_WhenResumed_ThenPlantHeldAndSupervisorFailsafe) {
  ASSERT_TRUE(fly("197")) << logs();
  ASSERT_TRUE(signal("controller", SIGSTOP)) << logs();
  std::this_thread::sleep_for(kFrozen);
  kill_service(pids_.at("controller"), "controller", SIGCONT);
  const double gone_s = seconds_until_all_gone();
  expect_supervisor_failsafe("controller", gone_s);
  EXPECT_TRUE(contains(slurp(out_ / "plant.log"), "FAILSAFE no valid command")) << logs();
}

TEST_F(SinglePointFaults, GivenSupervisorStopped_WhenResumed_ThenServicesStoppedAndItFailsSafe) {
  // GIVEN a realtime run under way
  ASSERT_TRUE(fly("198")) << logs();
  // WHEN the supervisor is frozen for three leases, then resumed
  ASSERT_TRUE(signal("supervisor", SIGSTOP)) << logs();
  std::this_thread::sleep_for(kFrozen);
  kill_service(pids_.at("supervisor"), "supervisor", SIGCONT);
  const double gone_s = seconds_until_all_gone();
  // THEN the services stopped on their own (supervisor lost, exit 5) while it was frozen (or,
  // held by Fast DDS for longer than the lease, on its stop once resumed), and the supervisor,
  // resumed, found them gone: failsafe, an aborted summary, the recording kept
  EXPECT_GE(gone_s, 0.0) << logs();
  for (const char* s : {"plant", "sensors", "controller"}) {
    // A service whose own loop Fast DDS held longer than the lease while the supervisor was
    // frozen (a write into the frozen reader's port; seen under ASan: the sensors' loop held
    // 1.0 s of the 1.5) could not see the loss in time: it must then have stopped on the
    // resumed supervisor's mode = stop, not flown on.
    if (service_code(s) == 0 && loop_period_max_s(s) > kHeartbeatLeaseS) {
      EXPECT_TRUE(contains(slurp(out_ / (std::string(s) + ".log")), "mode stop")) << s << "\n"
                                                                                  << logs();
      continue;
    }
    expect_stopped_on_its_own(s);
  }
  EXPECT_EQ(service_code("supervisor"), kExitFailsafe) << logs();
  EXPECT_EQ(launch_code_, kExitFailsafe) << logs();
  const nlohmann::json s = summary();
  ASSERT_TRUE(s.is_object()) << logs();
  EXPECT_EQ(s.value("status", ""), "aborted") << s.dump(2);
  expect_recording_kept();
}

TEST_F(SinglePointFaults, GivenFullDisk_WhenFlying_ThenRunStopsWithExit4AndWrittenRowsStay) {
  if (geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root";
  // GIVEN an output folder on a 2 MiB tmpfs, far too small for the paper run's recording
  const SmallDisk disk(dir_ / "small");
  ASSERT_TRUE(disk.mounted) << "mount tmpfs on " << disk.dir;
  out_ = disk.dir / "out";
  // WHEN heli-launch flies the paper scenario into it (lockstep: as fast as it goes)
  const int code = run_launch({"--scenario", kPaper, "--mode", "lockstep", "--domain", "199",
                               "--out", out_.string(), "--no-plots"},
                              dir_ / "launch.txt");
  // THEN the run stopped when the disk filled, with exit 4 (its log may not fit on the disk),
  // and what was written stays: whole lines, fewer rows than the 20 000 of the whole run
  std::string listing;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out_, ec)) {
    listing +=
        e.path().filename().string() + " " + std::to_string(fs::file_size(e.path(), ec)) + "\n";
  }
  const std::string why = slurp(dir_ / "launch.txt") + listing + slurp(out_ / "supervisor.log");
  EXPECT_EQ(code, kExitOutput) << why;
  const Csv csv = read_csv(out_ / "timeseries.csv");
  EXPECT_TRUE(csv.whole_lines) << why;
  EXPECT_GT(csv.rows, 0U) << why;
  EXPECT_LT(csv.rows, 20000U) << why;
}

}  // namespace
}  // namespace heli::test
