// Study file loader: a valid file expands into cells; bad files fail naming file and field.
#include <gtest/gtest.h>

#include <fstream>
#include <initializer_list>
#include <string>

#include "heli/config/yaml_reader.hpp"
#include "heli/study/plan_yaml.hpp"

namespace heli::study {
namespace {

const std::string kDeploy = HELI_DEPLOY_DIR;

// Writes a study file to the test temp folder (its scenario paths are absolute).
std::string write_study(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "heli_plan_" + name;
  std::ofstream(path) << text;
  return path;
}

std::string valid_text() {
  return "name: t\nseed: 3\nruns_per_cell: 4\ncontrollers: [tuned, " + kDeploy +
         "/config/controller/pid.yaml]\ncells:\n"
         "  - {name: base, scenario: " +
         kDeploy +
         "/scenarios/disturbance.yaml}\n"
         "  - {group: inertia, scenario: " +
         kDeploy +
         "/scenarios/study/step_torque.yaml, change: inertia_scale, values: [0.7, 1.3],"
         " controllers: [pid]}\n"
         "targets: {tracking_cell: base, disturbance_cell: base, robustness_group: base,"
         " adrc: tuned, pid: pid}\n";
}

void expect_error(const std::string& text, std::initializer_list<std::string> fragments) {
  const std::string file = write_study("bad.yaml", text);
  try {
    load_plan(file);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const config::ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file), std::string::npos) << msg;
    for (const std::string& f : fragments) {
      EXPECT_NE(msg.find(f), std::string::npos) << "missing '" << f << "' in: " << msg;
    }
  }
}

TEST(PlanYaml, GivenValidFile_WhenLoaded_ThenCellsExpandedAndControllersResolved) {
  // GIVEN a study with a plain cell and a two-value sweep flown by one controller
  // WHEN loaded
  const StudyPlan p = load_plan(write_study("ok.yaml", valid_text()));
  // THEN two controllers labelled by file stem, three cells, sweep names from the values
  ASSERT_EQ(p.controllers.size(), 2u);
  EXPECT_EQ(p.controllers[0].label, "tuned");
  EXPECT_EQ(p.controllers[1].label, "pid");
  EXPECT_NE(p.controllers[1].how_tuned.find("Cascaded PID"), std::string::npos);
  EXPECT_EQ(p.seed, 3u);
  EXPECT_EQ(p.runs_per_cell, 4);
  ASSERT_EQ(p.cells.size(), 3u);
  EXPECT_EQ(p.cells[0].name, "base");
  EXPECT_EQ(p.cells[1].name, "inertia_0.7");
  EXPECT_EQ(p.cells[2].name, "inertia_1.3");
  EXPECT_EQ(p.cells[2].change, Change::kInertiaScale);
  EXPECT_DOUBLE_EQ(p.cells[2].value, 1.3);
  EXPECT_EQ(p.cells[0].flown_by, (std::vector<bool>{true, true}));
  EXPECT_EQ(p.cells[1].flown_by, (std::vector<bool>{false, true}));
  EXPECT_EQ(p.targets.robustness_group, "base");
}

TEST(PlanYaml, GivenShippedDefaultStudy_WhenLoaded_ThenEveryIssueScenarioIsThere) {
  const StudyPlan p = load_plan(kDeploy + "/study/default.yaml");
  std::vector<Change> seen;
  for (const Cell& c : p.cells) seen.push_back(c.change);
  for (Change c :
       {Change::kNoiseScale, Change::kSensorDelayMs, Change::kInertiaScale, Change::kMassScale,
        Change::kCyclicTravel, Change::kRandomMismatch, Change::kOracleFeedforward}) {
    EXPECT_NE(std::find(seen.begin(), seen.end(), c), seen.end()) << to_string(c);
  }
  EXPECT_GE(p.runs_per_cell, 50);
  EXPECT_EQ(p.targets.adrc, "tuned");
  EXPECT_EQ(p.targets.pid, "pid");
  EXPECT_EQ(p.targets.oracle_cell, "torque_oracle");
}

TEST(PlanYaml, GivenOracleCell_WhenLoaded_ThenTargetSetOrRefusedUnlessItFliesTheOracle) {
  // GIVEN the valid file with a cell flying the oracle and that cell as oracle_cell
  std::string t = valid_text();
  t.replace(t.find("targets: {"), 10,
            "  - {name: oracle, scenario: " + kDeploy +
                "/scenarios/disturbance.yaml, change: oracle_feedforward, value: 1}\n"
                "targets: {oracle_cell: oracle, ");
  // WHEN loaded  THEN the cell carries the change and value, and the target names it
  const StudyPlan p = load_plan(write_study("oracle.yaml", t));
  ASSERT_EQ(p.cells.size(), 4u);
  EXPECT_EQ(p.cells[3].change, Change::kOracleFeedforward);
  EXPECT_DOUBLE_EQ(p.cells[3].value, 1.0);
  EXPECT_EQ(p.targets.oracle_cell, "oracle");
  // GIVEN oracle_cell naming a cell without the oracle  THEN refused, naming what is accepted
  expect_error(std::string(t).replace(t.find("oracle_cell: oracle"), 19, "oracle_cell: base"),
               {"oracle_cell", "'base'", "change: oracle_feedforward"});
  // GIVEN a fraction outside 0..1  THEN refused
  expect_error(std::string(t).replace(t.find("value: 1}"), 9, "value: 2}"),
               {"value", "2", "0 to 1"});
}

TEST(PlanYaml, GivenBadFiles_WhenLoaded_ThenErrorNamesFieldValueAndAccepted) {
  std::string t = valid_text();
  expect_error(std::string(t).replace(t.find("inertia_scale"), 13, "wind_scale"),
               {"change", "wind_scale", "inertia_scale"});
  expect_error(std::string(t).replace(t.find("[0.7, 1.3]"), 10, "[0.7, 5]"),
               {"values", "5", "0.3 to 3"});
  expect_error(std::string(t).replace(t.find("controllers: [pid]"), 18, "controllers: [lqr]"),
               {"controllers", "lqr"});
  expect_error(std::string(t).replace(t.find("disturbance.yaml"), 16, "nothere.yaml"),
               {"scenario", "nothere.yaml"});
  expect_error(std::string(t).replace(t.find("runs_per_cell: 4"), 16, "runs_per_cell: 0"),
               {"runs_per_cell", "0"});
  expect_error(std::string(t).replace(t.find("disturbance_cell: base"), 22, "disturbance_cell: x"),
               {"disturbance_cell", "'x'"});
  expect_error(t + "cels: []\n", {"cels"});
  // a target judged on cells its controller does not fly: no verdict from 0 of 0 runs
  expect_error(
      std::string(t).replace(t.find("robustness_group: base"), 22, "robustness_group: inertia"),
      {"adrc", "'tuned' does not fly cell 'inertia_0.7'"});
  expect_error(std::string(t).replace(t.find("change: inertia_scale, "), 23, ""),
               {"values", "without 'change'"});
  expect_error(std::string(t).replace(t.find("controllers: [pid]"), 18, "controllers: []"),
               {"controllers", "empty"});
  expect_error(std::string(t).replace(t.find("name: base"), 10, "name: 'a,b'"),
               {"name", "'a,b'", "letters"});
}

}  // namespace
}  // namespace heli::study
