// bench.microbench_smoke: heli-microbench, run with a tiny --benchmark_min_time, reports every
// benchmark it should hold with a positive time and iteration count, and every serialisation
// benchmark with its serialised size. A benchmark that stopped registering, failed with
// SkipWithError or lost a counter fails here instead of going unnoticed. No timing thresholds.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kComputeBenchmarks = {"BM_AdrcThreeChannelStep", "BM_PlantRk4Step",
                                                     "BM_PlantDerivative", "BM_SensorSuiteStep",
                                                     "BM_PaperScenario"};

// Empty without the services: serialisation needs Fast DDS, so heli-microbench has none then.
std::vector<std::string> serialisation_benchmarks() {
  std::vector<std::string> names;
#ifdef HELI_MICROBENCH_SERIALISATION
  for (const char* type : {"PlantState", "SensorSample", "ActuatorCommand", "AttitudeReference",
                           "ControllerTelemetry", "Heartbeat"}) {
    names.push_back(std::string("BM_Serialise/") + type);
    names.push_back(std::string("BM_Deserialise/") + type);
  }
#endif
  return names;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Runs heli-microbench once for the whole suite and keeps its benchmarks by name (an empty map
// after a failure, which the first test reports with the program's output).
class MicrobenchSmoke : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("heli_microbench_smoke_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // 1 ms per benchmark is enough to prove it runs; the paper scenario still does one whole run.
    const std::string cmd = std::string(HELI_BIN_DIR) +
                            "/heli-microbench --benchmark_min_time=0.001 "
                            "--benchmark_format=json --benchmark_out=" +
                            (dir_ / "out.json").string() + " > " + (dir_ / "stdout.txt").string() +
                            " 2> " + (dir_ / "stderr.txt").string();
    status_ = std::system(cmd.c_str());
    if (WIFEXITED(status_) && WEXITSTATUS(status_) == 0) {
      const nlohmann::json out = nlohmann::json::parse(slurp(dir_ / "out.json"));
      for (const auto& b : out.at("benchmarks")) {
        benchmarks_[b.at("name").get<std::string>()] = b;
      }
    }
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static fs::path dir_;
  static int status_;
  static std::map<std::string, nlohmann::json> benchmarks_;
};

fs::path MicrobenchSmoke::dir_;
int MicrobenchSmoke::status_ = -1;
std::map<std::string, nlohmann::json> MicrobenchSmoke::benchmarks_;

TEST_F(MicrobenchSmoke, GivenTinyMinTime_WhenRun_ThenExitsZeroWithJson) {
  // GIVEN heli-microbench with --benchmark_min_time=0.001 and JSON output
  // WHEN it has run (SetUpTestSuite)
  // THEN it exited 0 and wrote benchmarks
  ASSERT_TRUE(WIFEXITED(status_)) << slurp(dir_ / "stderr.txt");
  ASSERT_EQ(WEXITSTATUS(status_), 0) << slurp(dir_ / "stderr.txt");
  EXPECT_FALSE(benchmarks_.empty());
}

TEST_F(MicrobenchSmoke, GivenTheRun_WhenEachExpectedBenchmarkLookedUp_ThenRanWithoutError) {
  // GIVEN the compute benchmarks and, with the services, the serialisation ones
  std::vector<std::string> expected = kComputeBenchmarks;
  for (const std::string& n : serialisation_benchmarks()) expected.push_back(n);
  for (const std::string& name : expected) {
    SCOPED_TRACE(name);
    // WHEN its entry is looked up
    const auto it = benchmarks_.find(name);
    // THEN it is there, did not fail, and ran at least one iteration in a positive time
    ASSERT_NE(it, benchmarks_.end()) << "benchmark missing from the JSON";
    const nlohmann::json& b = it->second;
    EXPECT_FALSE(b.value("error_occurred", false)) << b.value("error_message", "");
    EXPECT_GT(b.at("iterations").get<std::int64_t>(), 0);
    EXPECT_GT(b.at("real_time").get<double>(), 0.0);
  }
}

TEST_F(MicrobenchSmoke, GivenTheRun_WhenSerialisationCountersRead_ThenSizesPositiveAndBounded) {
  for (const std::string& name : serialisation_benchmarks()) {
    SCOPED_TRACE(name);
    // GIVEN a serialisation benchmark's entry
    const auto it = benchmarks_.find(name);
    ASSERT_NE(it, benchmarks_.end()) << "benchmark missing from the JSON";
    // WHEN its counters are read
    const double bytes = it->second.value("bytes", 0.0);
    const double max_bytes = it->second.value("max_bytes", 0.0);
    const double bytes_per_second = it->second.value("bytes_per_second", 0.0);
    // THEN the serialised size is positive and within the type's bound, and so is the rate
    EXPECT_GT(bytes, 0.0);
    EXPECT_LE(bytes, max_bytes);
    EXPECT_GT(bytes_per_second, 0.0);
  }
}

}  // namespace
