// heli-bench: latency benchmarks. First the raw baselines every figure of ours is compared
// against, in the same run on the same machine: a plain UDP ping-pong on 127.0.0.1 and a Fast
// DDS ping-pong between two processes with the loop topics' QoS, per transport and rate. Then
// the distributed system itself (system_runs.hpp): per-hop and end-to-end latency, loop timing
// and cost from each service's loop probe, as ratios to the baseline of the same transport.
// Output: OUT/bench.json (every figure with its unit, the settings and the machine),
// OUT/<run>.csv (every ping's stamps), OUT/system/<run>/ (the runs' logs, stats and samples),
// OUT/bench.md (tables, targets), OUT/*.png (plot_bench.py).
#include <fastrtps/config.h>
#include <pthread.h>
#include <sched.h>
#include <sys/utsname.h>
#include <sys/wait.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "baseline_figures.hpp"
#include "bench_md.hpp"
#include "cli_parse.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/topics.hpp"
#include "heli/metrics/latency.hpp"
#include "heli/probe/latency_json.hpp"
#include "heli/report/out_dir.hpp"
#include "heli/runtime/pacer.hpp"
#include "heli/runtime/process.hpp"
#include "heli/runtime/security_material.hpp"
#include "heli/util/exit_codes.hpp"
#include "machine_load.hpp"
#include "ping_pong.hpp"
#include "system_runs.hpp"
#include "transports.hpp"

namespace {

namespace fs = std::filesystem;
using heli::bench::kSystemTransports;
using heli::bench::kTransports;
using heli::bench::PingRecord;
using heli::bench::SystemTransport;
using heli::bench::Transport;

/// Per-run duration [s] of the full and the --quick matrix.
constexpr double kFullDurationS = 10.0;
constexpr double kQuickDurationS = 1.0;

/// DDS-Security certificate name of both ping-pong processes (deploy/security/make_pki.sh).
constexpr const char* kBenchIdentity = "bench";

std::string transport_names() {
  std::string names;
  for (const Transport& t : kTransports) names += (names.empty() ? "" : ", ") + std::string(t.name);
  return names;
}

std::string rate_name(double rate) {
  return std::to_string(std::lround(rate)) + "hz";
}

/// Runs plot_bench.py on OUT; a failure is a warning (the figures are extras to bench.json).
void plot(const std::string& out_dir) {
  const std::string log = (fs::path(out_dir) / "plot_bench.log").string();
  const pid_t pid =
      heli::runtime::spawn_logged({"/usr/bin/python3", HELI_BENCH_PLOT_SCRIPT, out_dir}, log);
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "heli-bench: plots not written (see %s)\n", log.c_str());
    return;
  }
  std::printf("plots: %s/latency_cdf.png, latency_hist.png, jitter.png\n", out_dir.c_str());
}

std::string self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("heli-bench") : p.string();
}

std::string default_profiles_file() {
  const char* dir = std::getenv("HELI_DEPLOY_DIR");
  const fs::path deploy = (dir != nullptr && dir[0] != '\0') ? dir : HELI_DEPLOY_DIR_DEFAULT;
  return (deploy / "dds" / "profiles.xml").string();
}

nlohmann::json machine_json() {
  nlohmann::json m;
  utsname u{};
  if (uname(&u) == 0) {
    m["kernel"] = std::string(u.sysname) + " " + u.release;
    m["host_arch"] = u.machine;
  }
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);) {
    if (line.rfind("model name", 0) == 0) {
      m["cpu"] = line.substr(line.find(':') + 2);
      break;
    }
  }
  m["cores_online"] = std::thread::hardware_concurrency();
  m["fastdds_version"] = FASTRTPS_VERSION_STR;
  return m;
}

/// Everything on heli-bench's command line, checked.
struct BenchOptions {
  std::string out_dir{"build/bench"};
  bool quick{false};
  double duration_s{0.0};     ///< [s] per run
  std::vector<double> rates;  ///< [Hz]
  std::vector<const Transport*> transports;
  int domain{heli::dds::kDefaultDomainId};
  std::string profiles{default_profiles_file()};
  std::string security_dir{HELI_SECURITY_DIR_DEFAULT};
  std::vector<std::string> parts{"baselines", "system"};
  int load_threads{0};
  bool no_plots{false};
  std::string bin_dir;
  int rt_priority{0};
  // The echo side of a ping-pong (internal).
  std::string role;
  int pinger_port{0};
  std::string echo_profile, echo_qos, echo_security;

  bool wants(const char* part) const { return std::count(parts.begin(), parts.end(), part) > 0; }
};

/// The command line; a return code when the process is to end here.
std::optional<int> parse(int argc, char** argv, BenchOptions& o) {
  CLI::App app{
      "heli-bench: latency benchmarks on this machine. First a ping-pong of 256-byte messages\n"
      "between two processes for each transport (plain UDP on 127.0.0.1; Fast DDS over SHM\n"
      "with and without data-sharing; Fast DDS over UDPv4 loopback) and rate, on a fixed send\n"
      "plan (no coordinated omission). One-way latency [us] = echo's receive stamp - send stamp\n"
      "(one steady clock on one host). Then runs the distributed system (heli-launch) per DDS\n"
      "transport and rate in real time, and in lockstep at 1000 Hz, on\n"
      "deploy/scenarios/bench_hover_<rate>hz.yaml, and reports each service's per-hop latency,\n"
      "sensor -> actuator latency, loop round, tick lateness against the plan, CPU, RSS and\n"
      "allocations, with ratios to the ping-pong of the same transport and rate. Writes\n"
      "OUT/bench.json, OUT/bench.md, OUT/<run>.csv, OUT/system/<run>/, OUT/*.png."};
  std::vector<std::string> only;
  std::optional<long> domain_option;
  if (const char* env = std::getenv(heli::dds::kSecurityDirEnv); env != nullptr && env[0] != '\0') {
    o.security_dir = env;
  }
  app.add_option("--out", o.out_dir, "output folder (default build/bench)");
  app.add_flag("--quick", o.quick, "1 s per run at 1000 Hz only (~20 s in all)");
  app.add_option("--duration", o.duration_s, "[s] per run (default 10, --quick 1)");
  app.add_option("--rates", o.rates, "[Hz] ping rates (default 100 500 1000; --quick 1000)");
  app.add_option("--transports", only,
                 "subset of: " + transport_names() +
                     " (the _auth, _sign, _encrypt rows run with that DDS-Security level)");
  app.add_option("--security-dir", o.security_dir,
                 "DDS-Security material of the secure rows (deploy/security/make_pki.sh; "
                 "default: env HELI_SECURITY_DIR, else build/security)");
  app.add_option("--domain", domain_option,
                 "DDS domain id 0..232 (default: env HELI_DOMAIN_ID, else 42)");
  app.add_option("--profiles", o.profiles, "Fast DDS XML profiles file (default deploy's)");
  app.add_option("--parts", o.parts, "what to run: baselines, system (default both)")
      ->check(CLI::IsMember({"baselines", "system"}));
  app.add_option("--load", o.load_threads,
                 "busy-loop threads running during the whole benchmark (0 = idle machine)")
      ->check(CLI::Range(0, 64));
  app.add_option("--bin-dir", o.bin_dir, "folder of heli-launch and the services (default: ours)");
  app.add_option("--rt-priority", o.rt_priority,
                 "SCHED_FIFO priority 1..99 for the baselines' processes and the services "
                 "(heli-launch --rt-priority); 0 = the normal scheduler")
      ->check(CLI::Range(0, heli::runtime::kMaxRtPriority));
  app.add_flag("--no-plots", o.no_plots, "skip plot_bench.py");
  app.add_option("--role", o.role, "internal: udp-echo | dds-echo")->group("");
  app.add_option("--pinger-port", o.pinger_port, "internal")->group("");
  app.add_option("--echo-profile", o.echo_profile, "internal")->group("");
  app.add_option("--echo-qos", o.echo_qos, "internal")->group("");
  app.add_option("--echo-security", o.echo_security, "internal")->group("");
  app.footer(
      "Exit codes: 0 done; 1 bad option; 2 a baseline or system run failed; 4 output not written.");
  if (const auto rc = heli::tools::parse_command_line(app, argc, argv)) return *rc;
  try {
    o.domain = heli::dds::resolve_domain_id(domain_option, "--domain");
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "heli-bench: %s\n", e.what());
    return heli::kExitConfig;
  }
  if (!o.role.empty()) return std::nullopt;  // an echo process: checked by run_echo()
  if (o.duration_s == 0.0) o.duration_s = o.quick ? kQuickDurationS : kFullDurationS;
  if (o.rates.empty())
    o.rates = o.quick ? std::vector<double>{1000.0} : std::vector<double>{100, 500, 1000};
  if (!(o.duration_s > 0.0 && std::isfinite(o.duration_s))) {
    std::fprintf(stderr, "heli-bench: --duration: got %g, accepted: > 0 [s]\n", o.duration_s);
    return heli::kExitConfig;
  }
  for (double r : o.rates) {
    if (!(r > 0.0 && r <= 100000.0)) {
      std::fprintf(stderr, "heli-bench: --o.rates: got %g, accepted: 0 < rate <= 100000 [Hz]\n", r);
      return heli::kExitConfig;
    }
  }
  for (const Transport& t : kTransports) {
    if (only.empty() || std::find(only.begin(), only.end(), t.name) != only.end()) {
      o.transports.push_back(&t);
    }
  }
  for (const std::string& name : only) {
    if (std::none_of(std::begin(kTransports), std::end(kTransports),
                     [&](const Transport& t) { return name == t.name; })) {
      std::fprintf(stderr, "heli-bench: --transports: got '%s', accepted: %s\n", name.c_str(),
                   transport_names().c_str());
      return heli::kExitConfig;
    }
  }
  return std::nullopt;
}

heli::bench::DdsSetup setup_for(const BenchOptions& o, const std::string& participant,
                                const std::string& qos, const std::string& security) {
  heli::bench::DdsSetup s;
  s.participant.profiles_file = o.profiles;
  s.participant.profile = participant;
  s.participant.domain_id = o.domain;
  s.participant.security.level =
      heli::dds::parse_security_level(security, participant, "--echo-security");
  s.participant.security.dir = o.security_dir;
  s.participant.security.identity = kBenchIdentity;
  s.qos_profile = qos;
  return s;
}

/// bench.json's "settings": what this run was asked to do.
nlohmann::json settings_json(const BenchOptions& o) {
  nlohmann::json j = {{"duration_s_per_run", o.duration_s},
                      {"rates_hz", o.rates},
                      {"payload_bytes", 256},
                      {"domain", o.domain},
                      {"profiles_file", o.profiles},
                      {"quick", o.quick}};
  j["parts"] = o.parts;
  j["load_threads"] = o.load_threads;
  j["rt_priority"] = o.rt_priority;
  return j;
}

/// The echo process of a ping-pong (--role); its exit code.
int run_echo(const BenchOptions& o) {
  try {
    if (o.role == "udp-echo") return heli::bench::run_udp_echo(o.pinger_port);
    if (o.role == "dds-echo") {
      return heli::bench::run_dds_echo(setup_for(o, o.echo_profile, o.echo_qos, o.echo_security));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heli-bench echo: %s\n", e.what());
    return heli::kExitRuntime;
  }
  std::fprintf(stderr, "heli-bench: --role: got '%s', accepted: udp-echo, dds-echo\n",
               o.role.c_str());
  return heli::kExitConfig;
}

/// The system matrix: realtime at every rate with a bench scenario, lockstep at 1000 Hz.
std::vector<heli::bench::SystemRun> plan_system_runs(const BenchOptions& o) {
  std::vector<heli::bench::SystemRun> system_runs;
  const fs::path scenarios =
      fs::path(default_profiles_file()).parent_path().parent_path() / "scenarios";
  for (const std::string mode : {"realtime", "lockstep"}) {
    for (double rate : o.rates) {
      if (mode == "lockstep" && rate != 1000.0) continue;
      const fs::path sc = scenarios / ("bench_hover_" + rate_name(rate) + ".yaml");
      if (!fs::is_regular_file(sc)) {
        if (mode == "realtime") {
          std::printf("note: no system run at %.0f Hz: %s does not exist\n", rate, sc.c_str());
        }
        continue;
      }
      for (const SystemTransport& st : kSystemTransports) {
        const bool selected =
            std::any_of(o.transports.begin(), o.transports.end(),
                        [&](const Transport* t) { return std::string(t->name) == st.name; });
        if (!selected) continue;
        heli::bench::SystemRun r;
        r.transport = st.name;
        r.name = "system_" + std::string(st.name) + "_" + rate_name(rate) + "_" + mode;
        for (const Transport& t : kTransports) {
          if (r.transport == t.name) r.label = t.label;
        }
        r.profile = st.participant;
        r.loop_qos = st.qos;
        r.security = st.security;
        r.mode = mode;
        r.rate_hz = rate;
        r.scenario = sc.string();
        r.duration_s = o.duration_s;
        system_runs.push_back(r);
      }
    }
  }
  return system_runs;
}

/// One ping-pong baseline (run n of total): its figures, or nullopt when it failed (said).
std::optional<nlohmann::json> run_baseline(const BenchOptions& o, const Transport& t, double rate,
                                           const std::string& exe, std::size_t n,
                                           std::size_t total) {
  heli::bench::PingPlan plan;
  plan.rate_hz = rate;
  plan.count = static_cast<std::uint64_t>(std::llround(o.duration_s * rate));
  const std::string run = std::string(t.name) + "_" + std::to_string(std::lround(rate)) + "hz";
  std::printf("[%zu/%zu] %-40s %6.0f Hz, %llu pings ...", n, total, t.label, rate,
              static_cast<unsigned long long>(plan.count));
  std::fflush(stdout);
  std::vector<PingRecord> recs;
  heli::bench::PingCost cost;
  try {
    if (t.participant[0] == '\0') {
      recs = heli::bench::run_udp_pinger({exe, "--role", "udp-echo", "--pinger-port"}, plan, &cost);
    } else {
      recs = heli::bench::run_dds_pinger(
          {exe, "--role", "dds-echo", "--echo-profile", t.participant, "--echo-qos", t.qos,
           "--echo-security", t.security, "--security-dir", o.security_dir, "--domain",
           std::to_string(o.domain), "--profiles", o.profiles},
          setup_for(o, t.participant, t.qos, t.security), plan, &cost);
    }
    heli::bench::write_csv(fs::path(o.out_dir) / (run + ".csv"), recs);
  } catch (const std::exception& e) {
    std::printf(" FAILED\n");
    std::fprintf(stderr, "heli-bench: %s: %s\n", run.c_str(), e.what());
    return std::nullopt;
  }
  nlohmann::json fig = heli::bench::run_figures(recs);
  fig.update({{"run", run},
              {"transport", t.name},
              {"transport_label", t.label},
              {"security", t.security},
              {"participant_profile", t.participant},
              {"qos_profile", t.qos},
              {"rate_hz", rate},
              {"csv", run + ".csv"}});
  // What one reader + one writer at this rate cost, the floor under a service's CPU.
  const double wall_s = std::max(cost.wall_s, 1e-9);
  fig["cpu_pct_of_one_core"] = {{"pinger", 100.0 * cost.pinger_cpu_s / wall_s},
                                {"echo", 100.0 * cost.echo_cpu_s / wall_s},
                                {"wall_s", cost.wall_s}};
  std::printf(" one-way p50 %.1f us, p99 %.1f us, max %.1f us, lost %llu, CPU %.1f / %.1f %%\n",
              fig["one_way_ping_us"]["p50"].get<double>(),
              fig["one_way_ping_us"]["p99"].get<double>(),
              fig["one_way_ping_us"]["max"].get<double>(),
              static_cast<unsigned long long>(fig["lost"].get<std::uint64_t>()),
              fig["cpu_pct_of_one_core"]["pinger"].get<double>(),
              fig["cpu_pct_of_one_core"]["echo"].get<double>());
  return fig;
}

/// One system run (run n of total): its figures, or nullopt when it failed (said).
std::optional<nlohmann::json> run_system_once(const heli::bench::SystemRun& r,
                                              const heli::bench::SystemSetup& setup, std::size_t n,
                                              std::size_t total) {
  std::printf("[%zu/%zu] system, %-31s %6.0f Hz, %s, %.0f s ...", n, total, r.label.c_str(),
              r.rate_hz, r.mode.c_str(), r.duration_s);
  std::fflush(stdout);
  try {
    nlohmann::json e = heli::bench::run_system(r, setup);
    const auto fig = [&](const char* sec, const char* name) {
      return e.contains(sec) && e[sec].contains(name) ? e[sec][name]["p50"].get<double>() : 0.0;
    };
    std::printf(
        " hops p50 %.0f/%.0f/%.0f us, sensor->actuator p50 %.0f us, round p50 %.0f us, "
        "exit %d\n",
        fig("hops", "plant_to_sensors"), fig("hops", "sensors_to_controller"),
        fig("hops", "controller_to_plant"), fig("end_to_end", "sensor_to_actuator"),
        fig("end_to_end", "loop_round"), e["exit_code"].get<int>());
    return e;
  } catch (const std::exception& e) {
    std::printf(" FAILED\n");
    std::fprintf(stderr, "heli-bench: %s: %s\n", r.name.c_str(), e.what());
    return std::nullopt;
  }
}

}  // namespace

int main(int argc, char** argv) {
  BenchOptions o;
  if (const auto rc = parse(argc, argv, o)) return *rc;
  if (!o.role.empty()) return run_echo(o);
  try {
    // The run folders under system/ are heli-launch's, which clears its own files in each.
    heli::report::prepare_out_dir(
        o.out_dir, {"bench.json", "bench.md", "plot_bench.log", "latency_cdf.png",
                    "latency_hist.png", "jitter.png", "udp_socket_*hz.csv", "dds_*hz.csv"});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heli-bench: --out: %s\n", e.what());
    return heli::kExitOutput;
  }
  nlohmann::json report;
  report["tool"] = "heli-bench";
  report["machine"] = machine_json();
  report["settings"] = settings_json(o);
  try {
    // Before any thread exists (the load, the DDS participants): they all inherit it, and so do
    // the echo processes; the services get --rt-priority from heli-launch.
    heli::runtime::set_rt_priority(o.rt_priority);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heli-bench: %s\n", e.what());
    return heli::kExitConfig;
  }
  report["baselines"] = nlohmann::json::array();
  report["system"] = nlohmann::json::array();
  const std::string exe = self_exe();
  const bool want_baselines = o.wants("baselines");
  const std::vector<heli::bench::SystemRun> system_runs =
      o.wants("system") ? plan_system_runs(o) : std::vector<heli::bench::SystemRun>{};
  const std::string bins = o.bin_dir.empty() ? fs::path(exe).parent_path().string() : o.bin_dir;
  heli::bench::SystemSetup sys_setup;
  sys_setup.launch_exe = (fs::path(bins) / "heli-launch").string();
  sys_setup.profiles_file = o.profiles;
  sys_setup.security_dir = o.security_dir;
  sys_setup.domain = o.domain;
  sys_setup.out_dir = o.out_dir;
  sys_setup.rt_priority = o.rt_priority;
  if (o.wants("system") && !fs::is_regular_file(sys_setup.launch_exe)) {
    std::fprintf(stderr, "heli-bench: --bin-dir: %s has no heli-launch\n", bins.c_str());
    return heli::kExitConfig;
  }
  try {
    for (const Transport* t : o.transports) {
      heli::runtime::ensure_security_material(
          heli::dds::parse_security_level(t->security, t->participant, "transport"),
          o.security_dir);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heli-bench: %s\n", e.what());
    return heli::kExitRuntime;
  }
  const heli::bench::Load load(o.load_threads);
  const std::size_t total =
      (want_baselines ? o.transports.size() * o.rates.size() : 0) + system_runs.size();
  std::size_t n = 0;
  int rc = heli::kExitOk;
  for (double rate : o.rates) {
    for (const Transport* t : o.transports) {
      if (!want_baselines) break;
      const std::optional<nlohmann::json> fig = run_baseline(o, *t, rate, exe, ++n, total);
      if (fig) {
        report["baselines"].push_back(*fig);
      } else {
        rc = heli::kExitRuntime;
      }
    }
  }
  for (const heli::bench::SystemRun& r : system_runs) {
    const std::optional<nlohmann::json> e = run_system_once(r, sys_setup, ++n, total);
    if (e) {
      report["system"].push_back(*e);
    } else {
      rc = heli::kExitRuntime;
    }
  }
  heli::bench::add_ratios(report["system"], report["baselines"]);
  report["targets"] = heli::bench::check_targets(report["system"]);
  heli::bench::add_socket_ratios(report["baselines"]);
  try {
    std::ofstream j(fs::path(o.out_dir) / "bench.json");
    j << report.dump(2) << '\n';
    if (!j)
      throw std::runtime_error((fs::path(o.out_dir) / "bench.json").string() + ": write error");
    heli::bench::write_bench_md(fs::path(o.out_dir) / "bench.md", report);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heli-bench: %s\n", e.what());
    return heli::kExitOutput;
  }
  if (!o.no_plots) plot(o.out_dir);
  std::printf("results in %s/ (bench.json, bench.md, <run>.csv, system/<run>/)\n",
              o.out_dir.c_str());
  return rc;
}
