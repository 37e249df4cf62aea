#include "bench_md.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace heli::bench {
namespace {

/// Three significant digits, for the tables.
std::string short_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

}  // namespace

void add_socket_ratios(nlohmann::json& baselines) {
  for (auto& b : baselines) {
    for (const auto& u : baselines) {
      if (u["transport"] == "udp_socket" && u["rate_hz"] == b["rate_hz"] &&
          u["one_way_ping_us"]["p50"].get<double>() > 0.0) {
        b["one_way_p50_ratio_to_udp_socket"] =
            b["one_way_ping_us"]["p50"].get<double>() / u["one_way_ping_us"]["p50"].get<double>();
        b["one_way_p99_ratio_to_udp_socket"] =
            b["one_way_ping_us"]["p99"].get<double>() / u["one_way_ping_us"]["p99"].get<double>();
      }
    }
  }
}

void write_bench_md(const std::filesystem::path& path, const nlohmann::json& report) {
  std::ofstream md(path);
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
      md << "| " << e["transport_label"].get<std::string>() << " | " << e["mode"].get<std::string>()
         << " | " << e["rate_hz"].get<double>() << " | " << pair("hops", "plant_to_sensors")
         << " | " << pair("hops", "sensors_to_controller") << " | "
         << pair("hops", "controller_to_plant") << " | " << pair("end_to_end", "sensor_to_actuator")
         << " | " << pair("end_to_end", "loop_round") << " | "
         << pair("loop", "plant_tick_lateness") << " | " << misses << " | " << short_number(cpu)
         << " | " << short_number(allocs) << " |\n";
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
  if (!md) throw std::runtime_error(path.string() + ": write error");
}

}  // namespace heli::bench
