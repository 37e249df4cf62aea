// heli-launch: thin main; the process handling lives in launch_app.cpp.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include "cli_parse.hpp"
#include "heli/runtime/process.hpp"
#include "heli/runtime/security_material.hpp"
#include "launch_app.hpp"

namespace {
/// More starts than this would hide a run that cannot start behind minutes of retries.
constexpr int kMaxStartAttempts = 10;
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "heli-launch: runs heli-plant, heli-sensors, heli-controller and heli-supervisor as four\n"
      "processes on one DDS domain, each with the same common options; their output goes to\n"
      "OUT/<service>.log and the supervisor's results to OUT/ (timeseries.csv, summary.json)."};
  heli::launch::LaunchOptions o;
  heli::runtime::add_common_options(app, o.common, /*with_out=*/true);
  app.add_option("--bin-dir", o.bin_dir, "folder of the heli-* binaries (default: heli-launch's)");
  app.add_option(
      "--startup-timeout", o.startup_timeout_s,
      "[s] the supervisor's wait for the services' heartbeats (default 10; a run that did not "
      "start is started again, see --start-attempts)");
  app.add_option("--start-attempts", o.start_attempts,
                 "starts of the four services before a run that never reached mode = run is given "
                 "up (default " +
                     std::to_string(heli::runtime::kStartAttempts) + ", 1.." +
                     std::to_string(kMaxStartAttempts) +
                     "; 1: no retry): the remedy for the Fast DDS 2.9.1 security "
                     "handshake race (README, Security)");
  app.add_flag("--no-plots", o.no_plots, "skip the PNG plots");
  app.add_option("--plant", o.plant,
                 "the plant process: heli-plant (default), heli-plant-linear (independent linear\n"
                 "hover model) or the path of a hardware bridge serving\n"
                 "docs/hil-contract.md");
  app.footer(
      "Exit code: the supervisor's if non-zero (3: failsafe, divergence or missed criterion),\n"
      "else the first non-zero of plant, sensors, controller (128 + N: killed by signal N);\n"
      "1 bad input; 2 a process could not be started.");
  if (const auto rc = heli::tools::parse_command_line(app, argc, argv)) return *rc;
  try {
    heli::runtime::resolve(o.common);
    if (!o.common.run_id_given) o.common.run_id = heli::runtime::random_run_id();
    if (o.start_attempts < 1 || o.start_attempts > kMaxStartAttempts) {
      throw std::invalid_argument("--start-attempts: got " + std::to_string(o.start_attempts) +
                                  ", accepted: 1 to " + std::to_string(kMaxStartAttempts));
    }
    if (!(o.startup_timeout_s > 0.0)) {
      throw std::invalid_argument("--startup-timeout: got " + std::to_string(o.startup_timeout_s) +
                                  ", accepted: > 0 [s]");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heli-launch: %s\n", e.what());
    return heli::runtime::kExitConfig;
  }
  return heli::launch::run_launch(o);
}
