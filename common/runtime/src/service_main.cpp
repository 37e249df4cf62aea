#include "heli/runtime/service_main.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include "heli/dds/thread_fault.hpp"
#include "heli/runtime/logging.hpp"
#include "heli/runtime/pacer.hpp"
#include "heli/runtime/stats.hpp"

namespace heli::runtime {

void exit_after_thread_fault(spdlog::logger& log, const std::string& who, int rc) {
  const int code = dds::thread_fault_exit_code(rc);
  log.error(
      "{}: a Fast DDS thread was lost ({}): a peer process died holding a shared-memory lock "
      "of ours (Fast DDS 2.9.1 data-sharing); results written, exit {}",
      who, dds::thread_fault_what(), code);
  log.flush();
  dds::exit_after_thread_fault(code);
}

int service_main(int argc, char** argv, const ServiceSpec& spec, const ServiceBody& body) {
  CLI::App app{spec.description, spec.name};
  ServiceOptions opts;
  add_common_options(app, opts, spec.with_out);
  add_stats_option(app, opts);
  if (spec.extra_options) spec.extra_options(app);
  app.footer(
      "Exit codes: 0 clean stop (mode=stop or SIGINT/SIGTERM); 1 bad input (the message names "
      "the option or file field); 2 DDS or run-time failure; 3 failsafe or criteria missed;\n"
      "4 results could not be written (the --stats file is checked before the run); 5 the "
      "supervisor's heartbeat was lost (stopped on our own).");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitConfig;
  }
  try {
    resolve(opts);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", spec.name.c_str(), e.what());
    return kExitConfig;
  }
  if (opts.identity.empty()) opts.identity = spec.identity;
  try {
    prepare_stats_file(opts);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: --stats: %s\n", spec.name.c_str(), e.what());
    return kExitOutput;
  }
  auto log = make_logger(spec.name, opts.log_level);
  if (opts.security_level == dds::SecurityLevel::kOff) {
    log->warn("{}: {}", spec.name, security_off_warning());
  }
  run::RunInputs inputs;
  try {
    inputs = load_inputs(opts);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return kExitConfig;
  }
  log->info(
      "{}: scenario '{}' ({}, {:.3f} s), {} mode, run id {}, domain {}, profile {}, loop QoS "
      "{} ({}), DDS-Security {} (identity '{}', {})",
      spec.name, inputs.scenario.name, opts.scenario_file, inputs.scenario.duration_s, opts.mode,
      opts.run_id, opts.domain_id, opts.profile, opts.loop_qos, opts.profiles_file,
      dds::to_string(opts.security_level), opts.identity, opts.security_dir);
  if (!set_timer_slack()) log->warn("{}: timer slack not lowered (prctl refused)", spec.name);
  try {
    set_rt_priority(opts.rt_priority);  // before the participant: its threads inherit it
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return kExitConfig;
  }
  if (opts.rt_priority > 0) log->info("{}: SCHED_FIFO priority {}", spec.name, opts.rt_priority);
  int rc = kExitRuntime;
  try {
    dds::WaitSet ws;
    dds::StopSignals signals(ws);  // first: DDS threads inherit the blocked SIGINT/SIGTERM
    dds::ParticipantOptions popts = participant_options(opts);
    popts.on_refused = [log](const std::string& guid) {
      log->warn("DDS-Security refused participant {} (failed authentication or access control)",
                guid);
    };
    dds::Participant participant(popts);
    ServiceContext ctx{participant, ws, signals, opts, inputs, log};
    try {
      rc = body(ctx);
    } catch (const std::invalid_argument& e) {
      log->error("{}", e.what());
      rc = kExitConfig;
    }
    dds::results_written(rc);
    // The body stopped as on SIGTERM and wrote its results; no DDS entity may be deleted.
    if (dds::thread_fault()) exit_after_thread_fault(*log, spec.name, rc);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    rc = kExitRuntime;
  }
  log->info("{}: exit {}", spec.name, rc);
  return rc;
}

}  // namespace heli::runtime
