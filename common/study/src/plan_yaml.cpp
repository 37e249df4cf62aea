#include "heli/study/plan_yaml.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "heli/config/run_yaml.hpp"
#include "heli/config/yaml_reader.hpp"

namespace heli::study {
namespace {

namespace fs = std::filesystem;

constexpr long long kMaxRunsPerCell = 100000;

struct ChangeRange {
  Change change;
  double lo, hi;  // accepted values
};
// Bounds keep every cell physical: noise from none to 10x, a delay up to 100 ms, true inertia
// and mass from a third to three times the design values, cyclic travel from 5 % to 100 %.
constexpr std::array<ChangeRange, 7> kChanges{{
    {Change::kNoiseScale, 0.0, 10.0},
    {Change::kSensorDelayMs, 0.0, 100.0},
    {Change::kInertiaScale, 0.3, 3.0},
    {Change::kMassScale, 0.3, 3.0},
    {Change::kCyclicTravel, 0.05, 1.0},
    {Change::kRandomMismatch, 0.0, 0.7},
    {Change::kOracleFeedforward, 0.0, 1.0},
}};

// The preset file's leading '#' lines, without the '# ': its own account of how it was tuned.
std::string leading_comment(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::string out;
  while (std::getline(in, line) && !line.empty() && line[0] == '#') {
    out += line.size() > 2 ? line.substr(2) : std::string();
    out += '\n';
  }
  return out;
}

// Cell names and controller labels become folder names, file names and runs.csv fields.
bool safe_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_' || ch == '-' || ch == '.';
  });
}

std::string value_name(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// The study's controllers, in file order; their labels go to `labels`.
void parse_controllers(const config::YamlNode& root, const fs::path& dir, StudyPlan& plan,
                       std::vector<std::string>& labels) {
  for (const config::YamlNode& c : root.child("controllers").elements()) {
    if (!c.is_scalar()) root.fail("controllers", "each entry is a preset name or file");
    const std::string given = c.as_string();
    const std::string resolved =
        config::resolve_preset(fs::path(given).has_parent_path() ? (dir / given).string() : given);
    ControllerEntry e;
    e.label = fs::path(resolved).stem().string();
    e.preset_file = resolved;
    e.how_tuned = leading_comment(resolved);
    if (!safe_name(e.label)) {
      root.fail("controllers", "got '" + e.label +
                                   "', accepted: a preset file whose name is letters, digits, "
                                   "'_', '-', '.'");
    }
    if (std::find(labels.begin(), labels.end(), e.label) != labels.end()) {
      root.fail("controllers", "'" + e.label + "' listed twice");
    }
    labels.push_back(e.label);
    plan.controllers.push_back(e);
  }
  if (plan.controllers.empty())
    root.fail("controllers", "got an empty list, accepted: >= 1 preset");
}

/// Cell `i` of the file: one cell, or one per value of its `values`.
void parse_cell(const config::YamlNode& n, std::size_t i, const fs::path& dir,
                const std::vector<std::string>& labels, std::set<std::string>& names,
                StudyPlan& plan) {
  n.expect_only({"name", "group", "scenario", "change", "value", "values", "controllers"});
  Cell base;
  base.scenario_file = fs::weakly_canonical(dir / n.string("scenario")).string();
  if (!fs::is_regular_file(base.scenario_file)) {
    n.fail("scenario", "got '" + base.scenario_file + "', accepted: an existing scenario file");
  }
  base.flown_by.assign(plan.controllers.size(), true);
  if (n.has("controllers")) {
    base.flown_by.assign(plan.controllers.size(), false);
    for (const config::YamlNode& c : n.child("controllers").elements()) {
      const std::string label = c.as_string();
      const auto it = std::find(labels.begin(), labels.end(), label);
      if (it == labels.end()) {
        n.fail("controllers", "got '" + label + "', accepted: a label of the study's controllers");
      }
      base.flown_by[static_cast<std::size_t>(it - labels.begin())] = true;
    }
    if (std::none_of(base.flown_by.begin(), base.flown_by.end(), [](bool b) { return b; })) {
      n.fail("controllers", "got an empty list, accepted: >= 1 label (or no key: all)");
    }
  }
  std::vector<double> values{0.0};
  const ChangeRange* range = nullptr;
  if (!n.has("change") && (n.has("values") || n.has("value"))) {
    n.fail(n.has("values") ? "values" : "value",
           "given without 'change', which says what they set");
  }
  if (n.has("change")) {
    const Change change = n.choice("change", kChangeNames);
    std::string settable;
    for (const ChangeRange& r : kChanges) {
      if (r.change == change) range = &r;
      settable += std::string(settable.empty() ? "" : ", ") + to_string(r.change);
    }
    if (range == nullptr) n.fail("change", "got 'none', accepted: " + settable);
    base.change = range->change;
    values.clear();
    if (n.has("values")) {
      for (const config::YamlNode& v : n.child("values").elements())
        values.push_back(v.as_number());
      if (values.empty()) n.fail("values", "got an empty list, accepted: >= 1 value");
    } else {
      values.push_back(n.number("value"));
    }
    for (double v : values) {
      if (!(v >= range->lo && v <= range->hi)) {
        n.fail(n.has("values") ? "values" : "value",
               "got " + value_name(v) + ", accepted: " + value_name(range->lo) + " to " +
                   value_name(range->hi) + " for " + to_string(range->change));
      }
    }
  }
  base.group = n.string_or("group", n.has("name") ? n.string("name") : "cell" + std::to_string(i));
  for (double v : values) {
    Cell c = base;
    c.value = v;
    c.name = n.has("values") ? base.group + "_" + value_name(v) : n.string_or("name", base.group);
    if (!safe_name(c.name)) {
      n.fail(n.has("name") ? "name" : "group",
             "got '" + c.name +
                 "', accepted: letters, digits, '_', '-', '.' (it names files "
                 "and CSV fields)");
    }
    if (!names.insert(c.name).second) n.fail("name", "'" + c.name + "' names two cells");
    plan.cells.push_back(c);
  }
}

/// The targets the report judges: cells and controllers the plan has.
void parse_targets(const config::YamlNode& root, const std::vector<std::string>& labels,
                   const std::set<std::string>& names, StudyPlan& plan) {
  const config::YamlNode t = root.child("targets");
  t.expect_only({"tracking_cell", "disturbance_cell", "robustness_group", "adrc", "pid",
                 "min_iae_ratio", "oracle_cell"});
  auto cell_name = [&](const char* key) {
    const std::string v = t.string(key);
    if (names.count(v) == 0) t.fail(key, "got '" + v + "', accepted: the name of a cell");
    return v;
  };
  auto label = [&](const char* key) {
    const std::string v = t.string(key);
    if (std::find(labels.begin(), labels.end(), v) == labels.end()) {
      t.fail(key, "got '" + v + "', accepted: a label of the study's controllers");
    }
    return v;
  };
  plan.targets.tracking_cell = cell_name("tracking_cell");
  plan.targets.disturbance_cell = cell_name("disturbance_cell");
  plan.targets.robustness_group = t.string("robustness_group");
  const bool group_known = std::any_of(plan.cells.begin(), plan.cells.end(), [&](const Cell& c) {
    return c.group == plan.targets.robustness_group;
  });
  if (!group_known) {
    t.fail("robustness_group",
           "got '" + plan.targets.robustness_group + "', accepted: the group of a cell");
  }
  plan.targets.adrc = label("adrc");
  plan.targets.pid = label("pid");
  plan.targets.min_iae_ratio = t.number_in_or("min_iae_ratio", 1.0, 100.0, 2.0);
  if (t.has("oracle_cell")) {
    plan.targets.oracle_cell = cell_name("oracle_cell");
    const auto cell = std::find_if(plan.cells.begin(), plan.cells.end(), [&](const Cell& c) {
      return c.name == plan.targets.oracle_cell;
    });
    if (cell->change != Change::kOracleFeedforward) {
      t.fail("oracle_cell", "got '" + plan.targets.oracle_cell +
                                "', accepted: the name of a cell with change: oracle_feedforward");
    }
  }
  // A verdict needs both controllers in every cell it is judged on: 0 runs of 0 is no result.
  for (const char* key : {"adrc", "pid"}) {
    const std::string& who = std::string(key) == "adrc" ? plan.targets.adrc : plan.targets.pid;
    const std::size_t c =
        static_cast<std::size_t>(std::find(labels.begin(), labels.end(), who) - labels.begin());
    for (const Cell& cell : plan.cells) {
      const bool judged =
          cell.name == plan.targets.tracking_cell || cell.name == plan.targets.disturbance_cell ||
          cell.name == plan.targets.oracle_cell || cell.group == plan.targets.robustness_group;
      if (judged && !cell.flown_by[c]) {
        t.fail(key, "'" + who + "' does not fly cell '" + cell.name +
                        "', accepted: a controller that flies the targets' cells");
      }
    }
  }
}

}  // namespace

StudyPlan load_plan(const std::string& file) {
  const config::YamlNode root = config::YamlNode::load_file(file);
  root.expect_only({"name", "description", "seed", "runs_per_cell", "controllers", "cells",
                    "targets", "discussion"});
  StudyPlan plan;
  plan.source_file = fs::weakly_canonical(file).string();
  const fs::path dir = fs::path(plan.source_file).parent_path();
  plan.name = root.string("name");
  plan.description = root.string_or("description", "");
  plan.seed = static_cast<std::uint64_t>(root.integer_in_or("seed", 0, 1LL << 53, 1));
  plan.runs_per_cell =
      static_cast<int>(root.integer_in_or("runs_per_cell", 1, kMaxRunsPerCell, 50));

  std::vector<std::string> labels;
  parse_controllers(root, dir, plan, labels);
  std::set<std::string> names;
  const std::vector<config::YamlNode> cells = root.child("cells").elements();
  for (std::size_t i = 0; i < cells.size(); ++i) parse_cell(cells[i], i, dir, labels, names, plan);
  if (plan.cells.empty()) root.fail("cells", "got an empty list, accepted: >= 1 cell");
  if (root.has("targets")) parse_targets(root, labels, names, plan);
  if (root.has("discussion")) {
    plan.discussion_file = fs::weakly_canonical(dir / root.string("discussion")).string();
    if (!fs::is_regular_file(plan.discussion_file)) {
      root.fail("discussion", "got '" + plan.discussion_file + "', accepted: an existing file");
    }
  }
  return plan;
}

}  // namespace heli::study
