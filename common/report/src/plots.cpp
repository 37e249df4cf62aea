#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "heli/report/report.hpp"

namespace heli::report {

// Debian's matplotlib lives with the system interpreter; a pyenv or venv python on PATH may
// lack it, so the path is fixed (DEVELOPERS.md).
constexpr const char* kPython = "/usr/bin/python3";

int write_plots(const std::string& run_dir, std::string& error) {
  if (!std::filesystem::exists(kPython)) {
    error = std::string(kPython) + " not found: install python3-matplotlib to get the plots";
    return 127;
  }
  const std::string cmd = std::string(kPython) + " '" + HELI_PLOT_SCRIPT + "' '" + run_dir + "'";
  const int rc = std::system(cmd.c_str());
  const int code = (rc != -1 && WIFEXITED(rc)) ? WEXITSTATUS(rc) : 1;
  if (code != 0) error = "plot script failed (exit " + std::to_string(code) + "): " + cmd;
  return code;
}

}  // namespace heli::report
