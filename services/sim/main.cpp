// heli-sim: runs one scenario in one process and writes timeseries.csv, summary.json and plots.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli_log.hpp"
#include "cli_parse.hpp"
#include "heli/config/run_yaml.hpp"
#include "heli/config/yaml_reader.hpp"
#include "heli/report/out_dir.hpp"
#include "heli/report/report.hpp"
#include "heli/report/results_table.hpp"
#include "heli/report/stream.hpp"
#include "heli/sim/closed_loop.hpp"
#include "heli/sim/summary.hpp"
#include "heli/util/exit_codes.hpp"
#include "progress.hpp"

namespace {

constexpr const char* kLogFile = "heli-sim.log";

/// Rows waiting for the writer thread [-] (~1.6 MB): the simulation runs faster than rows are
/// formatted, so it waits on a full ring instead of holding the whole run in memory.
constexpr std::size_t kRingRows = 4096;
/// How long the simulation sleeps while the ring is full [us].
constexpr auto kRingFullWait = std::chrono::microseconds(200);

/// Streams the loop's rows to OUT/timeseries.csv through the writer thread.
class StreamedRows : public heli::sim::RowSink {
 public:
  StreamedRows(heli::report::TimeseriesSink& sink, heli::report::StreamWriter& writer)
      : sink_(sink), writer_(writer) {}
  void take(const heli::sim::Row& r) noexcept override {
    while (!sink_.push(r)) {
      if (writer_.failed()) return;  // the run stops at the next step (main loop)
      writer_.wake();
      std::this_thread::sleep_for(kRingFullWait);
    }
  }

 private:
  heli::report::TimeseriesSink& sink_;
  heli::report::StreamWriter& writer_;
};

struct SimOptions {
  std::string scenario_file;
  std::string out_dir;
  std::string preset;
  bool no_plots{false};
  std::optional<std::uint64_t> sensor_seed;
  bool quiet{false};
  bool mcap{false};
};

/// The command line; a return code when the process is to end here.
std::optional<int> parse(int argc, char** argv, SimOptions& o) {
  CLI::App app{
      "heli-sim: closed-loop attitude simulation of a small unmanned helicopter with the\n"
      "three-channel ADRC (plant + sensors + controller in one process, deterministic).\n"
      "Writes OUT/timeseries.csv (SI units in every column name), OUT/summary.json\n"
      "(per-channel tracking metrics in degrees and seconds), OUT/*.png and OUT/heli-sim.log;\n"
      "with --mcap also OUT/recording.mcap (Foxglove Studio, PlotJuggler)."};
  long long sensor_seed = 0;  // signed: CLI11 would wrap "-1" into 2^64 - 1 for an unsigned
  app.add_option("--scenario", o.scenario_file, "scenario YAML, e.g. deploy/scenarios/paper.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--out", o.out_dir, "output folder (created if missing)")->required();
  app.add_option("--preset", o.preset,
                 "controller preset replacing the scenario's: a name (paper, tuned) or a file");
  app.add_option("--sensor-seed", sensor_seed,
                 "replace the sensor file's RNG seed (same seed: bit-identical run)");
  app.add_flag("--no-plots", o.no_plots, "skip the PNG plots");
  app.add_flag("-q,--quiet", o.quiet, "only warnings and errors on the terminal");
  app.add_flag("--mcap", o.mcap,
               "also write OUT/recording.mcap, the same rows as one JSON message per topic "
               "(formatting them halves the simulation's speed)");
  app.footer(
      "Exit codes: 0 run completed and met the scenario's criteria; 1 bad input (the message\n"
      "names file, field, value and what is accepted); 3 diverged or missed a criterion;\n"
      "4 results could not be written.");
  if (const auto rc = heli::tools::parse_command_line(app, argc, argv)) return *rc;
  if (sensor_seed < 0) {
    std::fprintf(stderr, "heli-sim: --sensor-seed: got %lld, accepted: 0 to %lld\n", sensor_seed,
                 std::numeric_limits<long long>::max());
    return heli::kExitConfig;
  }
  if (app.count("--sensor-seed") > 0) o.sensor_seed = static_cast<std::uint64_t>(sensor_seed);
  return std::nullopt;
}

/// Loads the run's inputs and configures `loop`; false (logged) on bad input.
bool configure(const SimOptions& o, spdlog::logger& log, heli::sim::ClosedLoop& loop) {
  try {
    heli::run::RunInputs inputs = heli::config::load_run_inputs(o.scenario_file, o.preset);
    if (o.sensor_seed) inputs.sensors.seed = *o.sensor_seed;
    log.info("scenario '{}' ({}): {:.1f} s, plant {:.0f} Hz, controller {:.0f} Hz",
             inputs.scenario.name, o.scenario_file, inputs.scenario.duration_s,
             inputs.scenario.plant_rate_hz, inputs.scenario.controller_rate_hz);
    log.info("plant: {}; controller's model: {}; sensors: {}", inputs.scenario.helicopter_file,
             inputs.scenario.nominal_helicopter_file, inputs.scenario.sensors_file);
    log.info("controller preset '{}' ({}); sensor seed {}", inputs.controller.preset_name(),
             inputs.scenario.controller_file, inputs.sensors.seed);
    loop.configure(inputs);
  } catch (const std::exception& e) {
    log.error("{}", e.what());
    return false;
  }
  const auto& trim = loop.plant_trim();
  log.info(
      "hover trim: collective {:.3f} deg, lon {:.3f} deg, lat {:.3f} deg, pedal {:.3f} deg, "
      "roll {:.3f} deg, pitch {:.3f} deg (residual {:.1e}, {} iterations)",
      heli::math::rad_to_deg(trim.command.collective_rad),
      heli::math::rad_to_deg(trim.command.lon_cyclic_rad),
      heli::math::rad_to_deg(trim.command.lat_cyclic_rad),
      heli::math::rad_to_deg(trim.command.pedal_rad),
      heli::math::rad_to_deg(trim.attitude.roll_rad),
      heli::math::rad_to_deg(trim.attitude.pitch_rad), trim.max_residual, trim.iterations);
  return true;
}

/// Flies the whole run with a progress bar; the wall time [s].
double fly(heli::sim::ClosedLoop& loop, heli::report::StreamWriter& writer, bool quiet) {
  heli::tools::ProgressBar bar(loop.total_steps(), !quiet && heli::tools::stderr_is_terminal());
  const heli::run::RunTiming& timing = loop.timing();
  const std::uint64_t stride = std::max<std::uint64_t>(1, loop.total_steps() / 200);
  const auto t0 = std::chrono::steady_clock::now();
  writer.start();
  while (loop.step()) {
    if (writer.failed()) break;  // results cannot be written: stop flying, keep what is there
    if (loop.steps_done() % stride == 0) {
      bar.update(loop.steps_done(), timing.time_s(loop.steps_done()));
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  bar.update(loop.total_steps(), timing.time_s(loop.steps_done()));
  bar.finish();
  return wall;
}

/// The run's results in the log: per channel, then each criterion.
void log_results(spdlog::logger& log, const heli::sim::RunSummary& summary) {
  for (std::size_t c = 0; c < heli::scenario::kChannelCount; ++c) {
    const auto& ch = summary.channels[c];
    log.info("{:>5}: RMS error {:.3f} deg, max {:.3f} deg, ESO RMS {:.3f} deg{}",
             heli::scenario::kChannelNames[c], ch.rms_error_deg, ch.max_error_deg,
             ch.eso_rms_error_deg,
             ch.has_step ? fmt::format(", first step: overshoot {:.2f} %, settling {:.3f} s",
                                       ch.first_step.overshoot_pct, ch.first_step.settling_time_s)
                         : std::string());
  }
  heli::tools::log_criteria(log, summary.criteria);
}

}  // namespace

int main(int argc, char** argv) {
  SimOptions o;
  if (const auto rc = parse(argc, argv, o)) return *rc;
  std::shared_ptr<spdlog::logger> log;
  try {
    std::vector<std::string> owned = heli::report::run_result_files();
    owned.emplace_back(kLogFile);
    heli::report::prepare_out_dir(o.out_dir, owned);
    log = heli::tools::make_cli_logger(
        "heli-sim", (std::filesystem::path(o.out_dir) / kLogFile).string(), o.quiet);
  } catch (const std::exception& e) {  // OutputError, or spdlog's when the log cannot be opened
    std::fprintf(stderr, "heli-sim: --out: %s\n", e.what());
    return heli::kExitOutput;
  }

  const std::filesystem::path out(o.out_dir);
  heli::sim::ClosedLoop loop;
  heli::report::StreamWriter writer;
  std::unique_ptr<heli::report::TimeseriesSink> rows;
  try {
    std::optional<heli::report::McapOutput> mcap;
    if (o.mcap) {
      mcap = heli::report::McapOutput{
          {{"tool", "heli-sim"},
           {"scenario_file", o.scenario_file},
           {"controller_preset", o.preset.empty() ? "(the scenario's)" : o.preset},
           {"sensor_seed", o.sensor_seed ? std::to_string(*o.sensor_seed) : "(the sensor file's)"},
           {"time", "log and publish time: simulation time since the run's start"}}};
    }
    rows = std::make_unique<heli::report::TimeseriesSink>(out.string(), kRingRows, mcap);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return heli::kExitOutput;
  }
  StreamedRows streamed(*rows, writer);
  writer.add(*rows);
  loop.set_row_sink(&streamed);
  if (!configure(o, *log, loop)) {
    // Nothing flew: the recording's file (opened before, so the loop holds no rows) goes too.
    std::error_code ec;
    std::filesystem::remove(out / "timeseries.csv", ec);
    std::filesystem::remove(out / "recording.mcap", ec);
    return heli::kExitConfig;
  }
  const double wall = fly(loop, writer, o.quiet);
  if (const std::string err = writer.finish(); !err.empty()) {
    log->error("{} (stopped at t = {:.3f} s; the rows before are in timeseries.csv)", err,
               loop.timing().time_s(loop.steps_done()));
    return heli::kExitOutput;
  }
  heli::sim::RunSummary summary;
  try {
    summary = heli::sim::summarise(loop, rows->series(), wall);
    if (loop.status() == heli::sim::RunStatus::kDiverged) {
      log->error("run diverged at t = {:.3f} s: {}", loop.divergence_time_s(),
                 loop.divergence_reason());
    }
    log->info("simulated {:.2f} s in {:.3f} s wall ({:.0f}x real time)", summary.sim_time_s, wall,
              wall > 0 ? summary.sim_time_s / wall : 0.0);
    heli::report::write_json((out / "summary.json").string(),
                             heli::report::summary_to_json(summary));
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return heli::kExitOutput;
  }
  // On the terminal the results table says it all, once; the log file keeps the lines.
  const std::shared_ptr<spdlog::logger> results_log = o.quiet ? log : heli::tools::file_only(*log);
  log_results(*results_log, summary);
  if (!o.no_plots) {
    std::string err;
    if (heli::report::write_plots(out.string(), err) != 0) log->warn("plots not written: {}", err);
  }
  results_log->info("results in {}/ ({}, {})", out.string(),
                    heli::report::existing_files(out.string(), heli::report::run_result_files()),
                    kLogFile);
  if (!o.quiet) {
    std::printf("\n%s", heli::report::results_table_of(out.string()).c_str());
  }
  return summary.pass ? heli::kExitOk : heli::kExitFailsafe;
}
