#pragma once
// heli-launch: runs one distributed run as four processes (posix_spawn), each with the same
// common arguments and its stdout/stderr in OUT/<service>.log (the supervisor writes that file
// itself; its console goes to OUT/supervisor.console.log); waits for the supervisor, then up
// to kLingerS for the others, then SIGTERM, then SIGKILL.
#include <string>

#include "heli/runtime/options.hpp"
#include "heli/runtime/process.hpp"

namespace heli::launch {

struct LaunchOptions {
  runtime::ServiceOptions common;  ///< the shared command line (resolved)
  std::string bin_dir;             ///< folder of the heli-* binaries; "" = this binary's folder
  /// [s] passed to heli-supervisor --startup-timeout. Shorter than the supervisor's own 30 s: a
  /// start that failed is tried again (start_attempts), and every service is up within a few
  /// seconds even on a loaded 2-core machine.
  double startup_timeout_s{10.0};
  /// Starts of the four services, with fresh participants each time, before a run that never
  /// reached mode = run is given up (>= 1; heli-launch accepts up to 10).
  int start_attempts{runtime::kStartAttempts};
  bool no_plots{false};  ///< passed to heli-supervisor
  /// The plant process: a program name in bin_dir (heli-plant, heli-plant-linear) or a path to
  /// any program that serves the plant contract (docs/hil-contract.md), e.g. a hardware bridge.
  /// It gets the common arguments like the other services.
  std::string plant{"heli-plant"};
};

/// The program run as the plant: `plant` itself if it names a path (contains '/'), else
/// bin_dir/plant. Throws std::invalid_argument naming --plant if it is not an executable file.
std::string plant_executable(const std::string& plant, const std::string& bin_dir);

/// The last line of `log_file` tagged [error] or [critical] (searched in its last 64 KiB), else
/// its last non-blank line, else "" (no such file): why a service exited 1, 2 or 4, which
/// heli-launch repeats on its own terminal.
std::string last_error_line(const std::string& log_file);

/// [s] the other services may take to exit after the supervisor.
constexpr double kLingerS = 10.0;
/// [s] between SIGTERM and SIGKILL.
constexpr double kTermGraceS = 3.0;

/// Runs the four services; returns the supervisor's exit code if non-zero, else the first
/// non-zero of plant, sensors, controller (128 + signal for a killed process), else 0.
int run_launch(const LaunchOptions& o);

}  // namespace heli::launch
