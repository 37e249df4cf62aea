#pragma once
// heli-supervisor: starts, watches and records one distributed run.
// Waits for the plant, sensors and controller heartbeats (start-up timeout), arms, waits for the
// loop topics to match, runs, publishes the attitude reference of every plant step, records the
// five loop topics into sim::Row's, stops the run and writes timeseries.csv, summary.json (with a
// "timing" object) and plots. Failsafe: a heartbeat lost (liveliness) or silent for
// kHeartbeatSilenceS during the run stops the run (RunStatus failsafe = stop, exit 3).
// Logged as they happen: every liveliness change of a watched heartbeat (lost: error, regained:
// info) and, at most once a second per topic, a loop topic's growing deadline-missed total.
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "heli/runtime/options.hpp"

namespace heli::supervisor {

struct SupervisorOptions {
  runtime::ServiceOptions common;  ///< the shared command line (resolved)
  double startup_timeout_s{30.0};  ///< [s] wait for the three heartbeats before giving up
  double match_timeout_s{5.0};     ///< [s] wait for the loop topics to match after arm
  bool no_plots{false};            ///< skip the PNG plots
};

/// Steady-clock backstop of the heartbeat watch [s]: 10 heartbeat periods.
constexpr double kHeartbeatSilenceS = 1.0;

/// Validates the supervisor-only fields; throws std::invalid_argument naming the option.
void validate(const SupervisorOptions& o);

/// Runs the supervisor; returns the process exit code (runtime::kExit*). Logs to stderr and
/// OUT/supervisor.log.
int run_supervisor(const SupervisorOptions& o);

}  // namespace heli::supervisor
