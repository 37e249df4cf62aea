#include "heli/runtime/service_main.hpp"

#include <cstdio>
#include <exception>
#include <stdexcept>

#include "heli/config/run_yaml.hpp"
#include "heli/runtime/logging.hpp"

namespace heli::runtime {

int service_main(int argc, char** argv, const ServiceSpec& spec, const ServiceBody& body) {
  CLI::App app{spec.description, spec.name};
  ServiceOptions opts;
  add_common_options(app, opts, spec.with_out);
  if (spec.extra_options) spec.extra_options(app);
  app.footer(
      "Exit codes: 0 clean stop (mode=stop or SIGINT/SIGTERM); 1 bad input (the message names "
      "the option or file field); 2 DDS or run-time failure; 3 failsafe or criteria missed.");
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
  auto log = make_logger(spec.name, opts.log_level);
  sim::RunInputs inputs;
  try {
    inputs = config::load_run_inputs(opts.scenario_file, opts.preset_file);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return kExitConfig;
  }
  log->info("{}: scenario '{}' ({}), {} mode, run id {}, domain {}, profile {} ({})", spec.name,
            inputs.scenario.name, opts.scenario_file, opts.mode, opts.run_id, opts.domain_id,
            opts.profile, opts.profiles_file);
  int rc = kExitRuntime;
  try {
    dds::WaitSet ws;
    dds::StopSignals signals(ws);  // first: DDS threads inherit the blocked SIGINT/SIGTERM
    dds::Participant participant(participant_options(opts));
    ServiceContext ctx{participant, ws, signals, opts, inputs, log};
    try {
      rc = body(ctx);
    } catch (const std::invalid_argument& e) {
      log->error("{}", e.what());
      rc = kExitConfig;
    }
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    rc = kExitRuntime;
  }
  log->info("{}: exit {}", spec.name, rc);
  return rc;
}

}  // namespace heli::runtime
