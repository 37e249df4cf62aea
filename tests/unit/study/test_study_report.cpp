// Study aggregation and files: counts and statistics from hand-made records, the number
// format, runs.csv's shape and the report's sections.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "heli/study/study_report.hpp"

namespace heli::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

StudyPlan plan_of_two() {
  StudyPlan p;
  p.name = "hand";
  p.runs_per_cell = 3;
  p.controllers = {{"adrc", "/x/adrc.yaml", "how: by hand\n"}, {"pid", "/x/pid.yaml", ""}};
  Cell c;
  c.name = "inertia_1.3";
  c.group = "inertia";
  c.scenario_file = "/x/s.yaml";
  c.change = Change::kInertiaScale;
  c.value = 1.3;
  c.runs = 3;
  c.flown_by = {true, true};
  p.cells = {c};
  p.targets = {"inertia_1.3", "inertia_1.3", "inertia", "adrc", "pid", 2.0, ""};
  return p;
}

RunRecord record(std::size_t controller, int run, double iae, double sse, bool completed = true) {
  RunRecord r;
  r.spec = {controller, 0, run, static_cast<std::uint64_t>(run)};
  r.completed = completed;
  for (auto& ch : r.channels) ch.fill(kNaN);
  r.channels[0][kOvershootPct] = 5.0;
  r.channels[0][kSteadyErrorDeg] = sse;
  r.channels[0][kDistIaeDegS] = iae;
  r.channels[0][kDistPeakDeg] = 1.0;
  for (auto& ch : r.channels) ch[kFinalErrorDeg] = 0.2;
  if (!completed) {
    for (auto& ch : r.channels) ch.fill(kNaN);
  }
  return r;
}

std::vector<RunRecord> hand_records() {
  return {record(0, 0, 0.4, 0.1),       record(0, 1, 0.6, 0.1), record(0, 2, 0.5, 0.1),
          record(1, 0, 1.0, 0.1),       record(1, 1, 1.2, 2.0),  // not at rest: not stable
          record(1, 2, 0.0, 0.0, false)};                        // diverged
}

TEST(Aggregate, GivenHandRecords_WhenAggregated_ThenCountsAndStatisticsFollow) {
  const StudyStats s = aggregate(plan_of_two(), hand_records());
  const PairStats& a = s[0][0];
  const PairStats& p = s[1][0];
  EXPECT_EQ(a.runs, 3);
  EXPECT_EQ(a.completed, 3);
  EXPECT_EQ(a.stable, 3);
  EXPECT_NEAR(a.metric[0][kDistIaeDegS].mean, 0.5, 1e-15);
  EXPECT_NEAR(a.metric[0][kDistIaeDegS].std, 0.1, 1e-15);
  EXPECT_EQ(p.runs, 3);
  EXPECT_EQ(p.completed, 2);
  EXPECT_EQ(p.stable, 1);
  EXPECT_NEAR(p.metric[0][kDistIaeDegS].mean, 1.1, 1e-15);
  EXPECT_EQ(p.metric[0][kDistIaeDegS].n, 2);
  EXPECT_EQ(p.metric[0][kDistIaeDegS].n_nan, 1);  // the diverged run
  EXPECT_EQ(p.metric[1][kDistIaeDegS].n, 0);      // pitch had no disturbance
}

TEST(FormatStats, GivenStats_WhenFormatted_ThenThreeSignificantDigitsAndSpread) {
  Stats s;
  s.n = 3;
  s.mean = 1.23456;
  s.std = 0.04567;
  EXPECT_EQ(format_stats(s), "1.23 ± 0.046");
  s.n = 1;
  EXPECT_EQ(format_stats(s), "1.23");
  s.n = 0;
  EXPECT_EQ(format_stats(s), "—");
}

TEST(StudyFiles, GivenHandRecords_WhenWritten_ThenRunsCsvAndReportHaveTheirParts) {
  const StudyPlan plan = plan_of_two();
  const std::vector<RunRecord> records = hand_records();
  const StudyStats stats = aggregate(plan, records);
  const std::string dir = ::testing::TempDir();
  write_runs_csv(dir + "runs.csv", plan, records);
  StudyInfo info;
  info.command = "heli-study --study hand.yaml";
  info.total_runs = records.size();
  write_report(dir + "report.md", plan, stats, info, {"figures/robustness_inertia.png"});

  // runs.csv: a header with 9 + 3 x 12 columns and one line per record, empty where NaN
  std::ifstream csv(dir + "runs.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(std::count(header.begin(), header.end(), ',') + 1, 9 + 3 * kMetricCount);
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 6);

  std::stringstream md;
  md << std::ifstream(dir + "report.md").rdbuf();
  const std::string text = md.str();
  for (const char* part :
       {"# Control study: hand", "heli-study --study hand.yaml", "### adrc", "how: by hand",
        "## Targets", "| roll | 1.1 ± 0.14 | 0.5 ± 0.1 | 2.2 | met |",
        "| 1.3 | 3/3 | 1/3 | PID not stable here: not judged |",
        "![robustness_inertia](figures/robustness_inertia.png)", "## Sweeps", "## All cells",
        "| pid | roll | 2/3 | 1/3 |"}) {
    EXPECT_NE(text.find(part), std::string::npos) << "missing: " << part << "\n" << text;
  }
}

/// The specs of plan_of_two(), in expand()'s order (controller-major, then run).
std::vector<RunSpec> specs_of_two() {
  std::vector<RunSpec> specs;
  for (std::size_t c = 0; c < 2; ++c) {
    for (int run = 0; run < 3; ++run) specs.push_back({c, 0, run, static_cast<std::uint64_t>(run)});
  }
  return specs;
}

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(RunsCsv, GivenRecordsWritten_WhenReadBack_ThenEveryFigureExactlyAndItsSpec) {
  // GIVEN four of the six runs written in another order, one with a quoted reason and figures
  // with all 17 digits
  const StudyPlan plan = plan_of_two();
  const std::vector<RunRecord> all = hand_records();
  std::vector<RunRecord> some = {all[4], all[0], all[5], all[2]};
  some[0].channels[1][kRmsErrorDeg] = 0.1 + 0.2;  // 0.30000000000000004
  some[2].divergence_reason = "roll \"95\" deg, beyond 90";
  const std::string path = ::testing::TempDir() + "runs_roundtrip.csv";
  write_runs_csv(path, plan, some);
  // WHEN read back against the plan's six specs
  const std::vector<std::optional<RunRecord>> back = read_runs_csv(path, plan, specs_of_two());
  // THEN the four are at their specs' places, bit for bit, and the other two are missing
  ASSERT_EQ(back.size(), 6U);
  const std::size_t place[] = {4, 0, 5, 2};
  for (std::size_t k = 0; k < some.size(); ++k) {
    ASSERT_TRUE(back[place[k]].has_value()) << k;
    const RunRecord& r = *back[place[k]];
    EXPECT_EQ(r.spec.controller, some[k].spec.controller);
    EXPECT_EQ(r.spec.run, some[k].spec.run);
    EXPECT_EQ(r.completed, some[k].completed);
    EXPECT_EQ(r.divergence_reason, some[k].divergence_reason);
    for (std::size_t c = 0; c < 3; ++c) {
      for (std::size_t m = 0; m < kMetricCount; ++m) {
        const double a = r.channels[c][m];
        const double b = some[k].channels[c][m];
        EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << k << " " << kMetricNames[m];
      }
    }
  }
  EXPECT_FALSE(back[1].has_value());
  EXPECT_FALSE(back[3].has_value());
}

std::string error_reading(const std::string& path) {
  try {
    read_runs_csv(path, plan_of_two(), specs_of_two());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(RunsCsv, GivenFilesOfAnotherStudyOrBroken_WhenRead_ThenTheFileAndLineAreNamed) {
  // GIVEN a header of another study, a run no spec has, a run twice, a number that is not one
  const StudyPlan plan = plan_of_two();
  const std::string header = runs_csv_header();
  const std::string good = runs_csv_line(plan, hand_records()[0]);
  std::string unknown = good;
  unknown.replace(0, 4, "ladrc");
  std::string not_a_number = good;
  not_a_number.replace(not_a_number.rfind(','), 1, ",x");
  // WHEN read THEN each error names the file and the line
  const std::string other = write_text("runs_other.csv", "a,b,c\n" + good);
  EXPECT_NE(error_reading(other).find(other + ": line 1: not the header"), std::string::npos)
      << error_reading(other);
  std::string changed = good;
  changed.replace(changed.find(",1.3,"), 5, ",1.2,");
  const std::string moved = write_text("runs_moved.csv", header + changed);
  EXPECT_NE(error_reading(moved).find(": line 2: value: got '1.2', this study's cell "
                                      "'inertia_1.3' has '1.3'"),
            std::string::npos)
      << error_reading(moved);
  std::string junk = good;
  junk.replace(junk.find(",5,"), 3, ",5x,");
  const std::string stranger = write_text("runs_stranger.csv", header + good + unknown);
  EXPECT_NE(error_reading(stranger).find(": line 3: controller 'ladrc'"), std::string::npos)
      << error_reading(stranger);
  const std::string twice = write_text("runs_twice.csv", header + good + good);
  EXPECT_NE(error_reading(twice).find(": line 3: the same run a second time"), std::string::npos)
      << error_reading(twice);
  const std::string nan = write_text("runs_nan.csv", header + not_a_number);
  EXPECT_NE(error_reading(nan).find(": line 2: yaw.final_error_deg: got 'x"), std::string::npos)
      << error_reading(nan);
  const std::string trailing = write_text("runs_trailing.csv", header + junk);
  EXPECT_NE(error_reading(trailing).find(": line 2: roll."), std::string::npos)
      << error_reading(trailing);
  EXPECT_NE(error_reading(trailing).find("got '5x', accepted: a number or nothing"),
            std::string::npos)
      << error_reading(trailing);
  EXPECT_NE(error_reading(::testing::TempDir() + "runs_none.csv").find("cannot be read"),
            std::string::npos);
}

TEST(StudyFiles, GivenOracleCell_WhenReportWritten_ThenTorqueTableHasTheOracleColumn) {
  // GIVEN the hand plan with a second cell, the oracle's, where the adrc's IAE is 0.25 (its
  //       torque-cell mean is 0.5)
  StudyPlan plan = plan_of_two();
  Cell oracle = plan.cells[0];
  oracle.name = "oracle";
  oracle.group = "disturbance";
  oracle.change = Change::kOracleFeedforward;
  oracle.value = 1.0;
  plan.cells.push_back(oracle);
  plan.targets.oracle_cell = "oracle";
  std::vector<RunRecord> records = hand_records();
  for (int run = 0; run < 3; ++run) {
    RunRecord r = record(0, run, 0.25, 0.1);
    r.spec.cell = 1;
    records.push_back(r);
  }
  const StudyStats stats = aggregate(plan, records);
  // WHEN the report is written
  const std::string file = ::testing::TempDir() + "report_oracle.md";
  write_report(file, plan, stats, StudyInfo{}, {});
  std::stringstream md;
  md << std::ifstream(file).rdbuf();
  const std::string text = md.str();
  // THEN the torque table carries the oracle's IAE and the adrc / oracle ratio (0.5 / 0.25)
  for (const char* part : {"oracle IAE [deg·s] | adrc / oracle |",
                           "| roll | 1.1 ± 0.14 | 0.5 ± 0.1 | 2.2 | met | 0.25 ± 0 | 2 |"}) {
    EXPECT_NE(text.find(part), std::string::npos) << "missing: " << part << "\n" << text;
  }
}

}  // namespace
}  // namespace heli::study
