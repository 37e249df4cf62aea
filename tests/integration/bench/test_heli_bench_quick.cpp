// integration.bench.heli_bench_quick: `heli-bench --quick` runs every baseline and the
// distributed system per DDS transport (realtime and lockstep at 1000 Hz) and writes a
// bench.json whose structure and figures are sane: percentiles ordered, counts positive, every
// baseline and system run present with its CSVs, ratios and targets given, and the orderings
// that hold sample by sample (a hop inside the sensor -> actuator path is shorter than the path,
// the path shorter than the loop round). No timing thresholds.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::size_t lines(const fs::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

void expect_ordered(const nlohmann::json& s, const std::string& what) {
  ASSERT_EQ(s.at("unit"), "us") << what;
  EXPECT_GT(s.at("count").get<std::uint64_t>(), 0U) << what;
  const double v[] = {s.at("min"), s.at("p50"),   s.at("p90"),
                      s.at("p99"), s.at("p99_9"), s.at("max")};
  for (std::size_t i = 1; i < 6; ++i) EXPECT_LE(v[i - 1], v[i]) << what << " percentile " << i;
  std::uint64_t binned = 0;
  for (const auto& b : s.at("histogram_lo_hi_count")) binned += b.at(2).get<std::uint64_t>();
  EXPECT_EQ(binned, s.at("count").get<std::uint64_t>()) << what << ": histogram loses samples";
}

TEST(HeliBenchQuick, GivenQuickMode_WhenRun_ThenEveryBaselineAndSystemRunReportedSanely) {
  // GIVEN an empty output folder
  const fs::path out = fs::temp_directory_path() / ("heli_bench_quick_" + std::to_string(getpid()));
  fs::remove_all(out);
  // WHEN heli-bench --quick runs
  const std::string cmd = std::string(HELI_BIN_DIR) +
                          "/heli-bench --quick --no-plots --domain 116 --out " + out.string() +
                          " > " + out.string() + ".txt 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << slurp(out.string() + ".txt");
  ASSERT_EQ(WEXITSTATUS(status), 0) << slurp(out.string() + ".txt");
  // THEN bench.json names the machine and the settings ...
  const nlohmann::json j = nlohmann::json::parse(slurp(out / "bench.json"));
  EXPECT_FALSE(j.at("machine").at("fastdds_version").get<std::string>().empty());
  EXPECT_GT(j.at("machine").at("cores_online").get<int>(), 0);
  EXPECT_EQ(j.at("settings").at("payload_bytes"), 256);
  EXPECT_EQ(j.at("settings").at("quick"), true);
  // ... and holds every baseline, each with ordered percentiles, its counts and its CSV
  std::set<std::string> seen;
  for (const auto& b : j.at("baselines")) {
    const std::string name = b.at("transport");
    seen.insert(name);
    const auto pings = b.at("pings").get<std::uint64_t>();
    EXPECT_EQ(pings, 1000U) << name;  // 1 s at 1000 Hz
    EXPECT_EQ(b.at("pongs").get<std::uint64_t>() + b.at("lost").get<std::uint64_t>(), pings);
    EXPECT_GT(b.at("pongs").get<std::uint64_t>(), pings / 2) << name << ": most pings answered";
    for (const char* f : {"one_way_ping_us", "one_way_pong_us", "round_trip_us"}) {
      expect_ordered(b.at(f), name + "." + f);
    }
    // one way cannot take longer than there and back
    EXPECT_LE(b.at("one_way_ping_us").at("p50").get<double>(),
              b.at("round_trip_us").at("p50").get<double>())
        << name;
    EXPECT_TRUE(b.contains("one_way_p50_ratio_to_udp_socket")) << name;
    EXPECT_EQ(lines(out / b.at("csv").get<std::string>()), pings + 1) << name;
    // both ends' CPU over the ping phase: the pinger's own clock cannot read zero for 1000
    // sends; the echo's is read in clock ticks (may round to 0), never negative; the phase
    // lasted about the planned second
    const auto& cpu = b.at("cpu_pct_of_one_core");
    EXPECT_GT(cpu.at("pinger").get<double>(), 0.0) << name;
    EXPECT_GE(cpu.at("echo").get<double>(), 0.0) << name;
    EXPECT_GT(cpu.at("wall_s").get<double>(), 0.5) << name;
  }
  EXPECT_EQ(seen, (std::set<std::string>{"udp_socket", "dds_shm_datasharing", "dds_shm_copy",
                                         "dds_udp_loopback", "dds_shm_datasharing_auth",
                                         "dds_shm_encrypt", "dds_udp_loopback_sign"}));
  // ... and the system runs: six DDS transports (three with DDS-Security) in realtime and in
  // lockstep
  std::set<std::string> runs;
  for (const auto& e : j.at("system")) {
    const std::string name = e.at("run");
    runs.insert(e.at("transport").get<std::string>() + "/" + e.at("mode").get<std::string>());
    EXPECT_EQ(e.at("exit_code"), 0) << name;
    EXPECT_EQ(e.at("rate_hz"), 1000.0) << name;
    for (const char* hop : {"plant_to_sensors", "sensors_to_controller", "controller_to_plant",
                            "supervisor_to_controller"}) {
      expect_ordered(e.at("hops").at(hop), name + "." + hop);
      EXPECT_TRUE(e.at("ratios").contains(std::string(hop) + "_p50_to_baseline_p50")) << name;
    }
    const auto& e2e = e.at("end_to_end");
    expect_ordered(e2e.at("sensor_to_actuator"), name + ".sensor_to_actuator");
    expect_ordered(e2e.at("loop_round"), name + ".loop_round");
    // per command: controller stamp -> plant <= sensor stamp -> plant <= state published -> plant
    EXPECT_LE(e.at("hops").at("controller_to_plant").at("p50").get<double>(),
              e2e.at("sensor_to_actuator").at("p50").get<double>())
        << name;
    EXPECT_LE(e2e.at("sensor_to_actuator").at("p50").get<double>(),
              e2e.at("loop_round").at("p50").get<double>())
        << name;
    EXPECT_EQ(e.at("loop").contains("plant_tick_lateness"), e.at("mode") == "realtime") << name;
    // 1 s at 1000 Hz: every step done, every service's cost measured
    EXPECT_EQ(e.at("counters").at("plant").at("steps"), 1000U) << name;
    for (const char* svc : {"plant", "sensors", "controller", "supervisor"}) {
      const auto& c = e.at("cost").at(svc);
      EXPECT_GT(c.at("loop_iterations").get<std::uint64_t>(), 0U) << name << " " << svc;
      EXPECT_GT(c.at("peak_rss_mib").get<double>(), 0.0) << name << " " << svc;
      EXPECT_GE(c.at("cpu_pct_of_one_core").get<double>(), 0.0) << name << " " << svc;
      EXPECT_TRUE(fs::is_regular_file(out / e.at("samples_csv").at(svc).get<std::string>()))
          << name << " " << svc;
    }
  }
  EXPECT_EQ(runs, (std::set<std::string>{
                      "dds_shm_datasharing/realtime", "dds_shm_copy/realtime",
                      "dds_udp_loopback/realtime", "dds_shm_datasharing/lockstep",
                      "dds_shm_copy/lockstep", "dds_udp_loopback/lockstep",
                      "dds_shm_datasharing_auth/realtime", "dds_shm_encrypt/realtime",
                      "dds_udp_loopback_sign/realtime", "dds_shm_datasharing_auth/lockstep",
                      "dds_shm_encrypt/lockstep", "dds_udp_loopback_sign/lockstep"}));
  // ... and every target judged on a measured figure
  ASSERT_EQ(j.at("targets").size(), 7U);
  for (const auto& t : j.at("targets")) {
    EXPECT_NE(t.at("status"), "not measured") << t.at("target");
    EXPECT_TRUE(t.contains("value")) << t.at("target");
  }
  // ... and the markdown has a row per baseline, per system run and per target
  const std::string md = slurp(out / "bench.md");
  std::size_t rows = 0;
  for (std::size_t p = md.find("\n| "); p != std::string::npos; p = md.find("\n| ", p + 1)) ++rows;
  EXPECT_EQ(rows + (md.rfind("| ", 0) == 0 ? 1 : 0), 3U + seen.size() + runs.size() + 7U);
  if (!HasFailure()) fs::remove_all(out);
}

}  // namespace
