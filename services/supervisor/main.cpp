// heli-supervisor: thin main; the run lives in supervisor_app.cpp.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "cli_parse.hpp"
#include "supervisor_app.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "heli-supervisor: starts, watches and records a distributed run of heli-plant,\n"
      "heli-sensors and heli-controller over DDS. Waits for their heartbeats, arms, runs\n"
      "(publishing the attitude reference of every plant step), stops, and writes\n"
      "OUT/timeseries.csv (SI units), OUT/summary.json (metrics in deg and s, plus a 'timing'\n"
      "object in us), OUT/heartbeats.csv (every heartbeat taken), OUT/supervisor.log and plots."};
  heli::supervisor::SupervisorOptions o;
  heli::runtime::add_common_options(app, o.common, /*with_out=*/true);
  heli::runtime::add_stats_option(app, o.common);
  app.add_option("--startup-timeout", o.startup_timeout_s,
                 "[s] wait for the three services' heartbeats (default 30)");
  app.add_option(
      "--match-timeout", o.match_timeout_s,
      "[s] wait for the loop topics to match and every service to acknowledge arm (default 5)");
  app.add_flag("--no-plots", o.no_plots, "skip the PNG plots");
  app.footer(
      "Exit codes: 0 run completed and met the scenario's criteria; 1 bad input; 2 a service\n"
      "did not start or a topic did not match (the message names it); 3 failsafe stop,\n"
      "divergence or a missed criterion, or stopped by a signal; 4 results could not be\n"
      "written (also: --out cannot be created; checked before anything starts).\n"
      "SIGINT/SIGTERM during the run: the supervisor stops the services and writes what it\n"
      "recorded so far (timeseries.csv, summary.json with status \"aborted\" and an\n"
      "abort_reason naming the stop signal), then exits 3.");
  if (const auto rc = heli::tools::parse_command_line(app, argc, argv)) return *rc;
  try {
    heli::runtime::resolve(o.common);
    heli::supervisor::validate(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heli-supervisor: %s\n", e.what());
    return heli::runtime::kExitConfig;
  }
  return heli::supervisor::run_supervisor(o);
}
