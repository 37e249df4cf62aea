// unit.probe.loop_probe: the loop probe of the services (heli_probe): sample channels that never
// allocate, the run's cost (iterations, CPU, RSS, allocations after the warm-up), counters, the
// JSON summary and the samples CSV. No DDS, no timing: the clock values are given, not measured.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "heli/probe/alloc_counter.hpp"
#include "heli/probe/latency_json.hpp"
#include "heli/probe/loop_probe.hpp"

namespace heli::probe {
namespace {

namespace fs = std::filesystem;

constexpr std::int64_t kRunStartNs = 5'000'000'000;  // an arbitrary steady-clock time [ns]
constexpr int kAllocsInWarmup = 7;
constexpr int kAllocsAfterWarmup = 5;
constexpr int kAllocsOnOtherThread = 4;

/// A folder of its own per test, removed at the end.
class ProbeFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("heli_loop_probe_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
};

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

/// Runs a probe through N iterations between start_run and end_run (no allocation in between).
nlohmann::json cost_after(std::uint64_t n) {
  LoopProbe p("plant");
  p.start_run(kRunStartNs);
  for (std::uint64_t i = 0; i < n; ++i) p.iteration();
  p.end_run(kRunStartNs + 2'500'000'000);
  return p.to_json()["cost"];
}

// --- Channel ------------------------------------------------------------------------------------

TEST(Channel, GivenRoomyChannel_WhenSamplesRecorded_ThenPairsKeptInOrder) {
  // GIVEN a channel for 8 samples
  Channel c("sensor_to_actuator", "sensor stamp -> command arrival", 8);
  // WHEN three (t, value) pairs are recorded
  c.record(100, 30);
  c.record(200, 10);
  c.record(300, 20);
  // THEN they are stored as given, in arrival order, and nothing is dropped
  EXPECT_EQ(c.name(), "sensor_to_actuator");
  EXPECT_EQ(c.description(), "sensor stamp -> command arrival");
  EXPECT_EQ(c.size(), 3U);
  EXPECT_EQ(c.dropped(), 0U);
  EXPECT_EQ(c.times_ns(), (std::vector<std::int64_t>{100, 200, 300}));
  EXPECT_EQ(c.values_ns(), (std::vector<std::int64_t>{30, 10, 20}));
}

TEST(Channel, GivenFullChannel_WhenMoreSamplesArrive_ThenCountedAsDroppedNotStored) {
  // GIVEN a channel for 3 samples
  Channel c("period", "loop period", 3);
  // WHEN 5 samples arrive
  for (std::int64_t i = 1; i <= 5; ++i) c.record(i * 1000, i);
  // THEN the first 3 are kept, the other 2 only counted
  EXPECT_EQ(c.size(), 3U);
  EXPECT_EQ(c.dropped(), 2U);
  EXPECT_EQ(c.values_ns(), (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(c.times_ns(), (std::vector<std::int64_t>{1000, 2000, 3000}));
}

TEST(Channel, GivenCapacityAboveTheCap_WhenFilled_ThenItHoldsKMaxChannelCapacity) {
  // GIVEN a channel asking for twice the cap
  Channel c("big", "more than the cap", 2 * kMaxChannelCapacity);
  // WHEN the cap plus 3 samples arrive
  const std::size_t n = kMaxChannelCapacity + 3;
  for (std::size_t i = 0; i < n; ++i) {
    c.record(static_cast<std::int64_t>(i), static_cast<std::int64_t>(i));
  }
  // THEN it stored kMaxChannelCapacity of them and dropped the 3 beyond
  EXPECT_EQ(c.size(), kMaxChannelCapacity);
  EXPECT_EQ(c.dropped(), 3U);
  EXPECT_EQ(c.values_ns().back(), static_cast<std::int64_t>(kMaxChannelCapacity - 1));
}

TEST(Channel, GivenNanosecondValues_WhenSummarised_ThenMicroseconds) {
  // GIVEN values of 1000, 2000 and 3000 ns
  Channel c("hop", "one hop", 8);
  c.record(1, 1000);
  c.record(2, 3000);
  c.record(3, 2000);
  // WHEN summarised
  const metrics::LatencySummary s = c.summary();
  // THEN in us: min 1, p50 2, max 3, mean 2, over 3 samples
  EXPECT_EQ(s.count, 3U);
  EXPECT_DOUBLE_EQ(s.min_us, 1.0);
  EXPECT_DOUBLE_EQ(s.p50_us, 2.0);
  EXPECT_DOUBLE_EQ(s.max_us, 3.0);
  EXPECT_DOUBLE_EQ(s.mean_us, 2.0);
}

TEST(Channel, GivenReservedChannel_WhenRecordedManyTimes_ThenNoHeapAllocation) {
  // GIVEN a channel reserved for 10000 samples
  constexpr int kSamples = 10'000;
  Channel c("tick_lateness", "tick lateness", kSamples);
  // WHEN it records all of them
  const std::int64_t thread_before = thread_allocation_count();
  const std::int64_t process_before = process_allocation_count();
  for (int i = 0; i < kSamples; ++i) c.record(i, 2 * i);
  const std::int64_t thread_after = thread_allocation_count();
  const std::int64_t process_after = process_allocation_count();
  // THEN neither this thread nor the process allocated
  EXPECT_EQ(c.size(), static_cast<std::size_t>(kSamples));
  EXPECT_EQ(thread_after - thread_before, 0);
  EXPECT_EQ(process_after - process_before, 0);
}

TEST(AllocationCounter, GivenTheCounters_WhenOneNewIsMade_ThenBothRaiseByOne) {
  // GIVEN the counters now
  const std::int64_t thread_before = thread_allocation_count();
  const std::int64_t process_before = process_allocation_count();
  // WHEN one int is allocated (volatile: the allocation may not be elided)
  int* volatile p = new int(3);
  const std::int64_t thread_after = thread_allocation_count();
  const std::int64_t process_after = process_allocation_count();
  delete p;
  // THEN both counted it, so the zeros above are meaningful
  EXPECT_EQ(thread_after - thread_before, 1);
  EXPECT_EQ(process_after - process_before, 1);
}

// --- LoopProbe: cost -----------------------------------------------------------------------------

TEST(LoopProbe, GivenProbeNeverStarted_WhenSummarised_ThenCostNotMeasured) {
  // GIVEN a probe with a channel but no run (end_run alone does not start one)
  LoopProbe p("sensors");
  p.add_channel("hop", "one hop", 4).record(1, 2);
  p.iteration();
  p.end_run(kRunStartNs);
  // WHEN summarised
  const nlohmann::json j = p.to_json();
  // THEN the service is named, the cost is not measured and no iteration counted
  EXPECT_FALSE(p.started());
  EXPECT_EQ(p.iterations(), 0U);
  EXPECT_EQ(j["service"], "sensors");
  EXPECT_EQ(j["cost"]["measured"], false);
  EXPECT_FALSE(j["cost"].contains("loop_iterations"));
  EXPECT_EQ(j["channels"]["hop"]["samples"], 1);
}

TEST(LoopProbe, GivenStartedButNotEnded_WhenSummarised_ThenCostNotMeasured) {
  // GIVEN a probe in the middle of its run
  LoopProbe p("controller");
  p.start_run(kRunStartNs);
  p.iteration();
  // WHEN summarised  THEN the cost is not measured yet
  EXPECT_TRUE(p.started());
  EXPECT_EQ(p.to_json()["cost"]["measured"], false);
}

TEST(LoopProbe, GivenRunPastTheWarmup_WhenEnded_ThenIterationsWallCpuAndRss) {
  // GIVEN a run of kWarmupIterations + 50 iterations over 2.5 s of given clock
  const std::uint64_t n = kWarmupIterations + 50;
  // WHEN it ends
  const nlohmann::json cost = cost_after(n);
  // THEN the cost counts them, 50 after the warm-up, with a sane wall time, CPU and RSS
  EXPECT_EQ(cost["measured"], true);
  EXPECT_EQ(cost["loop_iterations"], n);
  EXPECT_EQ(cost["warmup_iterations"], kWarmupIterations);
  EXPECT_EQ(cost["iterations_after_warmup"], 50U);
  EXPECT_DOUBLE_EQ(cost["wall_s"].get<double>(), 2.5);
  EXPECT_GE(cost["cpu_s"].get<double>(), 0.0);
  EXPECT_GE(cost["cpu_pct_of_one_core"].get<double>(), 0.0);
  EXPECT_GT(cost["peak_rss_mib"].get<double>(), 0.0);
  EXPECT_EQ(cost["allocations_after_warmup_loop_thread"], 0);
  EXPECT_EQ(cost["allocations_after_warmup_process"], 0);
  EXPECT_DOUBLE_EQ(cost["allocations_per_iteration_loop_thread"].get<double>(), 0.0);
}

TEST(LoopProbe, GivenRunShorterThanTheWarmup_WhenEnded_ThenNothingAfterTheWarmup) {
  // GIVEN a run of 10 iterations, fewer than kWarmupIterations
  // WHEN it ends
  const nlohmann::json cost = cost_after(10);
  // THEN all 10 count as warm-up, none after it, and no allocations are reported
  EXPECT_EQ(cost["measured"], true);
  EXPECT_EQ(cost["loop_iterations"], 10U);
  EXPECT_EQ(cost["warmup_iterations"], 10U);
  EXPECT_EQ(cost["iterations_after_warmup"], 0U);
  EXPECT_EQ(cost["allocations_after_warmup_loop_thread"], 0);
  EXPECT_DOUBLE_EQ(cost["allocations_per_iteration_process"].get<double>(), 0.0);
}

TEST(LoopProbe, GivenAllocationsInAndAfterTheWarmup_WhenEnded_ThenOnlyThoseAfterItCount) {
  // GIVEN a run that allocates 7 times during the warm-up and 5 times after it on the loop
  // thread, while another thread allocates 4 times after the warm-up
  std::atomic<bool> go{false};
  std::atomic<bool> done{false};
  std::thread other([&] {
    while (!go.load()) std::this_thread::yield();
    for (int i = 0; i < kAllocsOnOtherThread; ++i) {
      int* volatile q = new int(i);
      delete q;
    }
    done.store(true);
  });
  LoopProbe p("controller");
  int* volatile early[kAllocsInWarmup] = {};
  int* volatile late[kAllocsAfterWarmup] = {};
  // WHEN the run goes through the warm-up, allocates, and ends
  p.start_run(kRunStartNs);
  for (int i = 0; i < kAllocsInWarmup; ++i) early[i] = new int(i);
  for (std::uint64_t i = 0; i < kWarmupIterations; ++i) p.iteration();
  for (int i = 0; i < kAllocsAfterWarmup; ++i) late[i] = new int(i);
  go.store(true);
  while (!done.load()) std::this_thread::yield();
  p.iteration();
  p.end_run(kRunStartNs + 1'000'000);
  other.join();
  for (int* q : early) delete q;
  for (int* q : late) delete q;
  // THEN the loop thread shows exactly its 5 after the warm-up, the process those and the 4
  const nlohmann::json cost = p.to_json()["cost"];
  EXPECT_EQ(cost["iterations_after_warmup"], 1U);
  EXPECT_EQ(cost["allocations_after_warmup_loop_thread"], kAllocsAfterWarmup);
  EXPECT_EQ(cost["allocations_after_warmup_process"], kAllocsAfterWarmup + kAllocsOnOtherThread);
  EXPECT_DOUBLE_EQ(cost["allocations_per_iteration_loop_thread"].get<double>(),
                   static_cast<double>(kAllocsAfterWarmup));
}

TEST(LoopProbe, GivenEndedRun_WhenIteratedStartedOrEndedAgain_ThenTheCostStays) {
  // GIVEN a run of 3 iterations ended after 1 s
  LoopProbe p("supervisor");
  p.start_run(kRunStartNs);
  for (int i = 0; i < 3; ++i) p.iteration();
  p.end_run(kRunStartNs + 1'000'000'000);
  // WHEN iterated, started and ended once more
  p.iteration();
  p.start_run(kRunStartNs + 2'000'000'000);
  p.end_run(kRunStartNs + 9'000'000'000);
  // THEN the first run's iterations and wall time stand
  const nlohmann::json cost = p.to_json()["cost"];
  EXPECT_EQ(p.iterations(), 3U);
  EXPECT_EQ(cost["loop_iterations"], 3U);
  EXPECT_DOUBLE_EQ(cost["wall_s"].get<double>(), 1.0);
}

// --- LoopProbe: counters, channels, JSON ---------------------------------------------------------

TEST(LoopProbe, GivenCounters_WhenSummarised_ThenUnderCountersWithTheLastValue) {
  // GIVEN two counters, one set twice
  LoopProbe p("plant");
  p.set_counter("deadline_misses", 4);
  p.set_counter("rejected_inputs", 1);
  p.set_counter("rejected_inputs", 2);
  // WHEN summarised  THEN both are there, the second with its last value
  const nlohmann::json counters = p.to_json()["counters"];
  EXPECT_EQ(counters.size(), 2U);
  EXPECT_EQ(counters["deadline_misses"], 4U);
  EXPECT_EQ(counters["rejected_inputs"], 2U);
}

TEST(LoopProbe, GivenChannels_WhenSummarised_ThenEachWithDescriptionSamplesDroppedAndLatency) {
  // GIVEN a channel of 1, 2, 3 us (one dropped) and an empty one
  LoopProbe p("controller");
  Channel& hop = p.add_channel("sensor_hop", "sensor sample stamp -> arrival", 3);
  p.add_channel("empty", "never recorded", 4);
  hop.record(10, 1000);
  hop.record(20, 2000);
  hop.record(30, 3000);
  hop.record(40, 4000);
  // WHEN summarised
  const nlohmann::json ch = p.to_json()["channels"];
  // THEN both channels appear with their description, counts and a latency summary [us]
  ASSERT_TRUE(ch.contains("sensor_hop"));
  ASSERT_TRUE(ch.contains("empty"));
  const nlohmann::json& j = ch["sensor_hop"];
  EXPECT_EQ(j["description"], "sensor sample stamp -> arrival");
  EXPECT_EQ(j["samples"], 3U);
  EXPECT_EQ(j["dropped"], 1U);
  const nlohmann::json& lat = j["latency_us"];
  for (const char* key :
       {"unit", "count", "p50", "p90", "p99", "p99_9", "max", "histogram_lo_hi_count"}) {
    EXPECT_TRUE(lat.contains(key)) << key;
  }
  EXPECT_EQ(lat["unit"], "us");
  EXPECT_EQ(lat["count"], 3U);
  EXPECT_DOUBLE_EQ(lat["p50"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(lat["max"].get<double>(), 3.0);
  std::uint64_t binned = 0;
  for (const nlohmann::json& bin : lat["histogram_lo_hi_count"]) {
    ASSERT_EQ(bin.size(), 3U);
    EXPECT_LT(bin[0].get<double>(), bin[1].get<double>());
    binned += bin[2].get<std::uint64_t>();
  }
  EXPECT_EQ(binned, 3U);
  EXPECT_EQ(ch["empty"]["samples"], 0U);
  EXPECT_EQ(ch["empty"]["latency_us"]["count"], 0U);
}

TEST(LatencyJson, GivenSummary_WhenConverted_ThenEveryFieldUnderItsKey) {
  // GIVEN a summary with distinct values and two bins
  metrics::LatencySummary s;
  s.count = 7;
  s.min_us = 1.5;
  s.p50_us = 2.5;
  s.p90_us = 3.5;
  s.p99_us = 4.5;
  s.p999_us = 5.5;
  s.max_us = 6.5;
  s.mean_us = 3.0;
  s.histogram = {{1.0, 2.0, 3}, {2.0, 8.0, 4}};
  // WHEN converted
  const nlohmann::json j = to_json(s);
  // THEN each value is under its key, and the bins are [lo, hi, count]
  EXPECT_EQ(j["unit"], "us");
  EXPECT_EQ(j["count"], 7U);
  EXPECT_DOUBLE_EQ(j["min"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["p50"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(j["p90"].get<double>(), 3.5);
  EXPECT_DOUBLE_EQ(j["p99"].get<double>(), 4.5);
  EXPECT_DOUBLE_EQ(j["p99_9"].get<double>(), 5.5);
  EXPECT_DOUBLE_EQ(j["max"].get<double>(), 6.5);
  EXPECT_DOUBLE_EQ(j["mean"].get<double>(), 3.0);
  EXPECT_EQ(j["histogram_lo_hi_count"], nlohmann::json::parse("[[1.0, 2.0, 3], [2.0, 8.0, 4]]"));
}

// --- LoopProbe: files ----------------------------------------------------------------------------

TEST_F(ProbeFiles, GivenRecordedRun_WhenWritten_ThenJsonAndCsvWithTimesSinceTheStart) {
  // GIVEN a run with two channels, samples taken 10, 20 and 30 ns after its start
  LoopProbe p("plant");
  Channel& a = p.add_channel("a", "first", 4);
  Channel& b = p.add_channel("b", "second", 4);
  p.start_run(kRunStartNs);
  a.record(kRunStartNs + 10, 1500);
  b.record(kRunStartNs + 20, -7);
  a.record(kRunStartNs + 30, 2500);
  p.end_run(kRunStartNs + 40);
  p.set_counter("deadline_misses", 2);
  // WHEN written
  const fs::path json = dir_ / "plant.stats.json";
  const fs::path csv = dir_ / "plant.samples.csv";
  p.write(json.string(), csv.string());
  // THEN the JSON is to_json(), and the CSV has the header and one row per sample, t since start
  EXPECT_EQ(read_json(json), p.to_json());
  EXPECT_EQ(lines_of(csv), (std::vector<std::string>{"channel,t_ns,value_ns", "a,10,1500",
                                                     "a,30,2500", "b,20,-7"}));
}

TEST_F(ProbeFiles, GivenMissingFolder_WhenWritten_ThenRuntimeErrorNamingTheFile) {
  // GIVEN a probe with a sample, and paths in a folder that does not exist
  LoopProbe p("sensors");
  p.add_channel("a", "first", 4).record(1, 1);
  const std::string missing_json = (dir_ / "missing" / "sensors.stats.json").string();
  const std::string missing_csv = (dir_ / "missing" / "sensors.samples.csv").string();
  const std::string good_json = (dir_ / "sensors.stats.json").string();
  // WHEN the JSON, then only the CSV, cannot be written
  // THEN each throws std::runtime_error naming the file that failed
  try {
    p.write(missing_json, (dir_ / "sensors.samples.csv").string());
    ADD_FAILURE() << "no exception for " << missing_json;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing_json), std::string::npos) << e.what();
  }
  try {
    p.write(good_json, missing_csv);
    ADD_FAILURE() << "no exception for " << missing_csv;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing_csv), std::string::npos) << e.what();
  }
}

TEST(SamplesCsvPath, GivenStatsJsonOrOtherName_WhenMapped_ThenSamplesCsvNextToIt) {
  // GIVEN stats file names with and without ".stats.json"  WHEN mapped  THEN the CSV's name
  EXPECT_EQ(samples_csv_path("a/plant.stats.json"), "a/plant.samples.csv");
  EXPECT_EQ(samples_csv_path("plant.stats.json"), "plant.samples.csv");
  EXPECT_EQ(samples_csv_path("x.json"), "x.json.samples.csv");
  EXPECT_EQ(samples_csv_path(".stats.json"), ".samples.csv");
  EXPECT_EQ(samples_csv_path("json"), "json.samples.csv");
}

}  // namespace
}  // namespace heli::probe
