#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "heli/report/report.hpp"

extern char** environ;

namespace heli::report {

// Debian's matplotlib lives with the system interpreter; a pyenv or venv python on PATH may
// lack it, so the path is fixed (the README's stack: python3-matplotlib with /usr/bin/python3).
constexpr const char* kPython = "/usr/bin/python3";

int run_python_script(const char* env_override, const std::string& compiled_in,
                      const std::vector<std::string>& args, std::string& error) {
  if (!std::filesystem::exists(kPython)) {
    error = std::string(kPython) + " not found: install python3-matplotlib to get the plots";
    return 127;
  }
  // The environment variable replaces the source tree's script compiled in: binaries moved
  // elsewhere (the heli image's prebuilt stage) name where the script went.
  const char* env_script = env_override != nullptr ? std::getenv(env_override) : nullptr;
  std::string script = (env_script != nullptr && *env_script != '\0') ? env_script : compiled_in;
  // No shell: every argument reaches the script as one argument, whatever it contains.
  std::string python = kPython;
  std::vector<std::string> storage(args);
  std::vector<char*> argv{python.data(), script.data()};
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, kPython, nullptr, nullptr, argv.data(), environ) != 0) {
    error = "cannot start " + python + " " + script;
    return 126;
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) {
    error = "lost the plot process";
    return 1;
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  if (code != 0) error = "plot script failed (exit " + std::to_string(code) + "): " + script;
  return code;
}

int write_plots(const std::string& run_dir, std::string& error) {
  return run_python_script("HELI_PLOT_SCRIPT", HELI_PLOT_SCRIPT, {run_dir}, error);
}

}  // namespace heli::report
