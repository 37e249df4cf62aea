#pragma once
// Helpers of the service tests: start a service binary as a child process, wait for it with a
// safety timeout, list the Fast DDS files in /dev/shm. The timeouts are safety nets only (a broken
// service fails the test instead of hanging it); no test asserts on timing.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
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

/// The run id of a service started without --run-id (heli::runtime::kDefaultRunId).
constexpr std::uint32_t kServiceRunId = 1;

inline std::string service_binary(const std::string& name) {
  return std::string(HELI_BIN_DIR) + "/" + name;
}

/// The test's own participant, in the supervisor's role: the services' default security (auth
/// on shm, the build's material) with the supervisor's identity, in the partition of run id 1
/// (the id of a service started without --run-id). `secure` false: plain DDS, for a test that
/// also plays a role no identity combines with the supervisor's (its service then runs with
/// --security off).
inline dds::ParticipantOptions test_participant(int domain, bool secure = true) {
  dds::ParticipantOptions o;
  o.profiles_file = kProfilesFile;
  o.profile = "shm";
  o.domain_id = domain;
  o.partition = std::string("heli.run.") + std::to_string(kServiceRunId);
  if (secure) o.security = {dds::SecurityLevel::kAuth, HELI_SECURITY_DIR, "supervisor"};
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
