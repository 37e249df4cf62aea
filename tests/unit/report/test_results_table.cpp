#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "heli/report/results_table.hpp"

namespace heli::report {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("results_table_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// The table's line that starts with `label`, or "" when it has none.
std::string line_of(const std::string& table, const std::string& label) {
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(label, 0) == 0) return line;
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

json criterion(const std::string& channel, const std::string& metric, double max, json value,
               bool pass, json event_t_s = nullptr) {
  return {{"channel", channel},    {"metric", metric}, {"max", max},
          {"value", value},        {"pass", pass},     {"event", "step"},
          {"event_t_s", event_t_s}};
}

/// A summary.json as heli-sim writes one: a completed run, two steps judged, one missed.
json stepped_summary() {
  json s;
  s["scenario"] = "paper";
  s["preset"] = "tuned";
  s["status"] = "completed";
  s["sim_time_s"] = 20.0;
  s["real_time_factor"] = 150.26;
  s["rejected_controller_inputs"] = 2;
  s["sensor_dropouts"] = 0;
  for (const char* ch : {"roll", "pitch", "yaw"}) {
    s[ch] = {{"overshoot_pct", 0.6639},          {"settling_time_s", 0.78579},
             {"steady_state_error_deg", 0.0206}, {"eso_rms_error_deg", 0.02490},
             {"coupling_pct", 0.1417},           {"disturbances", json::array()}};
  }
  s["yaw"]["settling_time_s"] = 1.61249;
  s["criteria"] = json::array({criterion("roll", "overshoot_pct", 5.0, 0.6639, true, 1.0),
                               criterion("yaw", "settling_time_s", 1.5, 1.61249, false, 13.0),
                               criterion("pitch", "coupling_pct", 2.0, 0.1417, true, 10.0)});
  s["pass"] = false;
  return s;
}

TEST(ResultsTable, GivenCriteria_WhenTabled_ThenEachCellHasValueLimitAndVerdict) {
  // GIVEN a summary with a criterion met, one missed and channels without criteria
  const json s = stepped_summary();
  // WHEN it is tabled
  const std::string t = results_table(s, fresh_dir("cells").string());
  // THEN overshoot carries roll's criterion and the plain value elsewhere (2 decimals for %)
  const std::string overshoot = line_of(t, "overshoot [%]");
  EXPECT_TRUE(contains(overshoot, "0.66 (<=5) pass")) << t;
  EXPECT_TRUE(contains(overshoot, "0.66")) << t;
  // AND the missed settling criterion reads FAIL with the value at 3 decimals
  EXPECT_TRUE(contains(line_of(t, "settling, 2 % [s]"), "1.612 (<=1.5) FAIL")) << t;
  EXPECT_TRUE(contains(line_of(t, "settling, 2 % [s]"), "0.786")) << t;
  // AND a metric outside the always-shown four appears because a criterion names it
  EXPECT_TRUE(contains(line_of(t, "coupling [%]"), "0.14 (<=2) pass")) << t;
  // AND the verdict counts and names the miss with the event it came from
  EXPECT_TRUE(contains(t, "verdict: FAIL, 1 of 3 criteria missed")) << t;
  EXPECT_TRUE(contains(t, "yaw settling_time_s 1.612 > 1.5 (step at 13.000 s)")) << t;
  EXPECT_TRUE(contains(t, "status:  completed; 20.00 s simulated (150.3x real time)")) << t;
  EXPECT_TRUE(contains(t, "2 rejected controller inputs, 0 sensor dropouts")) << t;
}

TEST(ResultsTable, GivenNoCouplingCriterion_WhenTabled_ThenNoCouplingRow) {
  // GIVEN the same summary without its coupling criterion
  json s = stepped_summary();
  s["criteria"].erase(2);
  // WHEN tabled THEN only the always-shown rows are there
  const std::string t = results_table(s, fresh_dir("rows").string());
  EXPECT_EQ(line_of(t, "coupling [%]"), "") << t;
  EXPECT_NE(line_of(t, "ESO rms error [deg]"), "") << t;
  EXPECT_TRUE(contains(t, "1 of 2 criteria missed")) << t;
}

TEST(ResultsTable, GivenAllMet_WhenTabled_ThenPass) {
  // GIVEN a passing summary
  json s = stepped_summary();
  s["criteria"].erase(1);
  s["pass"] = true;
  // WHEN tabled THEN the verdict is PASS with the count
  const std::string t = results_table(s, fresh_dir("pass").string());
  EXPECT_TRUE(contains(t, "verdict: PASS, all 2 criteria met")) << t;
  EXPECT_FALSE(contains(t, "FAIL")) << t;
}

TEST(ResultsTable, GivenAbortedRun_WhenTabled_ThenStatusSaysWhy) {
  // GIVEN a distributed run the supervisor stopped, every criterion met until then
  json s = stepped_summary();
  s["criteria"].erase(1);
  s["status"] = "aborted";
  s["abort_reason"] = "failsafe: heartbeat lost: controller";
  s["pass"] = false;
  s["timing"] = {{"clock", "realtime"},
                 {"services", {{"plant", {{"deadline_missed", 3}}}, {"sensors", json::object()}}}};
  s["security"] = {{"level", "auth"}};
  // WHEN tabled
  const std::string t = results_table(s, fresh_dir("aborted").string());
  // THEN the status names the reason, the verdict does not claim a pass, the loop line counts
  EXPECT_TRUE(contains(t, "status:  aborted: failsafe: heartbeat lost: controller")) << t;
  EXPECT_TRUE(contains(t, "verdict: FAIL, all 2 criteria met, but the run did not complete")) << t;
  EXPECT_TRUE(contains(t, "loop:    realtime clock; deadline misses plant 3, sensors -")) << t;
  EXPECT_TRUE(contains(t, "DDS-Security auth")) << t;
}

TEST(ResultsTable, GivenDivergedRunAndNeverSettled_WhenTabled_ThenTimeReasonAndNever) {
  // GIVEN a diverged run whose roll step never settled (no value, an event)
  json s = stepped_summary();
  s["status"] = "diverged";
  s["divergence"] = {{"reason", "roll 95.0 deg beyond 90 deg"}, {"t_s", 3.25}};
  s["criteria"] =
      json::array({criterion("roll", "settling_time_s", 1.0, nullptr, false, 1.0),
                   criterion("pitch", "settling_time_s", 1.0, nullptr, false, nullptr)});
  // WHEN tabled
  const std::string t = results_table(s, fresh_dir("diverged").string());
  // THEN the status gives time and reason; a missing value is "never" with an event, "-" without
  EXPECT_TRUE(contains(t, "status:  diverged at t = 3.250 s: roll 95.0 deg beyond 90 deg")) << t;
  const std::string settling = line_of(t, "settling, 2 % [s]");
  EXPECT_TRUE(contains(settling, "never (<=1) FAIL")) << t;
  EXPECT_TRUE(contains(settling, "- (<=1) FAIL")) << t;
  EXPECT_TRUE(contains(t, "roll settling_time_s never reached, limit 1 (step at 1.000 s)")) << t;
  EXPECT_TRUE(contains(t, "pitch settling_time_s not measured (no such event in the run), limit 1"))
      << t;
}

TEST(ResultsTable, GivenDisturbances_WhenTabled_ThenWorstPeakAndIaeShown) {
  // GIVEN two roll disturbances and none on the other channels
  json s = stepped_summary();
  s["roll"]["disturbances"] = json::array(
      {{{"peak_deviation_deg", 0.2114}, {"iae_deg_s", 0.0301}, {"recovery_time_s", 0.0}},
       {{"peak_deviation_deg", 0.1502}, {"iae_deg_s", 0.0456}, {"recovery_time_s", 0.1}}});
  // WHEN tabled
  const std::string t = results_table(s, fresh_dir("dist").string());
  // THEN the rows show the worst of each figure for roll and "-" where there is none
  const std::string peak = line_of(t, "disturbance peak [deg]");
  const std::string iae = line_of(t, "disturbance IAE [deg s]");
  EXPECT_TRUE(contains(peak, "0.211")) << t;
  EXPECT_FALSE(contains(peak, "0.150")) << t;
  EXPECT_TRUE(contains(iae, "0.046")) << t;
  EXPECT_TRUE(contains(iae, "-")) << t;
}

TEST(ResultsTable, GivenManyMisses_WhenTabled_ThenSixListedAndTheRestCounted) {
  // GIVEN nine missed criteria
  json s = stepped_summary();
  s["criteria"] = json::array();
  for (int i = 0; i < 9; ++i) {
    s["criteria"].push_back(criterion("roll", "max_error_deg", 1.0, 2.0 + i, false, 1.0 + i));
  }
  // WHEN tabled THEN six are listed and the other three counted
  const std::string t = results_table(s, fresh_dir("many").string());
  EXPECT_TRUE(contains(t, "9 of 9 criteria missed")) << t;
  EXPECT_TRUE(contains(t, "roll max_error_deg 7.000 > 1")) << t;
  EXPECT_FALSE(contains(t, "roll max_error_deg 8.000 > 1")) << t;
  EXPECT_TRUE(contains(t, "... and 3 more")) << t;
}

TEST(ResultsTable, GivenMalformedSummary_WhenTabled_ThenDashesNotAnException) {
  // GIVEN summaries with fields of the wrong type, and not an object at all
  json s = stepped_summary();
  s["roll"]["overshoot_pct"] = "big";
  s["criteria"][0]["pass"] = "yes";
  s["sim_time_s"] = nullptr;
  // WHEN tabled THEN nothing throws and what cannot be read shows as "-" or not passed
  std::string t;
  ASSERT_NO_THROW(t = results_table(s, fresh_dir("bad").string()));
  EXPECT_TRUE(contains(line_of(t, "overshoot [%]"), "0.66 (<=5) FAIL")) << t;
  ASSERT_NO_THROW(t = results_table(json::array({1, 2}), fresh_dir("bad2").string()));
  EXPECT_TRUE(contains(t, "status:  unknown")) << t;
}

TEST(ResultsTable, GivenOutDir_WhenTabled_ThenPlotsAndLogsThereAreListed) {
  // GIVEN a run folder with two plots and a log
  const fs::path d = fresh_dir("files");
  for (const char* f : {"tracking.png", "eso_roll.png", "heli-sim.log", "timeseries.csv"}) {
    std::ofstream(d / f) << "x";
  }
  // WHEN tabled THEN each is named on its line, sorted
  const std::string t = results_table(stepped_summary(), d.string());
  EXPECT_EQ(line_of(t, "plots:"), "plots:   eso_roll.png tracking.png") << t;
  EXPECT_EQ(line_of(t, "logs:"), "logs:    heli-sim.log") << t;
  EXPECT_TRUE(contains(line_of(t, "results:"), d.string() + "/")) << t;
  EXPECT_FALSE(contains(line_of(t, "results:"), "recording.mcap")) << t;
  // AND once the folder holds a recording.mcap, the results line names it
  std::ofstream(d / "recording.mcap") << "x";
  const std::string with_mcap = results_table(stepped_summary(), d.string());
  EXPECT_TRUE(contains(line_of(with_mcap, "results:"), "recording.mcap")) << with_mcap;
}

TEST(ResultsTable, GivenMissingOrBrokenFile_WhenRead_ThenOneLineNamingIt) {
  // GIVEN a folder without summary.json, then one with a broken one
  const fs::path d = fresh_dir("read");
  // WHEN read THEN the line names the file and what is wrong
  EXPECT_TRUE(contains(results_table_of(d.string()), "summary.json does not exist"));
  std::ofstream(d / "summary.json") << "{\"status\": ";
  EXPECT_TRUE(contains(results_table_of(d.string()), "summary.json is not valid JSON"));
  std::ofstream(d / "summary.json") << stepped_summary().dump();
  EXPECT_TRUE(contains(results_table_of(d.string()), "verdict: FAIL"));
}

}  // namespace
}  // namespace heli::report
