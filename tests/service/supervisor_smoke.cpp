// service.supervisor.smoke: heli-supervisor alone on its domain (140). With no plant, sensors or
// controller it must give up after --startup-timeout, exit 2 (kExitRuntime) with a message naming
// every missing service, and leave no DDS files in /dev/shm. Bad input is refused before any DDS
// entity: a bad option (--startup-timeout, --preset) with exit 1, an --out that cannot be created
// with exit 4. Asserts codes and text only; the timeout is a property of the binary, not something
// the test measures.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "process.hpp"

extern char** environ;

namespace {

using heli::test::dds_shm_files;

const std::string kSupervisor = std::string(HELI_BIN_DIR) + "/heli-supervisor";
const std::string kScenario = std::string(HELI_DEPLOY_DIR) + "/scenarios/paper.yaml";
constexpr const char* kDomain = "140";
constexpr int kExitConfig = 1;   // heli::runtime::kExitConfig
constexpr int kExitRuntime = 2;  // heli::runtime::kExitRuntime
constexpr int kExitOutput = 4;   // heli::runtime::kExitOutput

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs heli-supervisor with `args`, stdout and stderr into `output`; returns its exit code
/// (128 + signal if killed, -1 if it could not be started).
int run_supervisor(std::vector<std::string> args, const std::filesystem::path& output) {
  args.insert(args.begin(), kSupervisor);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, kSupervisor.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("heli_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

struct Outcome {
  int code{-1};
  std::string output;  ///< stdout and stderr
};

/// Runs the supervisor on the paper scenario with an --out in a fresh folder `name` and the
/// `extra` options; the folder is removed afterwards.
Outcome run_with(const std::string& name, std::vector<std::string> extra) {
  const auto dir = temp_dir(name);
  std::vector<std::string> args{"--scenario", kScenario, "--domain",
                                kDomain,      "--out",   (dir / "out").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  Outcome r;
  r.code = run_supervisor(args, dir / "output.txt");
  r.output = read_file(dir / "output.txt");
  std::filesystem::remove_all(dir);
  return r;
}

TEST(SupervisorSmoke, GivenNoOtherService_WhenStartupTimeoutPasses_ThenExitsNonZeroNamingAll) {
  // GIVEN an empty domain and a 2 s start-up timeout
  const auto dir = temp_dir("supervisor_smoke");
  const auto before = dds_shm_files();
  // WHEN the supervisor runs alone
  const int code = run_supervisor({"--scenario", kScenario, "--domain", kDomain, "--out",
                                   (dir / "out").string(), "--startup-timeout", "2"},
                                  dir / "output.txt");
  // THEN it exits with the start-up failure code, naming the three missing services
  EXPECT_EQ(code, kExitRuntime);
  const std::string output = read_file(dir / "output.txt");
  EXPECT_NE(output.find("start-up timeout"), std::string::npos) << output;
  const auto line_start = output.find("no heartbeat from");
  ASSERT_NE(line_start, std::string::npos) << output;
  const std::string line = output.substr(line_start, output.find('\n', line_start) - line_start);
  EXPECT_NE(line.find("plant"), std::string::npos) << line;
  EXPECT_NE(line.find("sensors"), std::string::npos) << line;
  EXPECT_NE(line.find("controller"), std::string::npos) << line;
  // ... and the same in its own log file, with nothing left in /dev/shm
  EXPECT_NE(read_file(dir / "out" / "supervisor.log").find("no heartbeat from"), std::string::npos);
  const auto after = dds_shm_files();
  for (const std::string& f : after) {
    EXPECT_TRUE(before.count(f) == 1U) << "left in /dev/shm: " << f;
  }
  std::filesystem::remove_all(dir);
}

TEST(SupervisorSmoke, GivenNegativeStartupTimeout_WhenStarted_ThenExitsOneNamingTheOption) {
  // GIVEN a start-up timeout that is not > 0
  // WHEN the supervisor starts
  const Outcome r = run_with("supervisor_badarg", {"--startup-timeout", "-1"});
  // THEN it refuses with the configuration code and names the option and what is accepted
  EXPECT_EQ(r.code, kExitConfig);
  for (const char* what : {"--startup-timeout", "accepted"}) {
    EXPECT_NE(r.output.find(what), std::string::npos) << what << "\n" << r.output;
  }
}

TEST(SupervisorSmoke, GivenUnknownPreset_WhenStarted_ThenExitsOneNamingPresetValueAndNames) {
  // GIVEN a --preset that is neither a file nor a preset name
  // WHEN the supervisor starts
  const Outcome r = run_with("supervisor_badpreset", {"--preset", "fancy"});
  // THEN it refuses with the configuration code, naming the option, the value and the presets
  EXPECT_EQ(r.code, kExitConfig);
  for (const char* what : {"--preset", "fancy", "paper", "tuned"}) {
    EXPECT_NE(r.output.find(what), std::string::npos) << what << "\n" << r.output;
  }
}

TEST(SupervisorSmoke, GivenOutUnderARegularFile_WhenStarted_ThenExits4NamingOutPathAndOsError) {
  // GIVEN an output folder that cannot exist: its parent is a regular file
  const auto dir = temp_dir("supervisor_badout");
  std::ofstream(dir / "file") << "not a folder\n";
  const std::string out = (dir / "file" / "out").string();
  // WHEN the supervisor starts with it
  const int code = run_supervisor(
      {"--scenario", kScenario, "--domain", kDomain, "--out", out, "--startup-timeout", "2"},
      dir / "output.txt");
  // THEN it exits with the output code, naming the option, the path and the OS error, and
  // stopped before its DDS participant (whose creation it would log) and its log file
  EXPECT_EQ(code, kExitOutput);
  const std::string output = read_file(dir / "output.txt");
  EXPECT_NE(output.find("--out: " + out), std::string::npos) << output;
  EXPECT_NE(output.find(std::make_error_code(std::errc::not_a_directory).message()),
            std::string::npos)
      << output;
  EXPECT_EQ(output.find("DDS participant"), std::string::npos) << output;
  EXPECT_EQ(output.find("start-up timeout"), std::string::npos) << output;
  std::filesystem::remove_all(dir);
}

}  // namespace
