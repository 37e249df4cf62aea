#pragma once
// Helpers of the service tests: start a service binary as a child process, wait for it with a
// safety timeout, list the Fast DDS files in /dev/shm. The timeouts are safety nets only (a broken
// service fails the test instead of hanging it); no test asserts on timing.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "heli/dds/participant.hpp"

extern char** environ;

namespace heli::test {

inline const std::string kProfilesFile = std::string(HELI_DEPLOY_DIR) + "/dds/profiles.xml";
inline const std::string kPaperScenario = std::string(HELI_DEPLOY_DIR) + "/scenarios/paper.yaml";

inline std::string service_binary(const std::string& name) {
  return std::string(HELI_BIN_DIR) + "/" + name;
}

inline dds::ParticipantOptions test_participant(int domain) {
  dds::ParticipantOptions o;
  o.profiles_file = kProfilesFile;
  o.profile = "shm";
  o.domain_id = domain;
  return o;
}

/// The common arguments of a service on `domain` with the paper scenario.
/// The services log at warn unless HELI_TEST_SERVICE_LOG_LEVEL says otherwise (debugging).
inline std::vector<std::string> service_args(int domain, const std::string& mode = "lockstep") {
  const char* level = std::getenv("HELI_TEST_SERVICE_LOG_LEVEL");
  return {
      "--scenario", kPaperScenario, "--domain",    std::to_string(domain),           "--mode", mode,
      "--profiles", kProfilesFile,  "--log-level", level != nullptr ? level : "warn"};
}

/// posix_spawn of `path` with `args`; -1 on failure.
inline pid_t spawn_process(const std::string& path, std::vector<std::string> args) {
  args.insert(args.begin(), path);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, path.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

/// The exit code (128 + signal when killed); SIGKILLs it and returns -1 after `timeout`.
inline int wait_process(pid_t pid, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0) return -1;
    if (std::chrono::steady_clock::now() > end) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// Fast DDS files in /dev/shm: port segments, their locks and semaphores, data-sharing pools.
inline std::set<std::string> dds_shm_files() {
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("fastrtps_", 0) == 0 || name.rfind("sem.fastrtps_", 0) == 0 ||
        name.rfind("fast_datasharing_", 0) == 0) {
      files.insert(name);
    }
  }
  return files;
}

inline std::vector<std::string> new_files(const std::set<std::string>& before,
                                          const std::set<std::string>& after) {
  std::vector<std::string> out;
  for (const std::string& f : after) {
    if (before.count(f) == 0U) out.push_back(f);
  }
  return out;
}

}  // namespace heli::test
