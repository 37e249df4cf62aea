// heli-bench: latency benchmarks. This part measures the raw baselines every figure of ours is
// compared against, in the same run on the same machine: a plain UDP ping-pong on 127.0.0.1 and
// a Fast DDS ping-pong between two processes with the loop topics' QoS, per transport and rate.
// Output: OUT/bench.json (every figure with its unit, the settings and the machine),
// OUT/<run>.csv (every ping's stamps), OUT/bench.md (a table).
#include <fastrtps/config.h>
#include <sys/utsname.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "heli/dds/topics.hpp"
#include "heli/metrics/latency.hpp"
#include "ping_pong.hpp"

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
constexpr int kDefaultDomain = 42;

/// A baseline transport: how the two processes talk.
struct Transport {
  const char* name;         ///< run and CSV name
  const char* label;        ///< for people
  const char* participant;  ///< profiles.xml participant profile ("" = plain UDP sockets)
  const char* qos;          ///< profiles.xml loop QoS profile
};

constexpr Transport kTransports[] = {
    {"udp_socket", "plain UDP socket, 127.0.0.1", "", ""},
    {"dds_shm_datasharing", "Fast DDS, SHM transport, data-sharing", heli::dds::kProfileShm,
     heli::dds::kQosLoopStream},
    {"dds_shm_copy", "Fast DDS, SHM transport, no data-sharing", heli::dds::kProfileShm,
     heli::dds::kQosLoopStreamCopy},
    {"dds_udp_loopback", "Fast DDS, UDPv4 on 127.0.0.1", heli::dds::kProfileUdpLoopback,
     heli::dds::kQosLoopStreamCopy},
};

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

nlohmann::json summary_json(const heli::metrics::LatencySummary& s) {
  nlohmann::json hist = nlohmann::json::array();
  for (const auto& b : s.histogram) hist.push_back({b.lo_us, b.hi_us, b.count});
  return {{"unit", "us"},       {"count", s.count},
          {"min", s.min_us},    {"p50", s.p50_us},
          {"p90", s.p90_us},    {"p99", s.p99_us},
          {"p99_9", s.p999_us}, {"max", s.max_us},
          {"mean", s.mean_us},  {"histogram_lo_hi_count", hist}};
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
          {"one_way_ping_us", summary_json(heli::metrics::summarise_latency(one_way))},
          {"one_way_pong_us", summary_json(heli::metrics::summarise_latency(back))},
          {"round_trip_us", summary_json(heli::metrics::summarise_latency(rtt))},
          {"send_lateness_us", summary_json(heli::metrics::summarise_latency(lateness))}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "heli-bench: latency baselines on this machine. Runs a ping-pong of 256-byte messages\n"
      "between two processes for each transport (plain UDP on 127.0.0.1; Fast DDS over SHM\n"
      "with and without data-sharing; Fast DDS over UDPv4 loopback) and rate, on a fixed send\n"
      "plan (no coordinated omission). One-way latency [us] = echo's receive stamp - send stamp\n"
      "(one steady clock on one host). Writes OUT/bench.json, OUT/bench.md, OUT/<run>.csv."};
  std::string out_dir = "build/bench";
  bool quick = false;
  double duration_s = 0.0;
  std::vector<double> rates;
  std::vector<std::string> only;
  int domain = kDefaultDomain;
  std::string profiles = default_profiles_file();
  std::string role;
  int pinger_port = 0;
  std::string echo_profile, echo_qos;
  app.add_option("--out", out_dir, "output folder (default build/bench)");
  app.add_flag("--quick", quick, "1 s per run at 1000 Hz only (under a minute in all)");
  app.add_option("--duration", duration_s, "[s] per run (default 10, --quick 1)");
  app.add_option("--rates", rates, "[Hz] ping rates (default 100 500 1000; --quick 1000)");
  app.add_option("--transports", only,
                 "subset of: udp_socket dds_shm_datasharing dds_shm_copy dds_udp_loopback");
  app.add_option("--domain", domain, "DDS domain id (default 42)")->check(CLI::Range(0, 232));
  app.add_option("--profiles", profiles, "Fast DDS XML profiles file (default deploy's)");
  app.add_option("--role", role, "internal: udp-echo | dds-echo")->group("");
  app.add_option("--pinger-port", pinger_port, "internal")->group("");
  app.add_option("--echo-profile", echo_profile, "internal")->group("");
  app.add_option("--echo-qos", echo_qos, "internal")->group("");
  app.footer("Exit codes: 0 done; 1 bad option; 2 a baseline could not run; 4 output not written.");
  CLI11_PARSE(app, argc, argv);

  auto setup_for = [&](const std::string& participant, const std::string& qos) {
    heli::bench::DdsSetup s;
    s.participant.profiles_file = profiles;
    s.participant.profile = participant;
    s.participant.domain_id = domain;
    s.qos_profile = qos;
    return s;
  };
  try {
    if (role == "udp-echo") return heli::bench::run_udp_echo(pinger_port);
    if (role == "dds-echo") return heli::bench::run_dds_echo(setup_for(echo_profile, echo_qos));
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
      std::fprintf(stderr,
                   "heli-bench: --transports: got '%s', accepted: udp_socket, "
                   "dds_shm_datasharing, dds_shm_copy, dds_udp_loopback\n",
                   o.c_str());
      return kExitConfig;
    }
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "heli-bench: --out %s: cannot create folder: %s\n", out_dir.c_str(),
                 ec.message().c_str());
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
  report["baselines"] = nlohmann::json::array();
  const std::string exe = self_exe();
  const std::size_t total = transports.size() * rates.size();
  std::size_t n = 0;
  int rc = kExitOk;
  for (double rate : rates) {
    for (const Transport* t : transports) {
      ++n;
      heli::bench::PingPlan plan;
      plan.rate_hz = rate;
      plan.count = static_cast<std::uint64_t>(std::llround(duration_s * rate));
      const std::string run = std::string(t->name) + "_" + std::to_string(std::lround(rate)) + "hz";
      std::printf("[%zu/%zu] %-40s %6.0f Hz, %llu pings ...", n, total, t->label, rate,
                  static_cast<unsigned long long>(plan.count));
      std::fflush(stdout);
      std::vector<PingRecord> recs;
      try {
        if (t->participant[0] == '\0') {
          recs = heli::bench::run_udp_pinger({exe, "--role", "udp-echo", "--pinger-port"}, plan);
        } else {
          recs = heli::bench::run_dds_pinger(
              {exe, "--role", "dds-echo", "--echo-profile", t->participant, "--echo-qos", t->qos,
               "--domain", std::to_string(domain), "--profiles", profiles},
              setup_for(t->participant, t->qos), plan);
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
      fig["participant_profile"] = t->participant;
      fig["qos_profile"] = t->qos;
      fig["rate_hz"] = rate;
      fig["csv"] = run + ".csv";
      std::printf(" one-way p50 %.1f us, p99 %.1f us, max %.1f us, lost %llu\n",
                  fig["one_way_ping_us"]["p50"].get<double>(),
                  fig["one_way_ping_us"]["p99"].get<double>(),
                  fig["one_way_ping_us"]["max"].get<double>(),
                  static_cast<unsigned long long>(fig["lost"].get<std::uint64_t>()));
      report["baselines"].push_back(fig);
    }
  }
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
          "round trip p50 [us] | ratio p50 to UDP socket "
          "|\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& b : report["baselines"]) {
      const auto& o = b["one_way_ping_us"];
      char line[512];
      std::snprintf(line, sizeof line,
                    "| %s | %.0f | %llu | %llu | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %s |\n",
                    b["transport_label"].get<std::string>().c_str(), b["rate_hz"].get<double>(),
                    static_cast<unsigned long long>(b["pings"].get<std::uint64_t>()),
                    static_cast<unsigned long long>(b["lost"].get<std::uint64_t>()),
                    o["p50"].get<double>(), o["p90"].get<double>(), o["p99"].get<double>(),
                    o["p99_9"].get<double>(), o["max"].get<double>(),
                    b["round_trip_us"]["p50"].get<double>(),
                    b.contains("one_way_p50_ratio_to_udp_socket")
                        ? std::to_string(b["one_way_p50_ratio_to_udp_socket"].get<double>())
                              .substr(0, 4)
                              .c_str()
                        : "-");
      md << line;
    }
    if (!md) throw std::runtime_error((fs::path(out_dir) / "bench.md").string() + ": write error");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heli-bench: %s\n", e.what());
    return kExitOutput;
  }
  std::printf("results in %s/ (bench.json, bench.md, <run>.csv)\n", out_dir.c_str());
  return rc;
}
