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

#include "cli_parse.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/topics.hpp"
#include "heli/metrics/latency.hpp"
#include "heli/probe/latency_json.hpp"
#include "heli/report/out_dir.hpp"
#include "heli/runtime/pacer.hpp"
#include "heli/runtime/process.hpp"
#include "heli/runtime/security_material.hpp"
#include "ping_pong.hpp"
#include "system_runs.hpp"

namespace {

namespace fs = std::filesystem;
using heli::bench::PingRecord;

constexpr int kExitOk = 0;
constexpr int kExitConfig = 1;
constexpr int kExitRuntime = 2;
constexpr int kExitOutput = 4;
/// Per-run duration [s] of the full and the --quick matrix.
constexpr double kFullDurationS = 10.0;
constexpr double kQuickDurationS = 1.0;

/// A baseline transport: how the two processes talk.
struct Transport {
  const char* name;         ///< run and CSV name
  const char* label;        ///< for people
  const char* participant;  ///< profiles.xml participant profile ("" = plain UDP sockets)
  const char* qos;          ///< profiles.xml loop QoS profile
  const char* security;     ///< DDS-Security level (heli/dds/security.hpp): off, auth, sign, ...
};

// The secure rows are the levels `--security auto` picks (auth on SHM, sign on UDP loopback)
// plus encrypt on SHM, the price of keeping local users from reading the samples.
constexpr Transport kTransports[] = {
    {"udp_socket", "plain UDP socket, 127.0.0.1", "", "", "off"},
    {"dds_shm_datasharing", "Fast DDS, SHM transport, data-sharing", heli::dds::kProfileShm,
     heli::dds::kQosLoopStream, "off"},
    {"dds_shm_copy", "Fast DDS, SHM transport, no data-sharing", heli::dds::kProfileShm,
     heli::dds::kQosLoopStreamCopy, "off"},
    {"dds_udp_loopback", "Fast DDS, UDPv4 on 127.0.0.1", heli::dds::kProfileUdpLoopback,
     heli::dds::kQosLoopStreamCopy, "off"},
    {"dds_shm_datasharing_auth", "Fast DDS, SHM + data-sharing, security auth",
     heli::dds::kProfileShm, heli::dds::kQosLoopStream, "auth"},
    {"dds_shm_encrypt", "Fast DDS, SHM, security encrypt", heli::dds::kProfileShm,
     heli::dds::kQosLoopStream, "encrypt"},
    {"dds_udp_loopback_sign", "Fast DDS, UDPv4 on 127.0.0.1, security sign",
     heli::dds::kProfileUdpLoopback, heli::dds::kQosLoopStreamCopy, "sign"},
};

/// The system runs' transports: a participant profile and loop QoS per DDS baseline.
struct SystemTransport {
  const char* name;  ///< the DDS baseline it is compared with
  const char* participant;
  const char* qos;
  const char* security;
};
constexpr SystemTransport kSystemTransports[] = {
    {"dds_shm_datasharing", heli::dds::kProfileShm, heli::dds::kQosLoopStream, "off"},
    {"dds_shm_copy", heli::dds::kProfileShm, heli::dds::kQosLoopStreamCopy, "off"},
    {"dds_udp_loopback", heli::dds::kProfileUdpLoopback, heli::dds::kQosLoopStreamCopy, "off"},
    {"dds_shm_datasharing_auth", heli::dds::kProfileShm, heli::dds::kQosLoopStream, "auth"},
    {"dds_shm_encrypt", heli::dds::kProfileShm, heli::dds::kQosLoopStream, "encrypt"},
    {"dds_udp_loopback_sign", heli::dds::kProfileUdpLoopback, heli::dds::kQosLoopStreamCopy,
     "sign"},
};

/// DDS-Security certificate name of both ping-pong processes (deploy/security/make_pki.sh).
constexpr const char* kBenchIdentity = "bench";

std::string transport_names() {
  std::string names;
  for (const Transport& t : kTransports) names += (names.empty() ? "" : ", ") + std::string(t.name);
  return names;
}

/// Busy threads that load the machine during the benchmark (--load), stopped on destruction.
class Load {
 public:
  explicit Load(int threads) {
    for (int i = 0; i < threads; ++i) {
      threads_.emplace_back([this] {
        // The load is ordinary work: back to the normal scheduler under --rt-priority.
        sched_param normal{};
        pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
        volatile std::uint64_t x = 0;
        while (!stop_.load(std::memory_order_relaxed)) x = x + 1;
      });
    }
  }
  ~Load() {
    stop_ = true;
    for (auto& t : threads_) t.join();
  }
  Load(const Load&) = delete;
  Load& operator=(const Load&) = delete;

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

/// Three significant digits, for the tables.
std::string short_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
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

void write_csv(const fs::path& path, const std::vector<PingRecord>& recs) {
  std::ofstream f(path);
  f << "seq,planned_ns,sent_ns,echo_recv_ns,echo_sent_ns,recv_ns\n";
  for (const PingRecord& r : recs) {
    f << r.seq << ',' << r.planned_ns << ',' << r.sent_ns << ',' << r.echo_recv_ns << ','
      << r.echo_sent_ns << ',' << r.recv_ns << '\n';
  }
  if (!f) throw std::runtime_error(path.string() + ": write error");
}

/// The figures of one run, from its records.
nlohmann::json run_figures(const std::vector<PingRecord>& recs) {
  std::vector<double> one_way, back, rtt, lateness;
  std::uint64_t lost = 0;
  for (const PingRecord& r : recs) {
    lateness.push_back(static_cast<double>(r.sent_ns - r.planned_ns) * 1e-3);
    if (r.recv_ns == 0) {
      // Without the pong the echo's stamps are unknown: lost on one of the two ways.
      ++lost;
      continue;
    }
    one_way.push_back(static_cast<double>(r.echo_recv_ns - r.sent_ns) * 1e-3);
    back.push_back(static_cast<double>(r.recv_ns - r.echo_sent_ns) * 1e-3);
    rtt.push_back(static_cast<double>(r.recv_ns - r.sent_ns) * 1e-3);
  }
  return {{"pings", recs.size()},
          {"pongs", rtt.size()},
          {"lost", lost},
          {"one_way_ping_us", heli::probe::to_json(heli::metrics::summarise_latency(one_way))},
          {"one_way_pong_us", heli::probe::to_json(heli::metrics::summarise_latency(back))},
          {"round_trip_us", heli::probe::to_json(heli::metrics::summarise_latency(rtt))},
          {"send_lateness_us", heli::probe::to_json(heli::metrics::summarise_latency(lateness))}};
}

}  // namespace

int main(int argc, char** argv) {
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
  std::string out_dir = "build/bench";
  bool quick = false;
  double duration_s = 0.0;
  std::vector<double> rates;
  std::vector<std::string> only;
  std::optional<long> domain_option;
  std::string profiles = default_profiles_file();
  std::string role;
  int pinger_port = 0;
  std::string echo_profile, echo_qos, echo_security;
  std::string security_dir;
  if (const char* env = std::getenv(heli::dds::kSecurityDirEnv); env != nullptr && env[0] != '\0') {
    security_dir = env;
  } else {
    security_dir = HELI_SECURITY_DIR_DEFAULT;
  }
  app.add_option("--out", out_dir, "output folder (default build/bench)");
  app.add_flag("--quick", quick, "1 s per run at 1000 Hz only (~20 s in all)");
  app.add_option("--duration", duration_s, "[s] per run (default 10, --quick 1)");
  app.add_option("--rates", rates, "[Hz] ping rates (default 100 500 1000; --quick 1000)");
  app.add_option("--transports", only,
                 "subset of: " + transport_names() +
                     " (the _auth, _sign, _encrypt rows run with that DDS-Security level)");
  app.add_option("--security-dir", security_dir,
                 "DDS-Security material of the secure rows (deploy/security/make_pki.sh; "
                 "default: env HELI_SECURITY_DIR, else build/security)");
  app.add_option("--domain", domain_option,
                 "DDS domain id 0..232 (default: env HELI_DOMAIN_ID, else 42)");
  app.add_option("--profiles", profiles, "Fast DDS XML profiles file (default deploy's)");
  std::vector<std::string> parts{"baselines", "system"};
  int load_threads = 0;
  bool no_plots = false;
  std::string bin_dir;
  app.add_option("--parts", parts, "what to run: baselines, system (default both)")
      ->check(CLI::IsMember({"baselines", "system"}));
  app.add_option("--load", load_threads,
                 "busy-loop threads running during the whole benchmark (0 = idle machine)")
      ->check(CLI::Range(0, 64));
  app.add_option("--bin-dir", bin_dir, "folder of heli-launch and the services (default: ours)");
  int rt_priority = 0;
  app.add_option("--rt-priority", rt_priority,
                 "SCHED_FIFO priority 1..99 for the baselines' processes and the services "
                 "(heli-launch --rt-priority); 0 = the normal scheduler")
      ->check(CLI::Range(0, heli::runtime::kMaxRtPriority));
  app.add_flag("--no-plots", no_plots, "skip plot_bench.py");
  app.add_option("--role", role, "internal: udp-echo | dds-echo")->group("");
  app.add_option("--pinger-port", pinger_port, "internal")->group("");
  app.add_option("--echo-profile", echo_profile, "internal")->group("");
  app.add_option("--echo-qos", echo_qos, "internal")->group("");
  app.add_option("--echo-security", echo_security, "internal")->group("");
  app.footer(
      "Exit codes: 0 done; 1 bad option; 2 a baseline or system run failed; 4 output not written.");
  if (const auto rc = heli::tools::parse_command_line(app, argc, argv)) return *rc;
  int domain = heli::dds::kDefaultDomainId;
  try {
    domain = heli::dds::resolve_domain_id(domain_option, "--domain");
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "heli-bench: %s\n", e.what());
    return 1;
  }

  auto setup_for = [&](const std::string& participant, const std::string& qos,
                       const std::string& security) {
    heli::bench::DdsSetup s;
    s.participant.profiles_file = profiles;
    s.participant.profile = participant;
    s.participant.domain_id = domain;
    s.participant.security.level =
        heli::dds::parse_security_level(security, participant, "--echo-security");
    s.participant.security.dir = security_dir;
    s.participant.security.identity = kBenchIdentity;
    s.qos_profile = qos;
    return s;
  };
  try {
    if (role == "udp-echo") return heli::bench::run_udp_echo(pinger_port);
    if (role == "dds-echo") {
      return heli::bench::run_dds_echo(setup_for(echo_profile, echo_qos, echo_security));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heli-bench echo: %s\n", e.what());
    return kExitRuntime;
  }
  if (!role.empty()) {
    std::fprintf(stderr, "heli-bench: --role: got '%s', accepted: udp-echo, dds-echo\n",
                 role.c_str());
    return kExitConfig;
  }
  if (duration_s == 0.0) duration_s = quick ? kQuickDurationS : kFullDurationS;
  if (rates.empty())
    rates = quick ? std::vector<double>{1000.0} : std::vector<double>{100, 500, 1000};
  if (!(duration_s > 0.0 && std::isfinite(duration_s))) {
    std::fprintf(stderr, "heli-bench: --duration: got %g, accepted: > 0 [s]\n", duration_s);
    return kExitConfig;
  }
  for (double r : rates) {
    if (!(r > 0.0 && r <= 100000.0)) {
      std::fprintf(stderr, "heli-bench: --rates: got %g, accepted: 0 < rate <= 100000 [Hz]\n", r);
      return kExitConfig;
    }
  }
  std::vector<const Transport*> transports;
  for (const Transport& t : kTransports) {
    if (only.empty() || std::find(only.begin(), only.end(), t.name) != only.end()) {
      transports.push_back(&t);
    }
  }
  for (const std::string& o : only) {
    if (std::none_of(std::begin(kTransports), std::end(kTransports),
                     [&](const Transport& t) { return o == t.name; })) {
      std::fprintf(stderr, "heli-bench: --transports: got '%s', accepted: %s\n", o.c_str(),
                   transport_names().c_str());
      return kExitConfig;
    }
  }
  try {
    // The run folders under system/ are heli-launch's, which clears its own files in each.
    heli::report::prepare_out_dir(
        out_dir, {"bench.json", "bench.md", "plot_bench.log", "latency_cdf.png", "latency_hist.png",
                  "jitter.png", "udp_socket_*hz.csv", "dds_*hz.csv"});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heli-bench: --out: %s\n", e.what());
    return kExitOutput;
  }

  nlohmann::json report;
  report["tool"] = "heli-bench";
  report["machine"] = machine_json();
  report["settings"] = {{"duration_s_per_run", duration_s},
                        {"rates_hz", rates},
                        {"payload_bytes", 256},
                        {"domain", domain},
                        {"profiles_file", profiles},
                        {"quick", quick}};
  report["settings"]["parts"] = parts;
  report["settings"]["load_threads"] = load_threads;
  report["settings"]["rt_priority"] = rt_priority;
  try {
    // Before any thread exists (the load, the DDS participants): they all inherit it, and so do
    // the echo processes; the services get --rt-priority from heli-launch.
    heli::runtime::set_rt_priority(rt_priority);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heli-bench: %s\n", e.what());
    return kExitConfig;
  }
  report["baselines"] = nlohmann::json::array();
  report["system"] = nlohmann::json::array();
  const std::string exe = self_exe();
  const bool want_baselines = std::count(parts.begin(), parts.end(), "baselines") > 0;
  const bool want_system = std::count(parts.begin(), parts.end(), "system") > 0;

  // The system matrix: realtime at every rate with a bench scenario, lockstep at 1000 Hz.
  std::vector<heli::bench::SystemRun> system_runs;
  const fs::path scenarios =
      fs::path(default_profiles_file()).parent_path().parent_path() / "scenarios";
  for (const std::string mode : {"realtime", "lockstep"}) {
    for (double rate : rates) {
      if (!want_system || (mode == "lockstep" && rate != 1000.0)) continue;
      const fs::path sc = scenarios / ("bench_hover_" + rate_name(rate) + ".yaml");
      if (!fs::is_regular_file(sc)) {
        if (mode == "realtime") {
          std::printf("note: no system run at %.0f Hz: %s does not exist\n", rate, sc.c_str());
        }
        continue;
      }
      for (const SystemTransport& st : kSystemTransports) {
        const bool selected =
            std::any_of(transports.begin(), transports.end(),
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
        r.duration_s = duration_s;
        system_runs.push_back(r);
      }
    }
  }
  const std::string bins = bin_dir.empty() ? fs::path(exe).parent_path().string() : bin_dir;
  heli::bench::SystemSetup sys_setup;
  sys_setup.launch_exe = (fs::path(bins) / "heli-launch").string();
  sys_setup.profiles_file = profiles;
  sys_setup.security_dir = security_dir;
  sys_setup.domain = domain;
  sys_setup.out_dir = out_dir;
  sys_setup.rt_priority = rt_priority;
  if (want_system && !fs::is_regular_file(sys_setup.launch_exe)) {
    std::fprintf(stderr, "heli-bench: --bin-dir: %s has no heli-launch\n", bins.c_str());
    return kExitConfig;
  }

  try {
    for (const Transport* t : transports) {
      heli::runtime::ensure_security_material(
          heli::dds::parse_security_level(t->security, t->participant, "transport"), security_dir);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heli-bench: %s\n", e.what());
    return kExitRuntime;
  }
  const Load load(load_threads);
  const std::size_t total =
      (want_baselines ? transports.size() * rates.size() : 0) + system_runs.size();
  std::size_t n = 0;
  int rc = kExitOk;
  for (double rate : rates) {
    for (const Transport* t : transports) {
      if (!want_baselines) break;
      ++n;
      heli::bench::PingPlan plan;
      plan.rate_hz = rate;
      plan.count = static_cast<std::uint64_t>(std::llround(duration_s * rate));
      const std::string run = std::string(t->name) + "_" + std::to_string(std::lround(rate)) + "hz";
      std::printf("[%zu/%zu] %-40s %6.0f Hz, %llu pings ...", n, total, t->label, rate,
                  static_cast<unsigned long long>(plan.count));
      std::fflush(stdout);
      std::vector<PingRecord> recs;
      heli::bench::PingCost cost;
      try {
        if (t->participant[0] == '\0') {
          recs = heli::bench::run_udp_pinger({exe, "--role", "udp-echo", "--pinger-port"}, plan,
                                             &cost);
        } else {
          recs = heli::bench::run_dds_pinger(
              {exe, "--role", "dds-echo", "--echo-profile", t->participant, "--echo-qos", t->qos,
               "--echo-security", t->security, "--security-dir", security_dir, "--domain",
               std::to_string(domain), "--profiles", profiles},
              setup_for(t->participant, t->qos, t->security), plan, &cost);
        }
        write_csv(fs::path(out_dir) / (run + ".csv"), recs);
      } catch (const std::exception& e) {
        std::printf(" FAILED\n");
        std::fprintf(stderr, "heli-bench: %s: %s\n", run.c_str(), e.what());
        rc = kExitRuntime;
        continue;
      }
      nlohmann::json fig = run_figures(recs);
      fig["run"] = run;
      fig["transport"] = t->name;
      fig["transport_label"] = t->label;
      fig["security"] = t->security;
      fig["participant_profile"] = t->participant;
      fig["qos_profile"] = t->qos;
      fig["rate_hz"] = rate;
      fig["csv"] = run + ".csv";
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
      report["baselines"].push_back(fig);
    }
  }
  for (const heli::bench::SystemRun& r : system_runs) {
    ++n;
    std::printf("[%zu/%zu] system, %-31s %6.0f Hz, %s, %.0f s ...", n, total, r.label.c_str(),
                r.rate_hz, r.mode.c_str(), r.duration_s);
    std::fflush(stdout);
    try {
      nlohmann::json e = heli::bench::run_system(r, sys_setup);
      const auto fig = [&](const char* sec, const char* name) {
        return e.contains(sec) && e[sec].contains(name) ? e[sec][name]["p50"].get<double>() : 0.0;
      };
      std::printf(
          " hops p50 %.0f/%.0f/%.0f us, sensor->actuator p50 %.0f us, round p50 %.0f us, "
          "exit %d\n",
          fig("hops", "plant_to_sensors"), fig("hops", "sensors_to_controller"),
          fig("hops", "controller_to_plant"), fig("end_to_end", "sensor_to_actuator"),
          fig("end_to_end", "loop_round"), e["exit_code"].get<int>());
      report["system"].push_back(e);
    } catch (const std::exception& e) {
      std::printf(" FAILED\n");
      std::fprintf(stderr, "heli-bench: %s: %s\n", r.name.c_str(), e.what());
      rc = kExitRuntime;
    }
  }
  heli::bench::add_ratios(report["system"], report["baselines"]);
  report["targets"] = heli::bench::check_targets(report["system"]);
  // Ratios to the plain socket at the same rate: what the middleware adds on this machine.
  for (auto& b : report["baselines"]) {
    for (const auto& u : report["baselines"]) {
      if (u["transport"] == "udp_socket" && u["rate_hz"] == b["rate_hz"] &&
          u["one_way_ping_us"]["p50"].get<double>() > 0.0) {
        b["one_way_p50_ratio_to_udp_socket"] =
            b["one_way_ping_us"]["p50"].get<double>() / u["one_way_ping_us"]["p50"].get<double>();
        b["one_way_p99_ratio_to_udp_socket"] =
            b["one_way_ping_us"]["p99"].get<double>() / u["one_way_ping_us"]["p99"].get<double>();
      }
    }
  }
  try {
    std::ofstream j(fs::path(out_dir) / "bench.json");
    j << report.dump(2) << '\n';
    if (!j) throw std::runtime_error((fs::path(out_dir) / "bench.json").string() + ": write error");
    std::ofstream md(fs::path(out_dir) / "bench.md");
    md << "| transport | rate [Hz] | pings | lost | one-way p50 [us] | p90 | p99 | p99.9 | max | "
          "round trip p50 [us] | ratio p50 to UDP socket | CPU pinger / echo [% core] "
          "|\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& b : report["baselines"]) {
      const auto& o = b["one_way_ping_us"];
      char line[512];
      std::snprintf(
          line, sizeof line,
          "| %s | %.0f | %llu | %llu | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %s | %.1f / "
          "%.1f |\n",
          b["transport_label"].get<std::string>().c_str(), b["rate_hz"].get<double>(),
          static_cast<unsigned long long>(b["pings"].get<std::uint64_t>()),
          static_cast<unsigned long long>(b["lost"].get<std::uint64_t>()), o["p50"].get<double>(),
          o["p90"].get<double>(), o["p99"].get<double>(), o["p99_9"].get<double>(),
          o["max"].get<double>(), b["round_trip_us"]["p50"].get<double>(),
          b.contains("one_way_p50_ratio_to_udp_socket")
              ? std::to_string(b["one_way_p50_ratio_to_udp_socket"].get<double>())
                    .substr(0, 4)
                    .c_str()
              : "-",
          b["cpu_pct_of_one_core"]["pinger"].get<double>(),
          b["cpu_pct_of_one_core"]["echo"].get<double>());
      md << line;
    }
    if (!report["system"].empty()) {
      md << "\n| system run | mode | rate [Hz] | plant->sensors p50 / p99 [us] | "
            "sensors->controller | "
            "controller->plant | sensor->actuator | loop round | tick lateness | deadline misses | "
            "CPU max [% core] | allocs / iteration max |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
      for (const auto& e : report["system"]) {
        const auto pair = [&](const char* sec, const char* name) {
          if (!e.contains(sec) || !e[sec].contains(name)) return std::string("-");
          char b[64];
          std::snprintf(b, sizeof b, "%.0f / %.0f", e[sec][name]["p50"].get<double>(),
                        e[sec][name]["p99"].get<double>());
          return std::string(b);
        };
        double cpu = 0.0, allocs = 0.0;
        if (e.contains("cost")) {
          for (const auto& [svc, c] : e["cost"].items()) {
            cpu = std::max(cpu, c["cpu_pct_of_one_core"].get<double>());
            allocs = std::max(allocs, c["allocations_per_iteration_loop_thread"].get<double>());
          }
        }
        const std::string misses =
            e.contains("deadline_missed") ? e["deadline_missed"]["total"].dump() : "-";
        md << "| " << e["transport_label"].get<std::string>() << " | "
           << e["mode"].get<std::string>() << " | " << e["rate_hz"].get<double>() << " | "
           << pair("hops", "plant_to_sensors") << " | " << pair("hops", "sensors_to_controller")
           << " | " << pair("hops", "controller_to_plant") << " | "
           << pair("end_to_end", "sensor_to_actuator") << " | " << pair("end_to_end", "loop_round")
           << " | " << pair("loop", "plant_tick_lateness") << " | " << misses << " | "
           << short_number(cpu) << " | " << short_number(allocs) << " |\n";
      }
      md << "\n| target (shared memory + data-sharing, 1 kHz) | limit | measured | status |\n"
            "|---|---|---|---|\n";
      for (const auto& t : report["targets"]) {
        md << "| " << t["target"].get<std::string>() << " | " << t["limit"].get<double>() << " "
           << t["unit"].get<std::string>() << " | "
           << (t.contains("value") ? short_number(t["value"].get<double>()) : std::string("-"))
           << " | " << t["status"].get<std::string>() << " |\n";
      }
    }
    if (!md) throw std::runtime_error((fs::path(out_dir) / "bench.md").string() + ": write error");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heli-bench: %s\n", e.what());
    return kExitOutput;
  }
  if (!no_plots) plot(out_dir);
  std::printf("results in %s/ (bench.json, bench.md, <run>.csv, system/<run>/)\n", out_dir.c_str());
  return rc;
}
