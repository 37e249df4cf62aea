// heli-sim as a user runs it: --help, a bad file, a short run with its files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "process.hpp"

namespace {

namespace fs = std::filesystem;

using Result = heli::test::ShellResult;

Result run(const std::string& args) {
  return heli::test::run_shell(std::string(HELI_BIN_DIR) + "/heli-sim " + args);
}

// paper.yaml with one text replacement, written into the scenarios folder's sibling so that
// its relative paths resolve.
std::string scenario_variant(const std::string& name, const std::string& from,
                             const std::string& to) {
  const std::string dir = std::string(HELI_DEPLOY_DIR) + "/scenarios/";
  std::ifstream in(dir + "paper.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos);
  text.replace(pos, from.size(), to);
  for (std::string::size_type p; (p = text.find("../config/")) != std::string::npos;) {
    text.replace(p, 10, std::string(HELI_DEPLOY_DIR) + "/config/");
  }
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(HeliSimCli, GivenHelp_WhenRun_ThenUsageNamesOptionsAndExitCodes) {
  const Result r = run("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("--scenario"), std::string::npos);
  EXPECT_NE(r.output.find("--preset"), std::string::npos);
  EXPECT_NE(r.output.find("Exit codes"), std::string::npos);
}

TEST(HeliSimCli, GivenTypoInScenario_WhenRun_ThenExit1NamingFileAndField) {
  const std::string path = scenario_variant("typo.yaml", "duration_s: 20.0", "duration: 20.0");
  const Result r = run("--scenario " + path + " --out " + ::testing::TempDir() + "typo_out");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find(path), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("duration: unknown field"), std::string::npos) << r.output;
}

TEST(HeliSimCli, GivenUnknownPreset_WhenRun_ThenExit1ListingPresets) {
  const Result r =
      run("--scenario " + std::string(HELI_DEPLOY_DIR) +
          "/scenarios/paper.yaml --preset fancy --out " + ::testing::TempDir() + "preset_out");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("tuned"), std::string::npos) << r.output;
}

TEST(HeliSimCli, GivenShortRun_WhenRun_ThenCsvSummaryPlotsAndLogWritten) {
  // GIVEN the paper scenario cut to 3 s (only the roll step happens)
  const std::string path = scenario_variant("short.yaml", "duration_s: 20.0", "duration_s: 3.0");
  const fs::path out = fs::path(::testing::TempDir()) / "short_out";
  fs::remove_all(out);
  // WHEN heli-sim runs it
  const Result r = run("--scenario " + path + " --out " + out.string());
  // THEN it ran (criteria on yaw cannot be met in 3 s: exit 3 names the failed criterion)
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("FAIL"), std::string::npos) << r.output;
  // and every file is there
  for (const char* f : {"timeseries.csv", "summary.json", "heli-sim.log", "tracking.png",
                        "actuators.png", "eso_roll.png", "eso_pitch.png", "eso_yaw.png"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  std::ifstream csv(out / "timeseries.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t_s,ref_roll_rad,", 0), 0u) << header;
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 3000u);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["steps"], 3000);
  for (const char* ch : {"roll", "pitch", "yaw"}) {
    for (const char* key : {"rms_error_deg", "max_error_deg", "overshoot_pct", "rise_time_s",
                            "settling_time_s", "steady_state_error_deg", "eso_rms_error_deg"}) {
      EXPECT_TRUE(j[ch].contains(key)) << ch << "." << key;
    }
  }
  EXPECT_TRUE(j["roll"]["overshoot_pct"].is_number());
  EXPECT_TRUE(j["yaw"]["overshoot_pct"].is_null());  // no yaw step within 3 s
  EXPECT_EQ(j["pass"], false);
}

TEST(HeliSimCli, GivenOutFolderWithQuoteAndSpace_WhenRun_ThenPlotsStillWritten) {
  // GIVEN an output folder whose name would break a shell command line
  const std::string path = scenario_variant("quote.yaml", "duration_s: 20.0", "duration_s: 1.0");
  const fs::path out = fs::path(::testing::TempDir()) / "it's a run";
  fs::remove_all(out);
  // WHEN heli-sim runs into it (the argument is quoted for popen's shell only)
  const Result r = run("--scenario " + path + " --out \"" + out.string() + "\"");
  // THEN the plot script got the folder intact
  EXPECT_EQ(r.code, 3) << r.output;  // criteria on steps that never happen in 1 s
  EXPECT_TRUE(fs::exists(out / "tracking.png")) << r.output;
}

}  // namespace
