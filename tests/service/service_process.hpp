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
#include "process.hpp"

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

}  // namespace heli::test
