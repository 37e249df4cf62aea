#pragma once
// The files of a study, all in one folder:
//   runs.csv          one row per run: its spec and every metric per channel (the raw data)
//   stats.json        per controller x cell x channel x metric: n, NaN count, mean, std, range
//   series/CELL/CONTROLLER.csv   run 0 of each pair, every 5th recorded sample (for figures)
//   report.md         tables (mean ± std over the runs), the targets judged, figures
//   figures/*.png     drawn by plot_study.py from stats.json and series/
// Every number in report.md is computed here from the records (the tests recompute them from
// runs.csv).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "heli/study/study.hpp"

namespace heli::study {

/// A run is "stable" when it completed and the mean |error| over the last 0.5 s of the first
/// reference step's window (kSteadyErrorDeg, on each channel with a step) and over the run's last
/// kFinalWindowS (kFinalErrorDeg, every channel) is below this [deg] (a tenth of the 10 deg
/// steps): the loop came to rest near its reference. Settling into +-2 % is
/// performance, not stability, and is reported as such.
constexpr double kStableResidualDeg = 1.0;

/// Aggregate of one (controller, cell) pair.
struct PairStats {
  bool flown{false};
  int runs{0};
  int completed{0};
  int stable{0};  ///< runs that were stable (kStableResidualDeg)
  std::array<std::array<Stats, kMetricCount>, scenario::kChannelCount> metric{};
};

/// [controller][cell]
using StudyStats = std::vector<std::vector<PairStats>>;

StudyStats aggregate(const StudyPlan& plan, const std::vector<RunRecord>& records);

/// What the caller knows about the study's execution, for the report's header.
struct StudyInfo {
  std::string command;  ///< the command line that regenerates the report
  unsigned jobs{1};
  double wall_time_s{0.0};
  std::size_t total_runs{0};
};

/// runs.csv's header line, newline included.
std::string runs_csv_header();
/// One run's runs.csv line, newline included: 17 significant digits, so that a resumed study
/// reads back exactly the figures it wrote.
std::string runs_csv_line(const StudyPlan& plan, const RunRecord& r);
void write_runs_csv(const std::string& path, const StudyPlan& plan,
                    const std::vector<RunRecord>& records);
/// An earlier runs.csv of the same plan (a study stopped part-way), its rows matched to
/// `specs` by controller, cell, run and seed: per spec its record, or nullopt when the file has
/// none. Throws std::runtime_error naming the file and line for a header of another version, a
/// row no spec matches, a spec twice, a cell whose group, change or value the plan no longer
/// has, or a malformed field (named, with its value and what is accepted).
std::vector<std::optional<RunRecord>> read_runs_csv(const std::string& path, const StudyPlan& plan,
                                                    const std::vector<RunSpec>& specs);
void write_stats_json(const std::string& path, const StudyPlan& plan, const StudyStats& stats,
                      const StudyInfo& info);
/// Writes series/CELL/CONTROLLER.csv for every example recording.
void write_series(const std::string& dir, const StudyPlan& plan,
                  const std::vector<std::vector<std::vector<sim::Row>>>& examples);
/// The markdown report; `figures` lists the PNG files (relative to the report) to show.
void write_report(const std::string& path, const StudyPlan& plan, const StudyStats& stats,
                  const StudyInfo& info, const std::vector<std::string>& figures);

/// "12.3 ± 0.4" with 3 significant digits (as report.md prints a Stats; "—" when n = 0; the
/// spread is left out when n < 2).
std::string format_stats(const Stats& s);

/// The figures plot_study.py draws for a plan, relative to the output folder.
std::vector<std::string> figure_files(const StudyPlan& plan);

/// Runs plot_study.py (HELI_STUDY_PLOT_SCRIPT in the environment overrides its path) on a
/// study folder written by the functions above. Returns its exit code; `error` says why.
int write_figures(const std::string& out_dir, std::string& error);

}  // namespace heli::study
