#include "heli/runtime/security_material.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <random>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace heli::runtime {
namespace {

/// Runs argv (argv[0] a path) and returns its exit status, or -1 when it could not start.
int run_and_wait(std::vector<std::string> argv) {
  std::vector<char*> cargv;
  for (std::string& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv.front().c_str(), nullptr, nullptr, cargv.data(), environ) != 0) {
    return -1;
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

bool ensure_security_material(dds::SecurityLevel level, const std::string& dir) {
  if (level == dds::SecurityLevel::kOff) return false;
  const std::string script =
      (std::filesystem::path(deploy_dir()) / "security" / "make_pki.sh").string();
  if (run_and_wait({script, "check", dir}) == 0) return false;
  const int rc = run_and_wait({script, dir});
  if (rc != 0) {
    throw std::runtime_error("DDS-Security material: '" + script + " " + dir + "' failed (status " +
                             std::to_string(rc) + "); fix it, or run with --security off");
  }
  return true;
}

std::uint32_t random_run_id() {
  std::random_device rd;
  std::uniform_int_distribution<std::uint32_t> pick(kDefaultRunId + 1U, UINT32_MAX);
  return pick(rd);
}

}  // namespace heli::runtime
