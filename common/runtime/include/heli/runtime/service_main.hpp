#pragma once
// The common main() of a service process: parse the common command line (plus the service's
// own options), validate, set up the logger, load the run inputs (load_run_inputs of the
// scenario), block SIGINT/SIGTERM into a WaitSet (StopSignals, before any DDS thread exists),
// create the one participant, then hand over to the service. Errors before the run exit with
// kExitConfig (bad input, the message names the field) or kExitRuntime (DDS refused).
#include <spdlog/logger.h>

#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "heli/dds/participant.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/run/run_inputs.hpp"
#include "heli/runtime/options.hpp"

namespace heli::runtime {

/// What the service's own part gets; it returns the process exit code.
struct ServiceContext {
  dds::Participant& participant;
  dds::WaitSet& wait_set;
  const dds::StopSignals& signals;
  const ServiceOptions& options;
  const run::RunInputs& inputs;
  std::shared_ptr<spdlog::logger> log;
};
using ServiceBody = std::function<int(ServiceContext&)>;

struct ServiceSpec {
  ServiceSpec(std::string program, std::string certificate, std::string help)
      : name(std::move(program)), identity(std::move(certificate)), description(std::move(help)) {}

  std::string name;         ///< program and logger name, e.g. "heli-plant"
  std::string identity;     ///< DDS-Security certificate name, e.g. "plant" (--identity overrides)
  std::string description;  ///< --help text (units where they apply)
  bool with_out{false};     ///< adds the required --out DIR option
  /// Adds the service's own options to the app (optional).
  std::function<void(CLI::App&)> extra_options;
};

/// Ends the process of `who` after a lost Fast DDS thread (heli/dds/thread_fault.hpp), once its
/// results are written: logs what happened and the exit code (`rc`, or kExitRuntime for 0),
/// flushes the log, exits without deleting any DDS entity.
[[noreturn]] void exit_after_thread_fault(spdlog::logger& log, const std::string& who, int rc);

/// Runs the whole process; returns the exit code. Exceptions of `body` that escape are logged
/// and give kExitConfig for std::invalid_argument (configuration), else kExitRuntime.
int service_main(int argc, char** argv, const ServiceSpec& spec, const ServiceBody& body);

/// The whole main() of a loop service whose App names itself (kName, kIdentity, kHelp), is
/// built from (participant, wait set, options, run inputs, log) and flies with run().
template <typename App>
int service_main_of(int argc, char** argv) {
  const ServiceSpec spec{App::kName, App::kIdentity, App::kHelp};
  return service_main(argc, argv, spec, [](ServiceContext& c) {
    App app(c.participant, c.wait_set, c.options, c.inputs, c.log);
    return app.run();
  });
}

}  // namespace heli::runtime
