// integration.bench.heli_bench_quick: `heli-bench --quick` runs every baseline and writes a
// bench.json whose structure and figures are sane: percentiles ordered, counts positive, every
// baseline present with its CSV, ratios to the plain socket given. No timing thresholds.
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

TEST(HeliBenchQuick, GivenQuickMode_WhenRun_ThenEveryBaselineReportedSanely) {
  // GIVEN an empty output folder
  const fs::path out = fs::temp_directory_path() / ("heli_bench_quick_" + std::to_string(getpid()));
  fs::remove_all(out);
  // WHEN heli-bench --quick runs
  const std::string cmd = std::string(HELI_BIN_DIR) + "/heli-bench --quick --domain 116 --out " +
                          out.string() + " > " + out.string() + ".txt 2>&1";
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
  }
  EXPECT_EQ(seen, (std::set<std::string>{"udp_socket", "dds_shm_datasharing", "dds_shm_copy",
                                         "dds_udp_loopback"}));
  // ... and the markdown table has a row per baseline
  EXPECT_EQ(lines(out / "bench.md"), 2U + seen.size());
  if (!HasFailure()) fs::remove_all(out);
}

}  // namespace
