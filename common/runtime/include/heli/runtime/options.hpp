#pragma once
// The command line every service process shares (heli-plant, heli-sensors, heli-controller,
// heli-supervisor, heli-launch): scenario, controller preset and duration overrides, clock mode,
// DDS domain / profile / loop QoS / profiles file, run id, log level, the loop stats file and
// (supervisor, launch) the output folder.
#include <cstdint>
#include <string>
#include <vector>

#include "heli/dds/codes.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/topics.hpp"
#include "heli/run/run_inputs.hpp"
#include "heli/util/exit_codes.hpp"

// CLI11 is only forward-declared: its header costs seconds per translation unit (much more
// under the sanitizers), and only the parsers need it.
namespace CLI {
class App;
}  // namespace CLI

namespace heli::runtime {

// The exit codes (heli/util/exit_codes.hpp), under the names the services use.
using heli::kExitConfig;
using heli::kExitFailsafe;
using heli::kExitOk;
using heli::kExitOutput;
using heli::kExitRuntime;
using heli::kExitSupervisorLost;

/// ServiceOptions::domain_id before resolve(): --domain was not on the line.
constexpr int kDomainNotGiven = -1;
/// Run id of a service started on its own without --run-id (heli-launch draws a random one).
constexpr std::uint32_t kDefaultRunId = 1;
/// Prefix of the DDS partition of a run: every endpoint of run id N is in "heli.run.N", so two
/// runs on one domain never match each other's endpoints.
constexpr const char* kRunPartitionPrefix = "heli.run.";
/// Environment variable naming the deploy/ folder (profiles.xml under dds/).
constexpr const char* kDeployDirEnv = "HELI_DEPLOY_DIR";

struct ServiceOptions {
  std::string scenario_file;                  ///< --scenario (required)
  std::string preset;                         ///< --preset: name or file; "" = scenario's
  std::string preset_file;                    ///< the preset's file, set by resolve()
  std::string mode{"lockstep"};               ///< --mode: realtime | lockstep
  int domain_id{kDomainNotGiven};             ///< --domain, then resolve()d
  std::string profile{dds::kProfileShm};      ///< --profile: shm | udp_loopback
  std::string loop_qos{dds::kQosLoopStream};  ///< --loop-qos: loop_stream | loop_stream_copy
  double duration_s{0.0};                     ///< --duration [s]; 0 = the scenario's
  std::string stats_file;                     ///< --stats: loop stats JSON; "" = none
  int rt_priority{0};  ///< --rt-priority: SCHED_FIFO priority 1..99 of the process; 0 = normal
  std::string profiles_file;            ///< --profiles; "" = default
  std::uint32_t run_id{kDefaultRunId};  ///< --run-id
  bool run_id_given{false};             ///< --run-id was on the line
  std::string security{"auto"};  ///< --security (else HELI_SECURITY): auto|off|auth|sign|encrypt
  std::string security_dir;      ///< --security-dir (else HELI_SECURITY_DIR, else build/security)
  std::string identity;          ///< --identity: certificate name; "" = the program's own
  dds::SecurityLevel security_level{dds::SecurityLevel::kOff};  ///< resolved by resolve()
  std::string log_level{"info"};                                ///< --log-level
  std::string out_dir;                                          ///< --out (supervisor, launch only)
  dds::ClockMode clock{dds::ClockMode::kLockstep};              ///< resolved from mode by resolve()
};

/// Adds --scenario, --preset, --duration, --mode, --domain, --profile, --loop-qos, --profiles,
/// --run-id, --log-level, --rt-priority to `app` (and --out, required, when with_out), bound to
/// `o`. Call resolve() after parsing.
void add_common_options(CLI::App& app, ServiceOptions& o, bool with_out = false);
/// Adds --stats FILE (the services; heli-launch names each service's file itself).
void add_stats_option(CLI::App& app, ServiceOptions& o);

/// The run inputs of `o` (config::load_run_inputs of its scenario and preset) with --duration
/// applied. Throws config::ConfigError naming the file and field.
run::RunInputs load_inputs(const ServiceOptions& o);

/// Resolves the defaults (domain: dds::resolve_domain_id of --domain;
/// profiles file: --profiles, else $HELI_DEPLOY_DIR/dds/profiles.xml, else the source tree's
/// deploy/dds/profiles.xml; preset_file: config::resolve_preset(preset)) and validates every
/// field. Throws std::invalid_argument naming the option, the value and what is accepted, e.g.
/// "--domain: got 300, accepted: an integer in [0, 232]".
void resolve(ServiceOptions& o);

/// The participant options of a resolved ServiceOptions: profile, domain, the run's partition
/// (kRunPartitionPrefix + run id) and DDS-Security with identity `o.identity`.
dds::ParticipantOptions participant_options(const ServiceOptions& o);

/// The deploy/ folder: $HELI_DEPLOY_DIR, else the source tree's.
std::string deploy_dir();

/// The DDS partition of run `run_id`.
std::string run_partition(std::uint32_t run_id);

/// One terminal line when DDS-Security is off: what that exposes.
std::string security_off_warning();

/// The arguments that reproduce `o` on another service's command line (launcher use):
/// --scenario, --preset (the resolved file, when one was given), --duration (when given),
/// --mode, --domain, --profile, --loop-qos, --profiles, --run-id, --log-level, --rt-priority
/// (when > 0), --security (the resolved level), --security-dir (no --out, no --stats, no
/// --identity: each service has its own).
std::vector<std::string> common_args(const ServiceOptions& o);

const char* to_string(dds::ClockMode c) noexcept;

}  // namespace heli::runtime
