#include "system_runs.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "heli/runtime/process.hpp"

namespace heli::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kSignalExitBase = 128;  // shell convention: killed by signal N -> 128 + N
constexpr const char* kServices[] = {"plant", "sensors", "controller", "supervisor"};

/// Where each figure of an entry comes from: section, figure name, service, probe channel.
struct Source {
  const char* section;
  const char* figure;
  const char* service;
  const char* channel;
};
constexpr Source kSources[] = {
    {"hops", "plant_to_sensors", "sensors", "plant_to_sensors"},
    {"hops", "sensors_to_controller", "controller", "sensors_to_controller"},
    {"hops", "controller_to_plant", "plant", "controller_to_plant"},
    {"hops", "supervisor_to_controller", "controller", "supervisor_to_controller"},
    {"hops", "plant_to_supervisor", "supervisor", "plant_to_supervisor"},
    {"end_to_end", "sensor_to_actuator", "plant", "sensor_to_actuator"},
    {"end_to_end", "loop_round", "plant", "loop_round"},
    {"loop", "plant_tick_lateness", "plant", "plant_tick_lateness"},
    {"loop", "plant_period", "plant", "plant_period"},
    {"compute", "controller_update", "controller", "controller_update"},
    {"compute", "sensor_update", "sensors", "sensor_update"},
};
/// The three hops of the control loop (the per-hop targets).
constexpr const char* kLoopHops[] = {"plant_to_sensors", "sensors_to_controller",
                                     "controller_to_plant"};

json read_json(const fs::path& p) {
  std::ifstream f(p);
  if (!f) throw std::runtime_error(p.string() + ": not written");
  try {
    return json::parse(f);
  } catch (const json::exception& e) {
    throw std::runtime_error(p.string() + ": not valid JSON: " + e.what());
  }
}

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

/// Runs argv with stdout/stderr to log_file; returns the exit code (128 + N if killed).
int run_process(const std::vector<std::string>& argv, const fs::path& log_file) {
  const pid_t pid = runtime::spawn_logged(argv, log_file.string());
  if (pid < 0) throw std::runtime_error("cannot start " + argv.front());
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : kSignalExitBase + WTERMSIG(status);
}

const json* find_baseline(const json& baselines, const json& entry) {
  for (const json& b : baselines) {
    if (b["transport"] == entry["transport"] && b["rate_hz"] == entry["rate_hz"]) return &b;
  }
  return nullptr;
}

/// The entry of the matrix a target is judged on: shared memory with data-sharing at 1 kHz.
const json* target_run(const json& system, const std::string& mode) {
  for (const json& e : system) {
    if (e["transport"] == "dds_shm_datasharing" && e["mode"] == mode &&
        e["rate_hz"].get<double>() == 1000.0) {
      return &e;
    }
  }
  return nullptr;
}

json target(const std::string& name, const std::string& unit, double limit, const json* run,
            const std::function<std::optional<double>(const json&)>& figure) {
  json t = {{"target", name}, {"limit", limit}, {"unit", unit}};
  std::optional<double> v;
  if (run != nullptr) v = figure(*run);
  if (!v) {
    t["status"] = "not measured";
    return t;
  }
  t["value"] = *v;
  t["run"] = (*run)["run"];
  t["status"] = *v <= limit ? "pass" : "fail";
  return t;
}

std::optional<double> figure_of(const json& e, const char* section, const char* name,
                                const char* stat) {
  if (!e.contains(section) || !e[section].contains(name)) return std::nullopt;
  return e[section][name][stat].get<double>();
}

}  // namespace

json run_system(const SystemRun& run, const SystemSetup& setup) {
  const fs::path dir = fs::path(setup.out_dir) / "system" / run.name;
  std::error_code ec;
  fs::remove_all(dir, ec);  // a previous run's stats must not pass for this one's
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create folder: " + ec.message());
  const int code = run_process({setup.launch_exe,
                                "--scenario",
                                run.scenario,
                                "--mode",
                                run.mode,
                                "--duration",
                                number(run.duration_s),
                                "--profile",
                                run.profile,
                                "--loop-qos",
                                run.loop_qos,
                                "--security",
                                run.security,
                                "--security-dir",
                                setup.security_dir,
                                "--profiles",
                                setup.profiles_file,
                                "--domain",
                                std::to_string(setup.domain),
                                "--out",
                                dir.string(),
                                "--no-plots",
                                "--rt-priority",
                                std::to_string(setup.rt_priority)},
                               dir / "launch.console.log");
  json e = {{"run", run.name},
            {"transport", run.transport},
            {"transport_label", run.label},
            {"participant_profile", run.profile},
            {"qos_profile", run.loop_qos},
            {"security", run.security},
            {"mode", run.mode},
            {"rate_hz", run.rate_hz},
            {"duration_s", run.duration_s},
            {"scenario", run.scenario},
            {"dir", "system/" + run.name},
            {"rt_priority", setup.rt_priority},
            {"exit_code", code}};
  json stats = json::object();
  for (const char* s : kServices) {
    try {
      stats[s] = read_json(dir / (std::string(s) + ".stats.json"));
    } catch (const std::runtime_error& err) {
      throw std::runtime_error(std::string(err.what()) + " (heli-launch exit code " +
                               std::to_string(code) + ", logs in " + dir.string() + ")");
    }
    e["samples_csv"][s] = "system/" + run.name + "/" + s + ".samples.csv";
    const json& cost = stats[s]["cost"];
    if (cost.value("measured", false)) {
      e["cost"][s] = {
          {"cpu_pct_of_one_core", cost["cpu_pct_of_one_core"]},
          {"peak_rss_mib", cost["peak_rss_mib"]},
          {"loop_iterations", cost["loop_iterations"]},
          {"iterations_after_warmup", cost["iterations_after_warmup"]},
          {"allocations_after_warmup_loop_thread", cost["allocations_after_warmup_loop_thread"]},
          {"allocations_per_iteration_loop_thread", cost["allocations_per_iteration_loop_thread"]},
          {"allocations_per_iteration_process", cost["allocations_per_iteration_process"]}};
    }
    e["counters"][s] = stats[s]["counters"];
  }
  for (const Source& src : kSources) {
    const json& ch = stats[src.service]["channels"];
    if (ch.contains(src.channel) &&
        ch[src.channel]["latency_us"]["count"].get<std::uint64_t>() > 0) {
      e[src.section][src.figure] = ch[src.channel]["latency_us"];
      e[src.section][src.figure]["dropped"] = ch[src.channel]["dropped"];
    }
  }
  // The supervisor's requested-deadline counts stop with its run loop, so the tail after the
  // last step (writers fall silent by design) is not counted as a miss.
  try {
    const json summary = read_json(dir / "summary.json");
    e["status"] = summary.value("status", "?");
    std::uint64_t total = 0;
    for (const auto& [topic, t] : summary["timing"]["topics"].items()) {
      if (t["requested_deadline_missed"].is_null()) continue;  // no deadline on that topic
      const auto n = t["requested_deadline_missed"].get<std::uint64_t>();
      e["deadline_missed"][topic] = n;
      total += n;
    }
    e["deadline_missed"]["total"] = total;
    e["incomplete_rows"] = summary["timing"]["incomplete_rows"];
    e["steps_per_wall_s"] = summary["timing"]["steps_per_wall_s"];
  } catch (const std::exception& err) {
    e["status"] = std::string("no summary: ") + err.what();
  }
  return e;
}

void add_ratios(json& system, const json& baselines) {
  for (json& e : system) {
    const json* b = find_baseline(baselines, e);
    if (b == nullptr || !e.contains("hops")) continue;
    const double p50 = (*b)["one_way_ping_us"]["p50"].get<double>();
    const double p99 = (*b)["one_way_ping_us"]["p99"].get<double>();
    if (!(p50 > 0.0 && p99 > 0.0)) continue;
    e["baseline_run"] = (*b)["run"];
    for (const auto& [hop, s] : e["hops"].items()) {
      e["ratios"][hop + "_p50_to_baseline_p50"] = s["p50"].get<double>() / p50;
      e["ratios"][hop + "_p99_to_baseline_p99"] = s["p99"].get<double>() / p99;
    }
    if (e.contains("end_to_end") && e["end_to_end"].contains("loop_round")) {
      // Three hops of the loop against three baseline one-way trips.
      e["ratios"]["loop_round_p50_to_3_baseline_p50"] =
          e["end_to_end"]["loop_round"]["p50"].get<double>() / (3.0 * p50);
    }
  }
}

json check_targets(const json& system) {
  const json* rt = target_run(system, "realtime");
  const json* ls = target_run(system, "lockstep");
  auto worst_ratio = [](const char* stat) {
    return [stat](const json& e) -> std::optional<double> {
      if (!e.contains("ratios")) return std::nullopt;
      std::optional<double> worst;
      for (const char* hop : kLoopHops) {
        const std::string key = std::string(hop) + "_" + stat;
        if (!e["ratios"].contains(key)) return std::nullopt;
        worst = std::max(worst.value_or(0.0), e["ratios"][key].get<double>());
      }
      return worst;
    };
  };
  auto worst_cost = [](const char* field) {
    return [field](const json& e) -> std::optional<double> {
      if (!e.contains("cost")) return std::nullopt;
      double worst = 0.0;
      for (const char* s : kServices) {
        if (!e["cost"].contains(s)) return std::nullopt;
        worst = std::max(worst, e["cost"][s][field].get<double>());
      }
      return worst;
    };
  };
  json t = json::array();
  t.push_back(target("per-hop one-way p50 / Fast DDS ping-pong p50 (worst loop hop)", "ratio", 1.3,
                     rt, worst_ratio("p50_to_baseline_p50")));
  t.push_back(target("per-hop one-way p99 / Fast DDS ping-pong p99 (worst loop hop)", "ratio", 2.0,
                     rt, worst_ratio("p99_to_baseline_p99")));
  t.push_back(target("sensor -> actuator p99, 1 kHz realtime", "us", 300.0, rt, [](const json& e) {
    return figure_of(e, "end_to_end", "sensor_to_actuator", "p99");
  }));
  t.push_back(target("deadline misses in the 1 kHz realtime run (all loop topics)", "count", 0.0,
                     rt, [](const json& e) -> std::optional<double> {
                       if (!e.contains("deadline_missed")) return std::nullopt;
                       return e["deadline_missed"]["total"].get<double>();
                     }));
  t.push_back(target("lockstep loop round p50", "us", 150.0, ls, [](const json& e) {
    return figure_of(e, "end_to_end", "loop_round", "p50");
  }));
  t.push_back(
      target("heap allocations per loop iteration after warm-up, loop thread (worst "
             "service)",
             "count", 0.0, rt, worst_cost("allocations_per_iteration_loop_thread")));
  t.push_back(target("CPU per service at 1 kHz realtime (worst service)", "% of one core", 10.0, rt,
                     worst_cost("cpu_pct_of_one_core")));
  return t;
}

}  // namespace heli::bench
