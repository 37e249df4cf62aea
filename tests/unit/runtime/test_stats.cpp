// unit.runtime.stats: the services' side of the loop probe: channel sizes for a run and the
// --stats files written at stop. No DDS participant, no timing.
#include <gtest/gtest.h>
#include <spdlog/logger.h>
#include <spdlog/sinks/ostream_sink.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

#include "heli/runtime/stats.hpp"

namespace heli::runtime {
namespace {

namespace fs = std::filesystem;

/// A logger whose lines land in `out`.
spdlog::logger logger_into(std::ostringstream& out) {
  return spdlog::logger("stats_test", std::make_shared<spdlog::sinks::ostream_sink_st>(out));
}

TEST(ChannelCapacity, GivenGrowingStepCounts_WhenSized_ThenRoomForEveryStepAndGrowing) {
  // GIVEN runs of 0 to 100000 plant steps
  std::size_t previous = 0;
  for (const std::uint64_t steps : {0ULL, 1ULL, 1000ULL, 10'000ULL, 100'000ULL}) {
    // WHEN their channels are sized
    const std::size_t cap = channel_capacity(steps);
    // THEN each holds the steps plus 25 %, and a longer run gets more
    EXPECT_GE(cap, steps + steps / 4) << steps;
    EXPECT_GT(cap, previous) << steps;
    previous = cap;
  }
}

TEST(ChannelCapacity, GivenHugeStepCounts_WhenSized_ThenCappedAtKServiceChannelSamples) {
  // GIVEN runs far longer than a channel may hold
  for (const std::uint64_t steps :
       {std::uint64_t{probe::kMaxChannelCapacity}, std::uint64_t{10'000'000},
        std::uint64_t{1} << 40, std::numeric_limits<std::uint64_t>::max()}) {
    // WHEN sized  THEN never beyond the services' cap (itself within the probe's), and at it
    EXPECT_EQ(channel_capacity(steps), kServiceChannelSamples) << steps;
    EXPECT_LE(channel_capacity(steps), probe::kMaxChannelCapacity) << steps;
  }
}

TEST(WriteStats, GivenNoStatsOption_WhenWritten_ThenNothingWrittenAndOk) {
  // GIVEN options without --stats
  probe::LoopProbe p("plant");
  ServiceOptions o;
  std::ostringstream log_text;
  spdlog::logger log = logger_into(log_text);
  // WHEN the stats are written  THEN nothing happens and the exit code is ok
  EXPECT_EQ(write_stats(p, o, log), kExitOk);
  EXPECT_EQ(log_text.str(), "");
}

TEST(WriteStats, GivenStatsFile_WhenWritten_ThenJsonAndSamplesCsvNextToIt) {
  // GIVEN --stats DIR/plant.stats.json and a probe with one sample
  const fs::path dir = fs::temp_directory_path() / ("heli_write_stats_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  probe::LoopProbe p("plant");
  p.add_channel("hop", "one hop", 4).record(1, 1000);
  ServiceOptions o;
  o.stats_file = (dir / "plant.stats.json").string();
  std::ostringstream log_text;
  spdlog::logger log = logger_into(log_text);
  // WHEN the stats are written
  const int rc = write_stats(p, o, log);
  // THEN both files are there, the log names them, and the exit code is ok
  EXPECT_EQ(rc, kExitOk);
  EXPECT_TRUE(fs::is_regular_file(dir / "plant.stats.json"));
  EXPECT_TRUE(fs::is_regular_file(dir / "plant.samples.csv"));
  EXPECT_NE(log_text.str().find(o.stats_file), std::string::npos) << log_text.str();
  EXPECT_NE(log_text.str().find((dir / "plant.samples.csv").string()), std::string::npos);
  fs::remove_all(dir);
}

TEST(WriteStats, GivenStatsFileInMissingFolder_WhenWritten_ThenOutputExitAndTheFileLogged) {
  // GIVEN --stats in a folder that does not exist
  probe::LoopProbe p("sensors");
  ServiceOptions o;
  o.stats_file = "/nonexistent_heli_folder/sensors.stats.json";
  std::ostringstream log_text;
  spdlog::logger log = logger_into(log_text);
  // WHEN the stats are written
  const int rc = write_stats(p, o, log);
  // THEN kExitOutput, and the error names --stats and the file
  EXPECT_EQ(rc, kExitOutput);
  EXPECT_NE(log_text.str().find("--stats"), std::string::npos) << log_text.str();
  EXPECT_NE(log_text.str().find(o.stats_file), std::string::npos) << log_text.str();
}

}  // namespace
}  // namespace heli::runtime
