// integration.security.rogues: intruders joining a run while it flies (domains 170-173).
//
// Three rogues (heli-rogue: reads plant state and mode commands of any run, writes a hard lateral
// cyclic for every step it sees and mode = stop once it knows the run id) join a lockstep run of
// the paper scenario with the default security (auto: auth on shared memory):
//   - without a certificate,
//   - with a certificate of another CA (a second make_pki.sh folder),
//   - with a valid certificate (the sensors') that has no right to write heli/actuator_command or
//     heli/mode_command.
// None of their samples may reach a service: the recording is byte-identical to the same run
// without them, the run completes, and the supervisor logs the refused participants. The same
// rogue without a certificate against a run with --security off must succeed (it reads the run
// and changes what is flown, or stops it), which proves the attack is real.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "../distributed/fault_helpers.hpp"

namespace heli::test {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = kDeploy + "/scenarios/paper.yaml";
const std::string kProfiles = kDeploy + "/dds/profiles.xml";
const std::string kMakePki = kDeploy + "/security/make_pki.sh";
const std::string kRogue = std::string(HELI_TEST_BIN_DIR) + "/heli-rogue";
/// [s] the rogues' own safety limit; they stop when the test creates their stop file.
constexpr const char* kRogueMaxS = "120";

struct Rogue {
  std::string name;
  std::vector<std::string> args;
  pid_t pid{-1};
};

/// Starts of the services in an attacked run. Each participant that joins authenticates with
/// every one already there, intruders included, and Fast DDS 2.9.1 can lose one such handshake
/// for good (README, Security): on a loaded 2-core VM 3 of 19 attacked starts needed another,
/// and two failed in a row twice, so heli-launch's default of 3 is too few here.
constexpr const char* kAttackedStartAttempts = "6";

std::vector<std::string> launch_args(const fs::path& out, const std::string& domain,
                                     const std::string& security) {
  return {"--scenario",
          kScenario,
          "--mode",
          "lockstep",
          "--out",
          out.string(),
          "--domain",
          domain,
          "--security",
          security,
          "--no-plots",
          "--start-attempts",
          kAttackedStartAttempts};
}

void start(Rogue& r, const std::string& domain, const fs::path& dir) {
  std::vector<std::string> args{"--domain",   domain,     "--profiles",  kProfiles,
                                "--duration", kRogueMaxS, "--stop-file", (dir / "stop").string()};
  args.insert(args.end(), r.args.begin(), r.args.end());
  r.pid = spawn_process(kRogue, args, dir / (r.name + ".json"));
  ASSERT_GT(r.pid, 0) << r.name;
}

nlohmann::json finish(Rogue& r, const fs::path& dir) {
  EXPECT_EQ(wait_process(r.pid, std::chrono::seconds(60), std::chrono::seconds(5)), 0) << r.name;
  // The report is the last line that starts with '{'. Fast DDS's own log (coloured, on stdout)
  // may print before or after it: an access-control refusal is logged from its logging thread.
  const std::string text = slurp(dir / (r.name + ".json"));
  std::string report;
  std::istringstream lines(text);
  for (std::string l; std::getline(lines, l);) {
    if (!l.empty() && l.front() == '{') report = l;
  }
  if (report.empty()) {
    ADD_FAILURE() << r.name << " printed no report: " << text;
    return nlohmann::json::object();
  }
  return nlohmann::json::parse(report);
}

/// Every row both recordings hold is identical, and they hold most rows: what was flown is the
/// same (heli::test::compare_rows: a starved supervisor may leave rows out).
void expect_same_flight(const fs::path& a, const fs::path& b) {
  const RowComparison c = compare_rows(a, b);
  EXPECT_EQ(c.differing, 0U) << c.first_difference;
  EXPECT_GT(c.common, c.rows_a / 2) << "rows: " << c.rows_a << " and " << c.rows_b;
  EXPECT_GT(c.common, c.rows_b / 2) << "rows: " << c.rows_a << " and " << c.rows_b;
}

std::uint64_t count(const nlohmann::json& j, const char* key) {
  return j.contains(key) ? j[key].get<std::uint64_t>() : 0U;
}

struct Attack {
  int rc{-1};           ///< heli-launch's exit code
  nlohmann::json seen;  ///< the rogue's report
};

/// Starts the rogues, flies one lockstep run with `security` on `domain` into dir/run, stops them.
std::vector<nlohmann::json> fly_with(std::vector<Rogue>& rogues, const std::string& domain,
                                     const std::string& security, const fs::path& dir, int* rc) {
  const std::set<std::string> shm_before = dds_shm_files();
  for (Rogue& r : rogues) start(r, domain, dir);
  *rc = run_launch(launch_args(dir / "run", domain, security), dir / "launch.txt");
  std::ofstream(dir / "stop").put('\n');
  std::vector<nlohmann::json> reports;
  for (Rogue& r : rogues) reports.push_back(finish(r, dir));
  // An intruder that keeps writing to a port whose owner left can make Fast DDS mark the port
  // unhealthy, and 2.9.1 never unlinks such a port (Port::~Port): nobody is left to remove it
  // but this test, which does, so that no later test on this machine meets it.
  for (const std::string& f : left_behind(shm_before, std::stol(domain), std::stol(domain))) {
    std::error_code ec;
    if (port_file_domain(f)) fs::remove(fs::path("/dev/shm") / f, ec);
  }
  return reports;
}

/// One rogue without a certificate against a run with --security off.
Attack insecure_attack(const std::string& name, std::vector<std::string> rogue_args,
                       const std::string& domain) {
  const fs::path dir = fresh_dir("heli_security_" + std::string(name));
  rogue_args.insert(rogue_args.begin(), {"--security", "off"});
  std::vector<Rogue> rogues{{"no_certificate", rogue_args}};
  Attack a;
  a.seen = fly_with(rogues, domain, "off", dir, &a.rc).front();
  EXPECT_TRUE(contains(slurp(dir / "launch.txt"), "DDS-Security is off"))
      << "heli-launch did not warn that security was off";
  return a;
}

class Rogues : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // The run's material is the build's (heli_security_material); the other CA is made here.
    other_ca_ = fresh_dir("heli_security_other_ca") / "pki";
    ASSERT_EQ(std::system((kMakePki + " " + other_ca_.string() + " 2>/dev/null").c_str()), 0);
    solo_ = fresh_dir("heli_security_solo");
    ASSERT_EQ(run_launch(launch_args(solo_, "170", "auto"), solo_ / "launch.txt"), 0)
        << run_logs(solo_ / "launch.txt", solo_);
  }
  static inline fs::path other_ca_;
  static inline fs::path solo_;
};

TEST_F(Rogues, NoneOfThreeIntrudersReachesASecureRun) {
  // GIVEN a secure run (default security) and three intruders started before it
  const fs::path dir = fresh_dir("heli_security_attacked");
  std::vector<Rogue> rogues{
      {"no_certificate", {"--security", "off"}},
      {"other_ca",
       {"--security", "auth", "--security-dir", other_ca_.string(), "--identity", "controller"}},
      {"no_permission",
       {"--security", "auth", "--security-dir", std::string(HELI_SECURITY_DIR), "--identity",
        "sensors"}}};

  // WHEN the run flies with them on its domain
  int rc = -1;
  const std::vector<nlohmann::json> reports = fly_with(rogues, "171", "auto", dir, &rc);

  // THEN it completes exactly as without them
  ASSERT_EQ(rc, 0) << run_logs(dir / "launch.txt", dir / "run");
  EXPECT_TRUE(contains(slurp(dir / "run" / "summary.json"), "\"status\": \"completed\""));
  expect_same_flight(solo_ / "timeseries.csv", dir / "run" / "timeseries.csv");
  // AND the intruders without a valid identity read nothing and matched no reader
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& j = reports[i];
    SCOPED_TRACE(rogues[i].name + ": " + j.dump());
    EXPECT_EQ(count(j, "plant_states_read"), 0U);
    EXPECT_EQ(count(j, "mode_commands_read"), 0U);
    EXPECT_EQ(count(j, "run_status_read"), 0U);
    EXPECT_EQ(count(j, "command_readers_matched_max"), 0U);
    EXPECT_EQ(count(j, "mode_readers_matched_max"), 0U);
  }
  // AND the valid identity could not create a writer on the two topics it has no right to
  const auto& np = reports[2];
  SCOPED_TRACE("no_permission: " + np.dump());
  ASSERT_TRUE(np.contains("writers_refused"));
  EXPECT_NE(np["writers_refused"].get<std::string>().find("heli/actuator_command"),
            std::string::npos);
  EXPECT_NE(np["writers_refused"].get<std::string>().find("heli/mode_command"), std::string::npos);
  EXPECT_EQ(count(np, "commands_written"), 0U);
  EXPECT_EQ(count(np, "stop_written"), 0U);
  // AND the supervisor logged the participants Fast DDS refused
  EXPECT_TRUE(contains(slurp(dir / "run" / "supervisor.log"), "DDS-Security refused participant"))
      << run_logs(dir / "launch.txt", dir / "run");
}

TEST_F(Rogues, TheSameIntruderReadsAndCommandsARunWithoutSecurity) {
  // GIVEN a run with --security off and the intruder without a certificate, which starts
  // commanding once the helicopter flies (after 2000 plant states)
  // WHEN the run flies
  const Attack a = insecure_attack("insecure_commands",
                                   {"--stop-attack", "false", "--write-after", "2000"}, "172");

  // THEN the intruder read the plant and its commands reached the plant's reader
  SCOPED_TRACE(a.seen.dump());
  EXPECT_GT(count(a.seen, "plant_states_read"), 2000U);
  EXPECT_GT(count(a.seen, "commands_written"), 0U);
  EXPECT_GT(count(a.seen, "command_readers_matched_max"), 0U);
  // AND the run did not complete as the run without it: the plant (whose input it is) or the
  // supervisor (which records it) saw the second writer on heli/actuator_command, the last line
  // of defence without security, and the run stopped
  EXPECT_NE(a.rc, 0);
  const fs::path run = fs::temp_directory_path() / "heli_security_insecure_commands" / "run";
  const std::string logs = slurp(run / "plant.log") + slurp(run / "supervisor.log");
  EXPECT_TRUE(contains(logs, "heli/actuator_command: 2 writers")) << logs;
}

TEST_F(Rogues, TheSameIntruderStopsARunWithoutSecurity) {
  // GIVEN a run with --security off and the intruder without a certificate, which this time
  // writes no command (its command writer would end the run at arm: the plant's and the
  // supervisor's single-writer guards)
  // WHEN the run starts
  const Attack a = insecure_attack("insecure_stop", {"--write-after", "1000000000"}, "173");

  // THEN the intruder learnt the run id, its mode = stop reached the services and the run did
  // not complete
  SCOPED_TRACE(a.seen.dump());
  EXPECT_GT(count(a.seen, "mode_commands_read"), 0U);
  EXPECT_EQ(count(a.seen, "stop_written"), 1U);
  EXPECT_GT(count(a.seen, "mode_readers_matched_max"), 0U);
  EXPECT_NE(a.rc, 0);
}

}  // namespace
}  // namespace heli::test
