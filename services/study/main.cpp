// heli-study: flies every controller of a study file through every cell (scenario + one
// change), many seeds per cell, in parallel, and writes the runs, their statistics, figures and
// a markdown report to one folder.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli_log.hpp"
#include "cli_parse.hpp"
#include "heli/report/out_dir.hpp"
#include "heli/study/plan_yaml.hpp"
#include "heli/study/study.hpp"
#include "heli/study/study_report.hpp"
#include "heli/util/exit_codes.hpp"

namespace {

constexpr int kProgressSteps = 10;  // log lines over a study: every 10 %
constexpr const char* kLogFile = "heli-study.log";
constexpr const char* kRunsCsv = "runs.csv";
/// Exit code of a study stopped by SIGINT / SIGTERM (shell convention 128 + SIGINT).
constexpr int kExitInterrupted = 130;

/// Set by SIGINT / SIGTERM: no new run starts, the ones under way finish and are kept.
std::atomic<bool> g_stop{false};
void on_stop_signal(int sig) {
  g_stop.store(true);
  std::signal(sig, SIG_DFL);  // a second Ctrl-C ends a study that does not stop
}

struct StudyOptions {
  std::string study_file = std::string(HELI_DEPLOY_DIR) + "/study/default.yaml";
  std::string out_dir;
  int runs{0};
  unsigned jobs{std::max(1u, std::thread::hardware_concurrency())};
  std::string publish;
  bool no_plots{false};
  bool quiet{false};
  bool resume{false};
};

/// The command line; a return code when the process is to end here.
std::optional<int> parse(int argc, char** argv, StudyOptions& o) {
  CLI::App app{
      "heli-study: control-quality study. Flies every controller of the study file (ADRC\n"
      "presets and the PID / linear-ADRC baselines) through every cell (a scenario and one\n"
      "change: sensor noise, sensor delay, true inertia or mass, actuator travel, random\n"
      "mismatch), with up to runs_per_cell seeds per cell, on all cores. Writes OUT/report.md\n"
      "(tables of mean ± std, the targets judged, figures), OUT/runs.csv (one row per run),\n"
      "OUT/stats.json, OUT/series/ (run 0 of the figures' cells), OUT/figures/*.png,\n"
      "OUT/heli-study.log. OUT/figures and OUT/series are replaced on every run."};
  app.add_option("--study", o.study_file, "study YAML")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  app.add_option("--out", o.out_dir, "output folder (created if missing)")->required();
  app.add_option("--runs", o.runs, "replace the file's runs_per_cell (e.g. 3 for a quick look)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--jobs", o.jobs, "parallel runs (default: the cores)")
      ->capture_default_str()
      ->check(CLI::Range(1u, 256u));
  app.add_option("--publish", o.publish,
                 "also write the report to this .md file, its figures to a folder of the same "
                 "name beside it (docs/control-study.md -> docs/control-study/*.png)");
  app.add_flag("--no-plots", o.no_plots, "skip the PNG figures");
  app.add_flag("--resume", o.resume,
               "continue a study stopped part-way (Ctrl-C) in the same --out with the same study "
               "file and --runs: the runs in OUT/runs.csv are kept, the others flown");
  app.add_flag("-q,--quiet", o.quiet, "only warnings and errors on the terminal");
  app.footer(
      "OUT/runs.csv grows as runs end; Ctrl-C stops taking new runs, keeps every run begun\n"
      "and exits 130 (then --resume continues).\n"
      "Exit codes: 0 study done (the report says whether the targets were met); 1 bad input\n"
      "(the message names file, field, value and what is accepted); 2 a run could not be set\n"
      "up; 4 results could not be written; 130 stopped by SIGINT / SIGTERM.");
  return heli::tools::parse_command_line(app, argc, argv);
}

/// The report and its pictures at `publish` (runs.csv, stats.json and series/ stay in `out`).
void publish_report(const std::filesystem::path& out, const std::string& publish,
                    const heli::study::StudyPlan& plan, const heli::study::StudyStats& stats,
                    const heli::study::StudyInfo& info, const std::vector<std::string>& figures,
                    spdlog::logger& log) {
  const std::filesystem::path md(publish);
  const std::filesystem::path fig_dir = md.parent_path() / md.stem();
  std::vector<std::string> published;
  std::filesystem::create_directories(fig_dir);
  // Only this study's figures beside the report: earlier PNGs go, nothing else is touched.
  for (const auto& e : std::filesystem::directory_iterator(fig_dir)) {
    if (e.is_regular_file() && e.path().extension() == ".png") std::filesystem::remove(e);
  }
  for (const std::string& f : figures) {
    const std::filesystem::path src = out / f;
    if (!std::filesystem::exists(src)) continue;
    std::filesystem::copy_file(src, fig_dir / src.filename(),
                               std::filesystem::copy_options::overwrite_existing);
    published.push_back((std::filesystem::path(md.stem()) / src.filename()).string());
  }
  heli::study::write_report(publish, plan, stats, info, published);
  log.info("published: {} and {} figures in {}/", publish, published.size(), fig_dir.string());
}

}  // namespace

int main(int argc, char** argv) {
  StudyOptions o;
  if (const auto rc = parse(argc, argv, o)) return *rc;
  const std::filesystem::path out(o.out_dir);
  std::shared_ptr<spdlog::logger> log;
  try {
    // An earlier study's report, tables, figures and recordings go before this one flies: a
    // study that fails part-way leaves only its own files.
    // --resume keeps the runs.csv it continues (read below, rewritten as it goes).
    std::vector<std::string> owned{"stats.json", "report.md", kLogFile};
    if (!o.resume) owned.emplace_back(kRunsCsv);
    heli::report::prepare_out_dir(o.out_dir, owned);
    std::filesystem::remove_all(out / "figures");
    std::filesystem::remove_all(out / "series");
    log = heli::tools::make_cli_logger("heli-study", (out / kLogFile).string(), o.quiet);
  } catch (const std::exception& e) {  // OutputError, filesystem_error, or spdlog's
    std::fprintf(stderr, "heli-study: --out: %s\n", e.what());
    return heli::kExitOutput;
  }

  heli::study::StudyPlan plan;
  std::vector<std::vector<heli::run::RunInputs>> prepared;
  try {
    plan = heli::study::load_plan(o.study_file);
    if (o.runs > 0) plan.runs_per_cell = o.runs;
    prepared = heli::study::prepare_all(plan);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return heli::kExitConfig;
  }
  const std::vector<heli::study::RunSpec> specs = heli::study::expand(plan);
  // A resumed study keeps the runs its runs.csv holds, except run 0 of the figures' cells,
  // flown again for their recordings (deterministic: the same figures).
  std::vector<std::optional<heli::study::RunRecord>> kept(specs.size());
  heli::study::RunControl control;
  control.stop = &g_stop;
  if (o.resume) {
    try {
      kept = heli::study::read_runs_csv((out / kRunsCsv).string(), plan, specs);
    } catch (const std::exception& e) {
      log->error("--resume: {}", e.what());
      return heli::kExitConfig;
    }
    const std::vector<bool> example = heli::study::example_cells(plan);
    control.skip.assign(specs.size(), false);
    std::size_t n_kept = 0;
    for (std::size_t i = 0; i < specs.size(); ++i) {
      if (kept[i] && (specs[i].run == 0 && example[specs[i].cell])) kept[i].reset();
      control.skip[i] = kept[i].has_value();
      if (kept[i]) ++n_kept;
    }
    log->info("--resume: {} of {} runs kept from {}", n_kept, specs.size(),
              (out / kRunsCsv).string());
  }
  // From here a stop keeps what was flown (while runs.csv is rewritten below, the kept runs
  // are only in memory).
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  // runs.csv as the study goes: the kept runs, then each run as it ends.
  std::ofstream runs_csv((out / kRunsCsv).string(), std::ios::trunc);
  if (!runs_csv) {
    log->error("{}: cannot open for writing", (out / kRunsCsv).string());
    return heli::kExitOutput;
  }
  runs_csv << heli::study::runs_csv_header();
  for (const auto& r : kept) {
    if (r) runs_csv << heli::study::runs_csv_line(plan, *r);
  }
  runs_csv.flush();
  if (!runs_csv) {
    log->error("{}: write error", (out / kRunsCsv).string());
    return heli::kExitOutput;
  }
  // The command that regenerates the report: a resumed study's is the uninterrupted one's.
  std::string command = "build/bin/heli-study";
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) != "--resume") command += std::string(" ") + argv[i];
  }
  log->info("study '{}' ({}): {} controllers, {} cells, {} runs on {} threads", plan.name,
            plan.source_file, plan.controllers.size(), plan.cells.size(), specs.size(), o.jobs);

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<heli::study::RunRecord> records;
  std::vector<std::vector<std::vector<heli::sim::Row>>> examples;
  std::size_t next_report = 0;
  bool csv_failed = false;
  try {
    records = heli::study::run_all(
        plan, prepared, specs, o.jobs, examples,
        [&](const heli::study::RunRecord& r, std::size_t done, std::size_t total) {
          runs_csv << heli::study::runs_csv_line(plan, r);
          runs_csv.flush();
          if (!runs_csv && !csv_failed) {
            csv_failed = true;
            log->error("{}: write error; the study stops", (out / kRunsCsv).string());
            g_stop.store(true);
          }
          if (done * kProgressSteps >= next_report * total) {
            const double s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            // The runs of a study take alike on average: the rest at the rate so far.
            const double eta =
                done > 0 ? s * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
            log->info("{:>6}/{} runs ({:.0f} %), {:.0f} s, ETA {:.0f} s", done, total,
                      100.0 * static_cast<double>(done) / static_cast<double>(total), s, eta);
            next_report = done * kProgressSteps / total + 1;
          }
        },
        control);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return heli::kExitRuntime;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  runs_csv.close();
  // Kept and flown, in spec order: the same runs.csv as one uninterrupted study writes.
  {
    std::vector<heli::study::RunRecord> all;
    std::size_t f = 0;
    for (std::size_t i = 0; i < specs.size(); ++i) {
      if (kept[i]) {
        all.push_back(*kept[i]);
      } else if (f < records.size() && records[f].spec.controller == specs[i].controller &&
                 records[f].spec.cell == specs[i].cell && records[f].spec.run == specs[i].run) {
        all.push_back(records[f++]);
      }
    }
    records = std::move(all);
  }
  if (g_stop.load()) {
    try {
      heli::study::write_runs_csv((out / kRunsCsv).string(), plan, records);
    } catch (const std::exception& e) {
      log->error("{}", e.what());
      return heli::kExitOutput;
    }
    if (csv_failed) return heli::kExitOutput;
    log->warn(
        "stopped after {} of {} runs ({:.1f} s): they are in {}; no report. Continue with the "
        "same command and --resume",
        records.size(), specs.size(), wall, (out / kRunsCsv).string());
    return kExitInterrupted;
  }
  std::size_t diverged = 0;
  for (const auto& r : records) diverged += r.completed ? 0 : 1;
  log->info("{} runs in {:.1f} s ({} diverged)", records.size(), wall, diverged);

  heli::study::StudyInfo info;
  info.command = command;
  info.jobs = o.jobs;
  info.wall_time_s = wall;
  info.total_runs = records.size();
  const heli::study::StudyStats stats = heli::study::aggregate(plan, records);
  try {
    // The raw runs first: whatever fails later, they are on disk.
    heli::study::write_runs_csv((out / kRunsCsv).string(), plan, records);
    heli::study::write_stats_json((out / "stats.json").string(), plan, stats, info);
    heli::study::write_series((out / "series").string(), plan, examples);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return heli::kExitOutput;
  }
  std::vector<std::string> figures;
  if (!o.no_plots) {
    std::string err;
    if (heli::study::write_figures(out.string(), err) == 0) {
      figures = heli::study::figure_files(plan);
    } else {
      log->warn("figures not drawn (the report shows none): {}", err);
    }
  }
  try {
    heli::study::write_report((out / "report.md").string(), plan, stats, info, figures);
    log->info("report: {}", (out / "report.md").string());
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return heli::kExitOutput;
  }
  if (!o.publish.empty()) {
    try {
      publish_report(out, o.publish, plan, stats, info, figures, *log);
    } catch (const std::exception& e) {
      log->error("--publish {}: {}", o.publish, e.what());
      return heli::kExitOutput;
    }
  }
  return heli::kExitOk;
}
