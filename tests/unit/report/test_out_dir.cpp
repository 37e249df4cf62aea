#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "error_message.hpp"
#include "heli/report/out_dir.hpp"

namespace heli::report {
namespace {
namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("out_dir_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void touch(const fs::path& p) {
  std::ofstream(p) << "x";
}

std::string error_of(const std::string& dir) {
  return test::error_message<OutputError>([&] { ensure_writable_dir(dir); });
}

TEST(OutDir, GivenMissingNestedFolder_WhenEnsured_ThenCreatedAndLeftEmpty) {
  // GIVEN a path two levels below an existing folder
  const fs::path d = fresh_dir("nested") / "a" / "b";
  // WHEN ensured THEN it exists and the probe file is gone
  EXPECT_EQ(error_of(d.string()), "");
  ASSERT_TRUE(fs::is_directory(d));
  EXPECT_TRUE(fs::is_empty(d));
}

TEST(OutDir, GivenPathUnderARegularFile_WhenEnsured_ThenOutputErrorNamesPathAndOsError) {
  // GIVEN a regular file, and a folder path below it
  const fs::path d = fresh_dir("enotdir");
  touch(d / "file");
  // WHEN ensured THEN both are refused with the path and "Not a directory"
  for (const fs::path& p : {d / "file", d / "file" / "sub"}) {
    const std::string m = error_of(p.string());
    EXPECT_EQ(m.rfind(p.string() + ": ", 0), 0U) << m;
    EXPECT_NE(m.find("Not a directory"), std::string::npos) << m;
  }
}

TEST(OutDir, GivenEarlierRunAndUserFiles_WhenPrepared_ThenOnlyOwnedFilesRemoved) {
  // GIVEN an earlier run's results, a user's notes, a file that only resembles a pattern, and a
  // folder named like an owned file
  const fs::path d = fresh_dir("owned");
  for (const char* f : {"summary.json", "timeseries.csv", "eso_roll.png", "notes.txt",
                        "my_summary.json", "dds_x.txt"}) {
    touch(d / f);
  }
  fs::create_directories(d / "heartbeats.csv");
  // WHEN prepared for a tool owning run_result_files() and a pattern
  std::vector<std::string> owned = run_result_files();
  owned.emplace_back("dds_*hz.csv");
  prepare_out_dir(d.string(), owned);
  // THEN the results are gone, everything else stays
  for (const char* f : {"summary.json", "timeseries.csv", "eso_roll.png"}) {
    EXPECT_FALSE(fs::exists(d / f)) << f;
  }
  for (const char* f : {"notes.txt", "my_summary.json", "dds_x.txt", "heartbeats.csv"}) {
    EXPECT_TRUE(fs::exists(d / f)) << f;
  }
}

TEST(OutDir, GivenPatternWithStar_WhenPrepared_ThenMatchingRunFilesRemoved) {
  // GIVEN two per-run CSVs and a name sharing only the head
  const fs::path d = fresh_dir("pattern");
  for (const char* f : {"dds_shm_copy_1000hz.csv", "dds_udp_100hz.csv", "dds_hz.txt"}) {
    touch(d / f);
  }
  // WHEN prepared THEN "dds_*hz.csv" took both CSVs and left the rest
  prepare_out_dir(d.string(), {"dds_*hz.csv"});
  EXPECT_FALSE(fs::exists(d / "dds_shm_copy_1000hz.csv"));
  EXPECT_FALSE(fs::exists(d / "dds_udp_100hz.csv"));
  EXPECT_TRUE(fs::exists(d / "dds_hz.txt"));
}

TEST(OutDir, GivenSomeResults_WhenListed_ThenOnlyExistingNamedInOrder) {
  // GIVEN summary.json and tracking.png only
  const fs::path d = fresh_dir("existing");
  touch(d / "tracking.png");
  touch(d / "summary.json");
  // WHEN listed against run_result_files() THEN just those two, in the list's order
  EXPECT_EQ(existing_files(d.string(), run_result_files()), "summary.json, tracking.png");
  EXPECT_EQ(existing_files((d / "none").string(), run_result_files()), "");
}

}  // namespace
}  // namespace heli::report
