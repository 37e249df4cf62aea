#include "heli/study/study_report.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "heli/report/report.hpp"

namespace heli::study {
namespace {

namespace fs = std::filesystem;

// Figures get every 5th recorded sample (200 Hz at the usual 1 kHz): plenty for a plot, a
// fifth of the disk.
constexpr std::size_t kSeriesStride = 5;

std::ofstream open_or_throw(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f.precision(17);
  return f;
}

void close_or_throw(std::ofstream& f, const std::string& path) {
  f.close();
  if (!f) throw std::runtime_error(path + ": write error");
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::size_t cell_index(const StudyPlan& plan, const std::string& name) {
  for (std::size_t k = 0; k < plan.cells.size(); ++k) {
    if (plan.cells[k].name == name) return k;
  }
  return plan.cells.size();
}

std::size_t controller_index(const StudyPlan& plan, const std::string& label) {
  for (std::size_t c = 0; c < plan.controllers.size(); ++c) {
    if (plan.controllers[c].label == label) return c;
  }
  return plan.controllers.size();
}

bool metric_present(const StudyStats& stats, std::size_t cell, int metric) {
  for (const auto& per_cell : stats) {
    const PairStats& p = per_cell[cell];
    if (!p.flown) continue;
    for (const auto& ch : p.metric) {
      if (ch[static_cast<std::size_t>(metric)].n > 0) return true;
    }
  }
  return false;
}

std::string header_of(int m) {
  return std::string(kMetricNames[static_cast<std::size_t>(m)]) + " [" +
         kMetricUnits[static_cast<std::size_t>(m)] + "]";
}

// The per-cell table: one row per controller and channel, the metrics that exist in the cell.
void cell_table(std::ostream& md, const StudyPlan& plan, const StudyStats& stats, std::size_t k) {
  std::vector<int> cols;
  for (int m = 0; m < kMetricCount; ++m) {
    if (metric_present(stats, k, m)) cols.push_back(m);
  }
  md << "| controller | channel | completed | stable |";
  for (int m : cols) md << ' ' << header_of(m) << " |";
  md << "\n|---|---|---|---|";
  for (std::size_t i = 0; i < cols.size(); ++i) md << "---|";
  md << '\n';
  for (std::size_t c = 0; c < plan.controllers.size(); ++c) {
    const PairStats& p = stats[c][k];
    if (!p.flown) continue;
    for (std::size_t ch = 0; ch < scenario::kChannelCount; ++ch) {
      md << "| " << plan.controllers[c].label << " | " << scenario::kChannelNames[ch] << " | "
         << p.completed << "/" << p.runs << " | " << p.stable << "/" << p.runs << " |";
      for (int m : cols)
        md << ' ' << format_stats(p.metric[ch][static_cast<std::size_t>(m)]) << " |";
      md << '\n';
    }
  }
  md << '\n';
}

// The headline metric of a sweep group: disturbance IAE where the cells have torque steps,
// else the first step's overshoot.
int headline_metric(const StudyStats& stats, std::size_t first_cell) {
  return metric_present(stats, first_cell, kDistIaeDegS) ? kDistIaeDegS : kOvershootPct;
}

void sweep_table(std::ostream& md, const StudyPlan& plan, const StudyStats& stats,
                 const std::vector<std::size_t>& cells, int metric) {
  md << "| controller | channel |";
  for (std::size_t k : cells) md << ' ' << fmt("%g", plan.cells[k].value) << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < cells.size(); ++i) md << "---|";
  md << '\n';
  for (std::size_t c = 0; c < plan.controllers.size(); ++c) {
    if (!stats[c][cells.front()].flown) continue;
    for (std::size_t ch = 0; ch < scenario::kChannelCount; ++ch) {
      md << "| " << plan.controllers[c].label << " | " << scenario::kChannelNames[ch] << " |";
      for (std::size_t k : cells) {
        md << ' ' << format_stats(stats[c][k].metric[ch][static_cast<std::size_t>(metric)]) << " |";
      }
      md << '\n';
    }
    md << "| " << plan.controllers[c].label << " | stable runs |";
    for (std::size_t k : cells) md << ' ' << stats[c][k].stable << "/" << stats[c][k].runs << " |";
    md << '\n';
  }
  md << '\n';
}

void targets_section(std::ostream& md, const StudyPlan& plan, const StudyStats& stats) {
  const Targets& t = plan.targets;
  if (t.adrc.empty()) return;
  const std::size_t a = controller_index(plan, t.adrc);
  const std::size_t p = controller_index(plan, t.pid);
  md << "## Targets\n\n";

  const std::size_t kt = cell_index(plan, t.tracking_cell);
  md << "### Equal bandwidth: first-step rise time in `" << t.tracking_cell << "`\n\n"
     << "Equal closed-loop bandwidth is judged by the 10-90 % rise time of the first step on "
        "each axis; a baseline tuned to `"
     << t.adrc
     << "`'s rise time should match it here, and where it does not the comparison on that axis "
        "is not at equal bandwidth.\n\n"
     << "| controller | roll [s] | pitch [s] | yaw [s] |\n|---|---|---|---|\n";
  for (std::size_t c = 0; c < plan.controllers.size(); ++c) {
    if (!stats[c][kt].flown) continue;
    md << "| " << plan.controllers[c].label << " |";
    for (std::size_t ch = 0; ch < 3; ++ch) {
      md << ' ' << format_stats(stats[c][kt].metric[ch][kRiseTimeS]) << " |";
    }
    md << '\n';
  }
  md << '\n';

  const std::size_t kd = cell_index(plan, t.disturbance_cell);
  const bool oracle = !t.oracle_cell.empty();
  const std::size_t ko = oracle ? cell_index(plan, t.oracle_cell) : kd;
  md << "### Body-torque step: integrated absolute error, `" << t.pid << "` / `" << t.adrc
     << "` (target: >= " << fmt("%g", t.min_iae_ratio) << ")\n\n";
  if (oracle) {
    md << "The oracle column is `" << t.adrc << "` in cell `" << t.oracle_cell
       << "`: the same torque steps with the inputs that cancel the torque added to the command "
          "from its onset, through the same servo, rotor and actuator limits. No controller that "
          "learns of the torque from its sensors can start cancelling it earlier, so this is the "
          "anchor for what the actuator path allows.\n\n";
  }
  md << "| channel | " << t.pid << " IAE [deg·s] | " << t.adrc << " IAE [deg·s] | ratio | target |"
     << (oracle ? " oracle IAE [deg·s] | " + t.adrc + " / oracle |" : std::string()) << "\n"
     << "|---|---|---|---|---|" << (oracle ? "---|---|" : "") << "\n";
  for (std::size_t ch = 0; ch < 3; ++ch) {
    const Stats& sp = stats[p][kd].metric[ch][kDistIaeDegS];
    const Stats& sa = stats[a][kd].metric[ch][kDistIaeDegS];
    const double ratio = sp.mean / sa.mean;
    md << "| " << scenario::kChannelNames[ch] << " | " << format_stats(sp) << " | "
       << format_stats(sa) << " | " << fmt("%.3g", ratio) << " | "
       << (std::isfinite(ratio) && ratio >= t.min_iae_ratio ? "met" : "**not met**") << " |";
    if (oracle) {
      const Stats& so = stats[a][ko].metric[ch][kDistIaeDegS];
      md << ' ' << format_stats(so) << " | " << fmt("%.3g", sa.mean / so.mean) << " |";
    }
    md << '\n';
  }
  md << '\n';

  md << "### Stability over `" << t.robustness_group << "`\n\n"
     << "Stable: the run completed, and the mean |error| over the last 0.5 s of the first "
        "step's window (on each channel with a step) and over the run's last "
     << fmt("%g", kFinalWindowS) << " s (every channel) is below " << fmt("%g", kStableResidualDeg)
     << " deg: the loop came to rest near its reference. A bounded but larger error (a limit "
        "cycle, a loop held at its travel limits) counts as not stable.\n\n| value | "
     << t.adrc << " stable | " << t.pid << " stable | verdict |\n|---|---|---|---|\n";
  for (std::size_t k = 0; k < plan.cells.size(); ++k) {
    if (plan.cells[k].group != t.robustness_group) continue;
    const PairStats& sa = stats[a][k];
    const PairStats& sp = stats[p][k];
    const bool pid_stable = sp.stable == sp.runs;
    const bool adrc_stable = sa.stable == sa.runs;
    const char* verdict = sa.runs == 0 || sp.runs == 0 ? "no runs: not judged"
                          : !pid_stable                ? "PID not stable here: not judged"
                          : adrc_stable                ? "met"
                                                       : "**not met**";
    md << "| " << fmt("%g", plan.cells[k].value) << " | " << sa.stable << "/" << sa.runs << " | "
       << sp.stable << "/" << sp.runs << " | " << verdict << " |\n";
  }
  md << '\n';
}

}  // namespace

std::string format_stats(const Stats& s) {
  if (s.n == 0) return "—";
  std::string out = fmt("%.3g", s.mean);
  if (s.n > 1) out += " ± " + fmt("%.2g", s.std);
  return out;
}

StudyStats aggregate(const StudyPlan& plan, const std::vector<RunRecord>& records) {
  StudyStats out(plan.controllers.size(), std::vector<PairStats>(plan.cells.size()));
  // values[c][k][channel][metric] -> the runs' values
  std::vector<std::vector<std::array<std::array<std::vector<double>, kMetricCount>, 3>>> values(
      plan.controllers.size(),
      std::vector<std::array<std::array<std::vector<double>, kMetricCount>, 3>>(plan.cells.size()));
  for (const RunRecord& r : records) {
    PairStats& p = out[r.spec.controller][r.spec.cell];
    p.flown = true;
    ++p.runs;
    if (!r.completed) continue;
    ++p.completed;
    bool stable = true;
    for (std::size_t ch = 0; ch < 3; ++ch) {
      const ChannelMetrics& m = r.channels[ch];
      const bool has_step = std::isfinite(m[kOvershootPct]);
      if (has_step && !(m[kSteadyErrorDeg] <= kStableResidualDeg)) stable = false;
      if (!(m[kFinalErrorDeg] <= kStableResidualDeg)) stable = false;
      for (std::size_t i = 0; i < kMetricCount; ++i) {
        values[r.spec.controller][r.spec.cell][ch][i].push_back(m[i]);
      }
    }
    if (stable) ++p.stable;
  }
  for (std::size_t c = 0; c < out.size(); ++c) {
    for (std::size_t k = 0; k < out[c].size(); ++k) {
      for (std::size_t ch = 0; ch < 3; ++ch) {
        for (std::size_t i = 0; i < kMetricCount; ++i) {
          out[c][k].metric[ch][i] = stats_of(values[c][k][ch][i]);
          // Diverged runs have no values: count them as missing too.
          out[c][k].metric[ch][i].n_nan += out[c][k].runs - out[c][k].completed;
        }
      }
    }
  }
  return out;
}

std::string runs_csv_header() {
  std::string h = "controller,cell,group,change,value,run,seed,completed,divergence_reason";
  for (const char* ch : scenario::kChannelNames) {
    for (const char* m : kMetricNames) h += std::string(",") + ch + "." + m;
  }
  return h + "\n";
}

std::string runs_csv_line(const StudyPlan& plan, const RunRecord& r) {
  std::ostringstream f;
  f.precision(17);
  const Cell& cell = plan.cells[r.spec.cell];
  std::string reason;
  for (char c : r.divergence_reason) reason += c == '"' ? std::string("\"\"") : std::string(1, c);
  f << plan.controllers[r.spec.controller].label << ',' << cell.name << ',' << cell.group << ','
    << to_string(cell.change) << ',' << cell.value << ',' << r.spec.run << ',' << r.spec.seed << ','
    << (r.completed ? 1 : 0) << ",\"" << reason << '"';
  for (const auto& ch : r.channels) {
    for (double v : ch) {
      f << ',';
      if (std::isfinite(v)) f << v;  // empty field: the metric does not exist for this run
    }
  }
  f << '\n';
  return f.str();
}

void write_runs_csv(const std::string& path, const StudyPlan& plan,
                    const std::vector<RunRecord>& records) {
  std::ofstream f = open_or_throw(path);
  f << runs_csv_header();
  for (const RunRecord& r : records) f << runs_csv_line(plan, r);
  close_or_throw(f, path);
}

namespace {

/// The fields of one CSV line: commas split, a double-quoted field may hold commas and "".
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

namespace {

/// The whole field as a number, else std::runtime_error naming the column, the value and what
/// is accepted. `empty_is_nan`: an empty field (a metric that does not exist) reads NaN.
double field_number(const std::string& field, const std::string& column, bool empty_is_nan) {
  if (field.empty() && empty_is_nan) return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (field.empty() || end != field.c_str() + field.size() || std::isnan(v)) {
    throw std::runtime_error(column + ": got '" + field + "', accepted: a number" +
                             (empty_is_nan ? " or nothing" : ""));
  }
  return v;
}

/// A whole non-negative integer field, else std::runtime_error as field_number().
std::uint64_t field_count(const std::string& field, const std::string& column) {
  const bool digits = !field.empty() && field.find_first_not_of("0123456789") == std::string::npos;
  if (!digits) throw std::runtime_error(column + ": got '" + field + "', accepted: 0, 1, 2, ...");
  return std::stoull(field);
}

}  // namespace

std::vector<std::optional<RunRecord>> read_runs_csv(const std::string& path, const StudyPlan& plan,
                                                    const std::vector<RunSpec>& specs) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(path + ": cannot be read (--resume needs the runs.csv of the " +
                             "stopped study in --out)");
  }
  std::string line;
  const std::string header = runs_csv_header();
  if (!std::getline(in, line) || line + "\n" != header) {
    throw std::runtime_error(path + ": line 1: not the header runs.csv has (its columns differ: " +
                             "written by another heli-study version?)");
  }
  std::map<std::tuple<std::string, std::string, std::uint64_t, std::uint64_t>, std::size_t> index;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const RunSpec& s = specs[i];
    index[{plan.controllers[s.controller].label, plan.cells[s.cell].name,
           static_cast<std::uint64_t>(s.run), s.seed}] = i;
  }
  constexpr std::size_t kFixed = 9;  // controller .. divergence_reason
  const std::size_t columns = kFixed + scenario::kChannelCount * kMetricCount;
  const std::vector<std::string> names = csv_fields(header.substr(0, header.size() - 1));
  std::vector<std::optional<RunRecord>> out(specs.size());
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    try {
      const std::vector<std::string> f = csv_fields(line);
      if (f.size() != columns) {
        throw std::runtime_error(std::to_string(f.size()) + " fields, expected " +
                                 std::to_string(columns));
      }
      const std::uint64_t run = field_count(f[5], "run");
      const std::uint64_t seed = field_count(f[6], "seed");
      const auto it = index.find({f[0], f[1], run, seed});
      if (it == index.end()) {
        throw std::runtime_error("controller '" + f[0] + "', cell '" + f[1] + "', run " + f[5] +
                                 ", seed " + f[6] + " is no run of this study");
      }
      if (out[it->second]) throw std::runtime_error("the same run a second time");
      RunRecord r;
      r.spec = specs[it->second];
      // The cell as this study file defines it (group, change, value, as runs_csv_line writes
      // them): a changed file must not keep old figures.
      std::string mine = runs_csv_line(plan, r);
      mine.pop_back();
      const std::vector<std::string> want = csv_fields(mine);
      for (std::size_t k = 2; k <= 4; ++k) {
        if (f[k] != want[k]) {
          throw std::runtime_error(names[k] + ": got '" + f[k] + "', this study's cell '" +
                                   plan.cells[r.spec.cell].name + "' has '" + want[k] +
                                   "' (the study file changed: start the study afresh)");
        }
      }
      if (f[7] != "0" && f[7] != "1") {
        throw std::runtime_error("completed: got '" + f[7] + "', accepted: 0, 1");
      }
      r.completed = f[7] == "1";
      r.divergence_reason = f[8];
      std::size_t k = kFixed;
      for (auto& ch : r.channels) {
        for (double& v : ch) {
          v = field_number(f[k], names[k], true);
          ++k;
        }
      }
      out[it->second] = std::move(r);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(path + ": line " + std::to_string(n) + ": " + e.what());
    }
  }
  return out;
}

void write_stats_json(const std::string& path, const StudyPlan& plan, const StudyStats& stats,
                      const StudyInfo& info) {
  nlohmann::json j;
  j["study"] = plan.name;
  j["source_file"] = plan.source_file;
  j["command"] = info.command;
  j["jobs"] = info.jobs;
  j["wall_time_s"] = info.wall_time_s;
  j["runs"] = info.total_runs;
  j["metrics"] = kMetricNames;
  j["targets"] = {{"tracking_cell", plan.targets.tracking_cell},
                  {"disturbance_cell", plan.targets.disturbance_cell},
                  {"robustness_group", plan.targets.robustness_group},
                  {"adrc", plan.targets.adrc},
                  {"pid", plan.targets.pid}};
  for (const auto& c : plan.controllers) j["controllers"].push_back(c.label);
  for (std::size_t k = 0; k < plan.cells.size(); ++k) {
    const Cell& cell = plan.cells[k];
    nlohmann::json jc;
    jc["name"] = cell.name;
    jc["group"] = cell.group;
    jc["change"] = to_string(cell.change);
    jc["value"] = cell.value;
    jc["scenario_file"] = cell.scenario_file;
    for (std::size_t c = 0; c < plan.controllers.size(); ++c) {
      const PairStats& p = stats[c][k];
      if (!p.flown) continue;
      nlohmann::json jp;
      jp["runs"] = p.runs;
      jp["completed"] = p.completed;
      jp["stable"] = p.stable;
      for (std::size_t ch = 0; ch < 3; ++ch) {
        for (std::size_t m = 0; m < kMetricCount; ++m) {
          const Stats& s = p.metric[ch][m];
          auto num = [](double v) {
            return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
          };
          jp[scenario::kChannelNames[ch]][kMetricNames[m]] = {
              {"n", s.n},          {"n_nan", s.n_nan},  {"mean", num(s.mean)},
              {"std", num(s.std)}, {"min", num(s.min)}, {"max", num(s.max)}};
        }
      }
      jc["controllers"][plan.controllers[c].label] = jp;
    }
    j["cells"].push_back(jc);
  }
  std::ofstream f = open_or_throw(path);
  f << j.dump(1) << '\n';
  close_or_throw(f, path);
}

void write_series(const std::string& dir, const StudyPlan& plan,
                  const std::vector<std::vector<std::vector<sim::Row>>>& examples) {
  for (std::size_t c = 0; c < examples.size(); ++c) {
    for (std::size_t k = 0; k < examples[c].size(); ++k) {
      const auto& rows = examples[c][k];
      if (rows.empty()) continue;
      const fs::path folder = fs::path(dir) / plan.cells[k].name;
      fs::create_directories(folder);
      const std::string path = (folder / (plan.controllers[c].label + ".csv")).string();
      std::ofstream f = open_or_throw(path);
      f.precision(9);
      f << "t_s";
      for (const char* q : {"ref", "angle", "measured", "angle_est", "rate_est", "disturbance_est",
                            "euler_rate", "u"}) {
        for (const char* ch : scenario::kChannelNames) f << ',' << q << '_' << ch;
      }
      f << ",cmd_lon_cyclic_rad,cmd_lat_cyclic_rad,cmd_pedal_rad,dist_x_nm,dist_y_nm,dist_z_nm\n";
      for (std::size_t i = 0; i < rows.size(); i += kSeriesStride) {
        const sim::Row& r = rows[i];
        f << r.t_s;
        for (const sim::Vec3a* v : {&r.reference, &r.angle, &r.measured, &r.angle_est, &r.rate_est,
                                    &r.disturbance_est, &r.euler_rate, &r.u}) {
          for (double x : *v) f << ',' << x;
        }
        f << ',' << r.command[1] << ',' << r.command[2] << ',' << r.command[3];
        for (double x : r.disturbance_torque) f << ',' << x;
        f << '\n';
      }
      close_or_throw(f, path);
    }
  }
}

std::vector<std::string> figure_files(const StudyPlan& plan) {
  std::vector<std::string> out;
  if (!plan.targets.tracking_cell.empty()) {
    out.push_back("figures/step_responses.png");
    out.push_back("figures/eso_estimates.png");
  }
  if (!plan.targets.disturbance_cell.empty()) out.push_back("figures/disturbance_rejection.png");
  std::vector<std::string> groups;
  for (const Cell& c : plan.cells) {
    if (c.change == Change::kNone || c.change == Change::kRandomMismatch) continue;
    if (std::find(groups.begin(), groups.end(), c.group) == groups.end()) groups.push_back(c.group);
  }
  for (const auto& g : groups) out.push_back("figures/robustness_" + g + ".png");
  return out;
}

void write_report(const std::string& path, const StudyPlan& plan, const StudyStats& stats,
                  const StudyInfo& info, const std::vector<std::string>& figures) {
  std::ostringstream md;
  md << "# Control study: " << plan.name << "\n\n";
  if (!plan.description.empty()) md << plan.description << "\n\n";
  md << "Regenerate with:\n\n```sh\n"
     << info.command << "\n```\n\n"
     << info.total_runs << " closed-loop runs (" << plan.cells.size() << " cells, "
     << plan.controllers.size()
     << " controllers, each cell flown by the controllers it lists, up to " << plan.runs_per_cell
     << " seeds per cell) on " << info.jobs << " threads in " << fmt("%.0f", info.wall_time_s)
     << " s. Each entry is the mean ± standard deviation (n - 1) over the cell's completed runs "
        "(a diverged run has no figures; `completed` says how many ran to the end), computed from "
        "`runs.csv` (one row per run, in the `--out` folder); `—` means the metric "
        "does not exist there "
        "(no step, no disturbance, never settled, or every run diverged). A cell with nothing "
        "random in it (no sensor noise, no turbulence, no parameter draw) is run once. All "
        "controllers meet the same seeds, sensors, actuator limits and controller rate (each "
        "scenario's). Angles in "
        "degrees, times in seconds; effort is the RMS of the axis's own actuator (roll: lateral "
        "cyclic, pitch: longitudinal cyclic, yaw: pedal) about the nominal trim.\n\n";

  md << "## Controllers\n\n";
  for (const auto& c : plan.controllers) {
    md << "### " << c.label << "\n\n`" << fs::path(c.preset_file).filename().string()
       << "`:\n\n```text\n"
       << c.how_tuned << "```\n\n";
  }
  targets_section(md, plan, stats);

  if (!figures.empty()) {
    md << "## Figures\n\n";
    for (const auto& f : figures) md << "![" << fs::path(f).stem().string() << "](" << f << ")\n\n";
  }

  md << "## Sweeps\n\n";
  std::vector<std::string> done;
  for (std::size_t k = 0; k < plan.cells.size(); ++k) {
    const Cell& cell = plan.cells[k];
    if (cell.change == Change::kNone || cell.change == Change::kRandomMismatch) continue;
    if (std::find(done.begin(), done.end(), cell.group) != done.end()) continue;
    done.push_back(cell.group);
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < plan.cells.size(); ++i) {
      if (plan.cells[i].group == cell.group) members.push_back(i);
    }
    for (int metric : {headline_metric(stats, k), static_cast<int>(kOvershootPct)}) {
      if (!metric_present(stats, k, metric)) continue;
      md << "### " << cell.group << " (" << to_string(cell.change) << "): " << header_of(metric)
         << "\n\n";
      sweep_table(md, plan, stats, members, metric);
      if (metric == kOvershootPct) break;
    }
  }

  md << "## All cells\n\n";
  for (std::size_t k = 0; k < plan.cells.size(); ++k) {
    const Cell& cell = plan.cells[k];
    md << "### " << cell.name << "\n\n`" << fs::path(cell.scenario_file).filename().string() << "`";
    if (cell.change != Change::kNone) {
      md << ", " << to_string(cell.change) << " = " << fmt("%g", cell.value);
    }
    md << ", " << cell.runs << (cell.runs == 1 ? " run" : " runs") << "\n\n";
    cell_table(md, plan, stats, k);
  }

  if (!plan.discussion_file.empty()) {
    std::ifstream in(plan.discussion_file);
    std::stringstream text;
    text << in.rdbuf();
    md << text.str();
  }
  std::ofstream f = open_or_throw(path);
  f << md.str();
  close_or_throw(f, path);
}

int write_figures(const std::string& out_dir, std::string& error) {
  return report::run_python_script("HELI_STUDY_PLOT_SCRIPT", HELI_STUDY_PLOT_SCRIPT, {out_dir},
                                   error);
}

}  // namespace heli::study
