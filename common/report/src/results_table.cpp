#include "heli/report/results_table.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "heli/scenario/scenario.hpp"

namespace heli::report {
namespace {

using nlohmann::json;

/// When a row is in the table.
enum class Shown {
  kAlways,           ///< what the paper's section 4 and the tuning targets judge
  kWithCriterion,    ///< when a criterion names the metric
  kWithDisturbance,  ///< also whenever a channel has a disturbance: what a torque did
};

struct RowSpec {
  const char* metric;
  const char* label;
  Shown shown;
  /// summary.json's per-disturbance field the row shows the worst of, when no criterion does.
  const char* disturbance_field;
};
/// The rows, in the order they appear.
constexpr std::array<RowSpec, 11> kRows = {{
    {"overshoot_pct", "overshoot [%]", Shown::kAlways, nullptr},
    {"settling_time_s", "settling, 2 % [s]", Shown::kAlways, nullptr},
    {"steady_state_error_deg", "steady-state error [deg]", Shown::kAlways, nullptr},
    {"eso_rms_error_deg", "ESO rms error [deg]", Shown::kAlways, nullptr},
    {"rise_time_s", "rise 10-90 % [s]", Shown::kWithCriterion, nullptr},
    {"coupling_pct", "coupling [%]", Shown::kWithCriterion, nullptr},
    {"rms_error_deg", "rms error [deg]", Shown::kWithCriterion, nullptr},
    {"max_error_deg", "max error [deg]", Shown::kWithCriterion, nullptr},
    {"disturbance_peak_deg", "disturbance peak [deg]", Shown::kWithDisturbance,
     "peak_deviation_deg"},
    {"disturbance_recovery_s", "disturbance recovery [s]", Shown::kWithCriterion, nullptr},
    {"disturbance_iae_deg_s", "disturbance IAE [deg s]", Shown::kWithDisturbance, "iae_deg_s"},
}};

/// The row of a metric, or nullptr (a metric this table does not know: shown by its name).
const RowSpec* row_of(const std::string& metric) {
  for (const RowSpec& r : kRows) {
    if (metric == r.metric) return &r;
  }
  return nullptr;
}

constexpr std::size_t kLabelWidth = 26;
constexpr std::size_t kCellWidth = 21;
/// Missed criteria listed one per line; more are counted (summary.json has them all).
constexpr std::size_t kMaxListedFailures = 6;

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string label_of(const std::string& metric) {
  const RowSpec* r = row_of(metric);
  return r != nullptr ? r->label : metric;
}

std::string number(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// A limit as the scenario wrote it: 5, 0.2, 1.5 (no trailing zeros).
std::string limit(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// `s` padded to `width`, and always at least one space after it: cells never run together.
std::string pad(std::string s, std::size_t width) {
  s.append(s.size() < width ? width - s.size() : 1, ' ');
  return s;
}

std::string trimmed(std::string s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

const json* member(const json& j, const char* key) {
  if (!j.is_object()) return nullptr;
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

std::string text(const json& j, const char* key, const std::string& fallback = "-") {
  const json* v = member(j, key);
  return v != nullptr && v->is_string() ? v->get<std::string>() : fallback;
}

bool has_number(const json& j, const char* key) {
  const json* v = member(j, key);
  return v != nullptr && v->is_number();
}

double num(const json& j, const char* key) {
  return has_number(j, key) ? member(j, key)->get<double>() : 0.0;
}

bool flag(const json& j, const char* key) {
  const json* v = member(j, key);
  return v != nullptr && v->is_boolean() && v->get<bool>();
}

/// A counter as a whole number; "-" when missing.
std::string count(const json& j, const char* key) {
  return has_number(j, key) ? number(num(j, key), 0) : std::string("-");
}

const json& criteria_of(const json& summary) {
  static const json kNone = json::array();
  const json* c = member(summary, "criteria");
  return c != nullptr && c->is_array() ? *c : kNone;
}

/// A criterion's value summary.json has none for (NaN or infinite): "never" when an event had
/// it (a step that never settled, a disturbance never recovered from), "-" when there was none.
std::string missing_value(const json& criterion) {
  return has_number(criterion, "event_t_s") ? "never" : "-";
}

/// The criterion on (channel, metric), or nullptr.
const json* criterion_of(const json& criteria, const std::string& channel,
                         const std::string& metric) {
  if (!criteria.is_array()) return nullptr;
  for (const json& c : criteria) {
    if (text(c, "channel", "") == channel && text(c, "metric", "") == metric) return &c;
  }
  return nullptr;
}

std::string cell(const json& summary, const std::string& channel, const std::string& metric) {
  const int decimals = table_decimals(metric);
  const json* crit = criterion_of(criteria_of(summary), channel, metric);
  if (crit != nullptr) {
    const std::string value =
        has_number(*crit, "value") ? number(num(*crit, "value"), decimals) : missing_value(*crit);
    return value + " (<=" + limit(num(*crit, "max")) + ")" +
           (flag(*crit, "pass") ? " pass" : " FAIL");
  }
  const json* ch = member(summary, channel.c_str());
  if (ch == nullptr) return "-";
  const RowSpec* row = row_of(metric);
  if (const char* field = row != nullptr ? row->disturbance_field : nullptr) {
    // The worst of the channel's disturbances, as channel_metric() takes it for a criterion.
    const json* list = member(*ch, "disturbances");
    bool any = false;
    double worst = 0.0;
    if (list != nullptr && list->is_array()) {
      for (const json& d : *list) {
        if (!has_number(d, field)) continue;
        const double v = num(d, field);
        worst = any ? std::max(worst, v) : v;
        any = true;
      }
    }
    return any ? number(worst, decimals) : std::string("-");
  }
  if (has_number(*ch, metric.c_str())) return number(num(*ch, metric.c_str()), decimals);
  return "-";
}

bool any_disturbance(const json& summary) {
  for (const char* channel : scenario::kChannelNames) {
    const json* ch = member(summary, channel);
    const json* list = ch != nullptr ? member(*ch, "disturbances") : nullptr;
    if (list != nullptr && list->is_array() && !list->empty()) return true;
  }
  return false;
}

/// The metrics shown: kRows' rows that apply, then any other metric a criterion names, in
/// the order the criteria give them.
std::vector<std::string> rows_of(const json& summary) {
  std::vector<std::string> named;
  for (const json& c : criteria_of(summary)) {
    const std::string m = text(c, "metric", "");
    if (!m.empty() && std::find(named.begin(), named.end(), m) == named.end()) {
      named.push_back(m);
    }
  }
  const bool disturbed = any_disturbance(summary);
  std::vector<std::string> rows;
  for (const RowSpec& r : kRows) {
    const bool is_named = std::find(named.begin(), named.end(), r.metric) != named.end();
    if (r.shown == Shown::kAlways || is_named ||
        (r.shown == Shown::kWithDisturbance && disturbed)) {
      rows.emplace_back(r.metric);
    }
  }
  for (const std::string& m : named) {
    if (row_of(m) == nullptr) rows.push_back(m);
  }
  return rows;
}

std::string verdict_lines(const json& summary) {
  std::size_t total = 0;
  std::vector<std::string> missed;
  for (const json& c : criteria_of(summary)) {
    ++total;
    if (flag(c, "pass")) continue;
    const std::string metric = text(c, "metric", "?");
    std::string line = "  " + text(c, "channel", "?") + " " + metric;
    if (has_number(c, "value")) {
      line += " " + number(num(c, "value"), table_decimals(metric)) + " > " + limit(num(c, "max"));
    } else if (has_number(c, "event_t_s")) {
      line += " never reached, limit " + limit(num(c, "max"));
    } else {
      line += " not measured (no such event in the run), limit " + limit(num(c, "max"));
    }
    if (has_number(c, "event_t_s")) {
      line += " (" + text(c, "event", "event") + " at " + number(num(c, "event_t_s"), 3) + " s)";
    }
    missed.push_back(line);
  }
  std::string out = flag(summary, "pass") ? "verdict: PASS" : "verdict: FAIL";
  if (total == 0) {
    out += ", the scenario has no criteria (only the run's completion is judged)\n";
  } else if (missed.empty()) {
    out += ", all " + std::to_string(total) + " criteria met" +
           (flag(summary, "pass") ? "" : ", but the run did not complete") + "\n";
  } else {
    out += ", " + std::to_string(missed.size()) + " of " + std::to_string(total) +
           " criteria missed:\n";
  }
  for (std::size_t i = 0; i < missed.size() && i < kMaxListedFailures; ++i) {
    out += missed[i] + "\n";
  }
  if (missed.size() > kMaxListedFailures) {
    out += "  ... and " + std::to_string(missed.size() - kMaxListedFailures) +
           " more (summary.json, \"criteria\")\n";
  }
  return out;
}

std::string status_line(const json& summary) {
  const std::string status = text(summary, "status", "unknown");
  std::string out = "status:  " + status;
  if (status == "diverged") {
    const json* d = member(summary, "divergence");
    if (d != nullptr) {
      out += " at t = " + number(num(*d, "t_s"), 3) + " s: " + text(*d, "reason", "?");
    }
  } else if (status == "aborted") {
    out += ": " + text(summary, "abort_reason", "?");
  }
  out += "; " + number(num(summary, "sim_time_s"), 2) + " s simulated";
  if (has_number(summary, "real_time_factor")) {
    out += " (" + number(num(summary, "real_time_factor"), 1) + "x real time)";
  }
  out += "\n";
  return out;
}

/// Distributed runs: the clock, each service's deadline misses, the counters of bad input.
std::string loop_line(const json& summary) {
  std::string out = "inputs:  " + count(summary, "rejected_controller_inputs") +
                    " rejected controller inputs, " + count(summary, "sensor_dropouts") +
                    " sensor dropouts";
  const json* timing = member(summary, "timing");
  if (timing == nullptr) return out + "\n";
  out += "\nloop:    " + text(*timing, "clock", "?") + " clock";
  const json* services = member(*timing, "services");
  if (services != nullptr && services->is_object()) {
    std::string misses;
    for (const auto& [name, s] : services->items()) {
      if (!misses.empty()) misses += ", ";
      misses += name + " " + count(s, "deadline_missed");
    }
    out += "; deadline misses " + misses;
  }
  const json* security = member(summary, "security");
  if (security != nullptr) out += "; DDS-Security " + text(*security, "level", "?");
  return out + "\n";
}

std::string files_lines(const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> plots, logs;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(out_dir, ec)) {
    const std::string name = e.path().filename().string();
    if (ends_with(name, ".png")) plots.push_back(name);
    if (ends_with(name, ".log")) logs.push_back(name);
  }
  std::sort(plots.begin(), plots.end());
  std::sort(logs.begin(), logs.end());
  const auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& n : v) s += (s.empty() ? "" : " ") + n;
    return s.empty() ? std::string("(none)") : s;
  };
  std::string results = "summary.json, timeseries.csv";
  if (fs::is_regular_file(fs::path(out_dir) / "recording.mcap", ec)) {
    results += ", recording.mcap (Foxglove Studio, PlotJuggler)";
  }
  return "results: " + out_dir + "/ (" + results + ")\n" + "plots:   " + joined(plots) + "\n" +
         "logs:    " + joined(logs) + "\n";
}

}  // namespace

int table_decimals(const std::string& metric) {
  return ends_with(metric, "_pct") ? 2 : 3;
}

std::string results_table(const nlohmann::json& summary, const std::string& out_dir) {
  std::string out = "run '" + text(summary, "scenario", "?") + "', preset '" +
                    text(summary, "preset", "?") + "'\n";
  std::string header = pad("", kLabelWidth);
  for (const char* ch : scenario::kChannelNames) header += pad(ch, kCellWidth);
  out += trimmed(header) + "\n";
  for (const std::string& metric : rows_of(summary)) {
    std::string line = pad(label_of(metric), kLabelWidth);
    for (const char* ch : scenario::kChannelNames)
      line += pad(cell(summary, ch, metric), kCellWidth);
    out += trimmed(line) + "\n";
  }
  out += verdict_lines(summary);
  out += status_line(summary);
  out += loop_line(summary);
  out += files_lines(out_dir);
  return out;
}

std::string results_table_of(const std::string& out_dir) {
  const std::string path = (std::filesystem::path(out_dir) / "summary.json").string();
  std::ifstream in(path);
  if (!in) return "no results table: " + path + " does not exist\n";
  try {
    return results_table(json::parse(in), out_dir);
  } catch (const json::exception& e) {
    return "no results table: " + path + " is not valid JSON (" + e.what() + ")\n";
  }
}

}  // namespace heli::report
