// Study aggregation and files: counts and statistics from hand-made records, the number
// format, runs.csv's shape and the report's sections.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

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
