#include "heli/runtime/options.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "heli/config/run_yaml.hpp"
#include "heli/config/yaml_reader.hpp"
#include "heli/runtime/logging.hpp"
#include "heli/runtime/pacer.hpp"
#include "heli/scenario/scenario.hpp"
#include "heli/util/enum_names.hpp"

namespace heli::runtime {
namespace {

// Participant profiles of deploy/dds/profiles.xml for the containers of deploy/compose/.
constexpr const char* kProfileComposeBridge = "compose_bridge";
constexpr const char* kProfileComposeBridgeDs = "compose_bridge_ds";

std::string default_profiles_file() {
  return (std::filesystem::path(deploy_dir()) / "dds" / "profiles.xml").string();
}

}  // namespace

std::string deploy_dir() {
  if (const char* dir = std::getenv(kDeployDirEnv); dir != nullptr && dir[0] != '\0') return dir;
  return HELI_DEPLOY_DIR_DEFAULT;
}

constexpr auto kClockModeNames = util::enum_names<dds::ClockMode>("realtime", "lockstep");
// A wire code added to heli/dds/codes.hpp without a name here fails to compile.
static_assert(sizeof(kClockModeNames.names) / sizeof(kClockModeNames.names[0]) ==
              dds::kClockModeMax + 1U);

const char* to_string(dds::ClockMode c) noexcept {
  return util::name_of(kClockModeNames, c);
}

void add_common_options(CLI::App& app, ServiceOptions& o, bool with_out) {
  app.add_option("--scenario", o.scenario_file,
                 "scenario YAML (durations [s], rates [Hz]), e.g. deploy/scenarios/paper.yaml")
      ->required();
  app.add_option("--preset", o.preset,
                 "controller preset replacing the scenario's: a name (paper, tuned: "
                 "deploy/config/controller/NAME.yaml) or a YAML file, as heli-sim --preset");
  app.add_option("--duration", o.duration_s,
                 "[s] simulated duration replacing the scenario's duration_s (> 0; benchmarks)");
  app.add_option("--mode", o.mode,
                 "clock mode: lockstep (the plant steps when the command for its step arrived; "
                 "deterministic, faster than real time) or realtime (plant paced by steady_clock "
                 "at plant_rate_hz)")
      ->capture_default_str();
  app.add_option("--domain", o.domain_id,
                 "DDS domain id 0..232 (default: env HELI_DOMAIN_ID, else 42)");
  app.add_option("--profile", o.profile,
                 "participant profile in the profiles file: shm or udp_loopback (both stay on "
                 "this host); lan (one interface, unicast to named peer hosts) from a file made "
                 "by deploy/dds/make_lan_profiles.sh; in the heli container image also "
                 "compose_bridge or compose_bridge_ds (deploy/compose/)")
      ->capture_default_str();
  app.add_option("--loop-qos", o.loop_qos,
                 "QoS profile of the loop topics (plant state, sensor samples, commands, "
                 "references): loop_stream (SHM data-sharing where possible) or loop_stream_copy "
                 "(no data-sharing)")
      ->capture_default_str();
  app.add_option("--profiles", o.profiles_file,
                 "Fast DDS XML profiles file (default: $HELI_DEPLOY_DIR/dds/profiles.xml, else "
                 "the source tree's deploy/dds/profiles.xml)");
  app.add_option("--run-id", o.run_id,
                 "run id: the services of one run share it, and endpoints match only within "
                 "their run's DDS partition heli.run.<id> (heli-launch draws a random id when "
                 "none is given; a service on its own uses 1)")
      ->capture_default_str()
      ->each([&o](const std::string&) { o.run_id_given = true; });
  app.add_option("--security", o.security,
                 "DDS-Security level (README, Security): auto (by profile: auth on shm, sign on "
                 "udp_loopback, encrypt on lan and compose_*), off (plain DDS: anyone on the "
                 "host or network can read and command the run), auth (authentication and "
                 "access control), sign (auth + every message signed), encrypt (auth + every "
                 "message encrypted); default: env HELI_SECURITY, else auto")
      ->capture_default_str();
  app.add_option(
      "--security-dir", o.security_dir,
      "folder of certificates and signed documents made by "
      "deploy/security/make_pki.sh (default: env HELI_SECURITY_DIR, else build/security)");
  app.add_option("--identity", o.identity,
                 "certificate name in the security folder (default: the program's own, e.g. "
                 "plant; a HIL bridge uses one issued for it: make_pki.sh issue DIR NAME plant)");
  app.add_option("--log-level", o.log_level, std::string("log level: ") + kLogLevels)
      ->capture_default_str();
  app.add_option("--rt-priority", o.rt_priority,
                 "run the process (and the DDS threads it starts) with SCHED_FIFO at this "
                 "priority, 1..99 (needs root or CAP_SYS_NICE); 0 = the normal scheduler. "
                 "Cuts deadline misses under CPU load: README, Benchmarks")
      ->capture_default_str();
  if (with_out) {
    app.add_option("--out", o.out_dir, "output folder (created if missing)")->required();
  }
}

void add_stats_option(CLI::App& app, ServiceOptions& o) {
  app.add_option("--stats", o.stats_file,
                 "at stop, write the loop's latency channels [us], CPU %, peak RSS and heap "
                 "allocations of the run to this JSON file, and every sample [ns] to "
                 "<name>.samples.csv next to it (NAME.stats.json -> NAME.samples.csv)");
}

run::RunInputs load_inputs(const ServiceOptions& o) {
  run::RunInputs in = config::load_run_inputs(o.scenario_file, o.preset_file);
  if (o.duration_s > 0.0) {
    in.scenario.duration_s = o.duration_s;
    try {
      scenario::validate(in.scenario);  // e.g. shorter than one plant step
    } catch (const std::invalid_argument& e) {
      throw config::ConfigError("--duration (replacing " + o.scenario_file +
                                "'s duration_s): " + e.what());
    }
  }
  return in;
}

void resolve(ServiceOptions& o) {
  if (o.scenario_file.empty()) {
    throw std::invalid_argument("--scenario: got \"\", accepted: a scenario YAML file");
  }
  if (!std::filesystem::is_regular_file(o.scenario_file)) {
    throw std::invalid_argument("--scenario: got \"" + o.scenario_file +
                                "\", accepted: an existing file");
  }
  o.preset_file.clear();
  if (!o.preset.empty()) {
    try {
      o.preset_file = config::resolve_preset(o.preset);  // its message names --preset
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(e.what());
    }
  }
  if (o.mode == "lockstep") {
    o.clock = dds::ClockMode::kLockstep;
  } else if (o.mode == "realtime") {
    o.clock = dds::ClockMode::kRealtime;
  } else {
    throw std::invalid_argument("--mode: got \"" + o.mode + "\", accepted: realtime, lockstep");
  }
  o.domain_id = dds::resolve_domain_id(
      o.domain_id == kDomainNotGiven ? std::nullopt : std::optional<long>(o.domain_id), "--domain");
  // The compose_ profiles (deploy/compose/) only in the heli image: they use every interface of
  // their network namespace, which on a host is every interface of the machine.
  const bool compose_profile =
      o.profile == kProfileComposeBridge || o.profile == kProfileComposeBridgeDs;
  if (dds::container_only_profile(o.profile) && !dds::in_heli_container()) {
    throw std::invalid_argument("--profile: got \"" + o.profile +
                                "\", which only the heli image accepts (it sets " +
                                dds::kInContainerEnv + "=1); accepted here: " + dds::kProfileShm +
                                ", " + dds::kProfileUdpLoopback + ", " + dds::kProfileLan);
  }
  if (!compose_profile && o.profile != dds::kProfileShm && o.profile != dds::kProfileUdpLoopback &&
      o.profile != dds::kProfileLan) {
    throw std::invalid_argument(
        "--profile: got \"" + o.profile + "\", accepted: " + dds::kProfileShm + ", " +
        dds::kProfileUdpLoopback + ", " + dds::kProfileLan +
        " (from deploy/dds/make_lan_profiles.sh; in the " + "heli image also " +
        kProfileComposeBridge + ", " + kProfileComposeBridgeDs + ")");
  }
  if (o.loop_qos != dds::kQosLoopStream && o.loop_qos != dds::kQosLoopStreamCopy) {
    throw std::invalid_argument("--loop-qos: got \"" + o.loop_qos + "\", accepted: " +
                                dds::kQosLoopStream + ", " + dds::kQosLoopStreamCopy);
  }
  if (!(o.duration_s == 0.0 || (o.duration_s > 0.0 && std::isfinite(o.duration_s)))) {
    throw std::invalid_argument("--duration: got " + std::to_string(o.duration_s) +
                                ", accepted: > 0 [s] (or leave it out for the scenario's)");
  }
  if (o.rt_priority < 0 || o.rt_priority > kMaxRtPriority) {
    throw std::invalid_argument("--rt-priority: got " + std::to_string(o.rt_priority) +
                                ", accepted: 0 (normal scheduler) or 1.." +
                                std::to_string(kMaxRtPriority) + " (SCHED_FIFO)");
  }
  if (o.security == "auto") {
    if (const char* env = std::getenv(dds::kSecurityEnv); env != nullptr && env[0] != '\0') {
      o.security = env;
    }
  }
  o.security_level = dds::parse_security_level(o.security, o.profile, "--security");
  if (o.security_dir.empty()) {
    const char* env = std::getenv(dds::kSecurityDirEnv);
    o.security_dir = env != nullptr && env[0] != '\0' ? env : HELI_SECURITY_DIR_DEFAULT;
  }
  if (o.profiles_file.empty()) o.profiles_file = default_profiles_file();
  if (!std::filesystem::is_regular_file(o.profiles_file)) {
    throw std::invalid_argument("--profiles: got \"" + o.profiles_file +
                                "\", accepted: an existing Fast DDS XML profiles file");
  }
  (void)parse_log_level(o.log_level);  // throws naming the value
}

dds::ParticipantOptions participant_options(const ServiceOptions& o) {
  dds::ParticipantOptions p;
  p.profiles_file = o.profiles_file;
  p.profile = o.profile;
  p.domain_id = o.domain_id;
  p.partition = run_partition(o.run_id);
  p.security.level = o.security_level;
  p.security.dir = o.security_dir;
  p.security.identity = o.identity;
  return p;
}

std::string run_partition(std::uint32_t run_id) {
  return kRunPartitionPrefix + std::to_string(run_id);
}

std::string security_off_warning() {
  return "DDS-Security is off (--security off / HELI_SECURITY=off): any process that reaches "
         "this run's transport can read every topic and command the helicopter";
}

std::vector<std::string> common_args(const ServiceOptions& o) {
  std::vector<std::string> args{"--scenario", o.scenario_file};
  // The resolved file: every service flies the very preset the launcher checked, whatever its
  // working directory.
  if (!o.preset_file.empty()) args.insert(args.end(), {"--preset", o.preset_file});
  if (o.duration_s > 0.0) {
    std::ostringstream d;
    d << std::setprecision(17) << o.duration_s;  // every service plans the same step count
    args.insert(args.end(), {"--duration", d.str()});
  }
  args.insert(args.end(),
              {"--mode", o.mode, "--domain", std::to_string(o.domain_id), "--profile", o.profile,
               "--loop-qos", o.loop_qos, "--profiles", o.profiles_file, "--run-id",
               std::to_string(o.run_id), "--log-level", o.log_level, "--security",
               dds::to_string(o.security_level), "--security-dir", o.security_dir});
  if (o.rt_priority > 0) args.insert(args.end(), {"--rt-priority", std::to_string(o.rt_priority)});
  return args;
}

}  // namespace heli::runtime
