#pragma once
// A control study: every controller of a list flown through every cell of a list (scenario plus
// one change such as sensor noise x3 or +30 % nominal inertia), each cell many times with
// different seeds (Monte Carlo), in parallel. Each run is an ordinary sim::ClosedLoop run, its
// figures computed by sim::summarise from its own recording; nothing here types in a number.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "heli/sim/closed_loop.hpp"
#include "heli/sim/summary.hpp"
#include "heli/util/enum_names.hpp"

namespace heli::study {

/// What a cell changes in its scenario (and how the value is read).
enum class Change {
  kNone,
  kNoiseScale,     ///< value multiplies every sensor noise std [-]
  kSensorDelayMs,  ///< value [ms] added to the gyro's and the AHRS's transport delay
  /// value scales the true helicopter's Ixx, Iyy, Izz; every controller keeps the model it was
  /// designed on. (A scenario's NominalMismatch scales the controller's belief instead, which
  /// a PID, having no model, would never notice.) [-]
  kInertiaScale,
  kMassScale,  ///< value scales the true helicopter's mass (hover trim moves) [-]
  /// value scales the cyclic travel (lon and lat, about mid-travel) of plant and nominal; the
  /// pedal keeps its travel, which the hover trim needs most of [-]
  kCyclicTravel,
  /// each run draws the true inertia per axis in 1 +- value and the mass in
  /// 1 +- value * kMassToInertiaSpread (uniform) [-]
  kRandomMismatch,
  /// value is the fraction of the body-torque disturbance the oracle cancels through the
  /// actuators from its onset (run::RunInputs::oracle_torque_feedforward) [-]
  kOracleFeedforward,
};

/// "none", "noise_scale", "sensor_delay_ms", "inertia_scale", "mass_scale",
/// "cyclic_travel_scale", "random_mismatch", "oracle_feedforward"
/// The names of the values (YAML, logs, CSV).
inline constexpr auto kChangeNames = util::enum_names<Change>(
    "none", "noise_scale", "sensor_delay_ms", "inertia_scale", "mass_scale", "cyclic_travel_scale",
    "random_mismatch", "oracle_feedforward");
const char* to_string(Change c) noexcept;

/// Mass is drawn over 2/3 of the inertia spread: +-30 % inertia goes with +-20 % mass, the
/// issue's ranges.
constexpr double kMassToInertiaSpread = 2.0 / 3.0;

/// One cell: a scenario file and one change of it.
struct Cell {
  std::string name;           ///< unique, e.g. "inertia_1.30"
  std::string group;          ///< cells compared in one table / curve, e.g. "inertia"
  std::string scenario_file;  ///< absolute path
  Change change{Change::kNone};
  double value{0.0};  ///< the change's value (see Change)
  /// Runs of this cell. 1 when nothing in it is random (no noise, no turbulence, no draw):
  /// 50 identical runs would only pretend to be a Monte Carlo. Set by prepare_all().
  int runs{1};
  /// flown_by[c]: controller c flies this cell (the plan's list may hold controllers, such as
  /// the paper preset, that only some cells are worth running).
  std::vector<bool> flown_by;
};

/// A controller of the study: a preset name (deploy/config/controller/) or a file.
struct ControllerEntry {
  std::string label;        ///< the name tables use (the preset's name)
  std::string preset_file;  ///< absolute path
  std::string how_tuned;    ///< the preset file's leading comment block
};

/// Which cells and controllers the targets are judged on (optional in the file).
struct Targets {
  std::string tracking_cell;     ///< rise times compared here (equal bandwidth)
  std::string disturbance_cell;  ///< body-torque step IAE compared here
  std::string robustness_group;  ///< stability over this sweep (inertia)
  std::string adrc;              ///< controller label of the ADRC judged
  std::string pid;               ///< controller label of the PID baseline
  double min_iae_ratio{2.0};     ///< PID IAE / ADRC IAE wanted [-]
  /// Optional: a cell with the disturbance cell's torque steps flown with the oracle's
  /// feed-forward (Change::kOracleFeedforward); the torque table then shows the oracle's IAE.
  std::string oracle_cell;
};

struct StudyPlan {
  std::string name;
  std::string description;
  std::string source_file;
  int runs_per_cell{50};  ///< Monte Carlo runs of every cell with something random in it
  std::uint64_t seed{1};  ///< base seed: run i of a cell uses derive(seed, i)
  std::vector<ControllerEntry> controllers;
  std::vector<Cell> cells;
  Targets targets;
  std::string discussion_file;  ///< hand-written analysis appended to the report (optional)
};

/// One run to do.
struct RunSpec {
  std::size_t controller{0};  ///< index into StudyPlan::controllers
  std::size_t cell{0};        ///< index into StudyPlan::cells
  int run{0};                 ///< 0 .. cell.runs - 1
  std::uint64_t seed{0};      ///< sensor seed (and Dryden seeds, and the mismatch draw)
};

/// Metrics recorded per channel and run, in this order everywhere (runs.csv, tables).
enum Metric : int {
  kRmsErrorDeg,      ///< true angle vs reference, whole run [deg]
  kMaxErrorDeg,      ///< [deg]
  kOvershootPct,     ///< first reference step [%]
  kRiseTimeS,        ///< first step, 10-90 % [s]
  kSettlingTimeS,    ///< first step, into +-2 % for good [s]
  kSteadyErrorDeg,   ///< first step, mean |error| over its last 0.5 s [deg]
  kEsoRmsErrorDeg,   ///< ESO z1 vs true angle [deg]; for a controller without an ESO,
                     ///< its measured angle vs true: only comparable between ADRCs
  kDistPeakDeg,      ///< first body-torque disturbance about this axis: peak deviation [deg]
  kDistRecoveryS,    ///< back within the scenario's tolerance for good [s]
  kDistIaeDegS,      ///< integrated |error| over the disturbance window [deg·s]
  kEffortRmsDeg,     ///< RMS of the axis's actuator minus trim, whole run [deg]
  kSaturationTimeS,  ///< time the axis's actuator command sat at a travel limit [s]
  kFinalErrorDeg,    ///< mean |error| over the run's last kFinalWindowS [deg]
  kMetricCount
};

/// runs.csv / JSON names of the metrics, same order as Metric.
extern const std::array<const char*, kMetricCount> kMetricNames;
/// Units for table headers, same order.
extern const std::array<const char*, kMetricCount> kMetricUnits;

/// The window of kFinalErrorDeg [s]: where the run ends, whatever is still acting.
constexpr double kFinalWindowS = 0.5;

using ChannelMetrics = std::array<double, kMetricCount>;  ///< NaN where it does not apply

struct RunRecord {
  RunSpec spec{};
  bool completed{false};  ///< ran to the end (not diverged)
  std::string divergence_reason;
  std::array<ChannelMetrics, scenario::kChannelCount> channels{};
};

/// Mean, standard deviation (n - 1) and range of one metric over a cell's runs, NaN values
/// (a step that never settled, a diverged run) counted apart, never averaged in.
struct Stats {
  int n{0};      ///< finite values
  int n_nan{0};  ///< runs where the metric did not exist
  double mean{0.0};
  double std{0.0};  ///< 0 for n < 2
  double min{0.0};
  double max{0.0};
};

Stats stats_of(const std::vector<double>& values);

/// The runs of the plan in a stable order: controller-major, then cell, then run; only the
/// (controller, cell) pairs the cell is flown by.
std::vector<RunSpec> expand(const StudyPlan& plan);

/// Inputs of (controller, cell): scenario loaded with the controller's preset, change applied.
run::RunInputs prepare(const StudyPlan& plan, std::size_t controller, std::size_t cell);

/// True if runs of these inputs differ by seed: sensor noise or dropouts, Dryden turbulence,
/// or a random mismatch draw.
bool is_random(const run::RunInputs& prepared, const Cell& cell);

/// prepare() for every (controller, cell) the cell is flown by (others stay default), and each
/// cell's runs set: plan.runs_per_cell if is_random, else 1.
std::vector<std::vector<run::RunInputs>> prepare_all(StudyPlan& plan);

/// The inputs of one run: the prepared inputs with its seed (and, for kRandomMismatch, its
/// draw) applied.
run::RunInputs inputs_for_run(const run::RunInputs& prepared, const Cell& cell, std::uint64_t seed);

/// The control-effort figures of a run, per channel: RMS of the actuator's offset from the
/// nominal trim [deg] and time at a travel limit [s] (from the commands recorded).
void add_effort(const sim::ClosedLoop& loop, RunRecord& record);

/// Mean |true angle - reference| over the recording's last kFinalWindowS, per channel [deg].
void add_final_error(const std::vector<sim::Row>& rows, RunRecord& record);

/// Runs one run to the end; returns its record and (if `keep_rows`) leaves its recording in
/// `rows_out`.
RunRecord run_one(const run::RunInputs& inputs, const RunSpec& spec,
                  std::vector<sim::Row>* rows_out = nullptr);

/// The cells whose run-0 recordings the figures need: the targets' tracking and disturbance
/// cells.
std::vector<bool> example_cells(const StudyPlan& plan);

/// Called after each run (from the worker threads, serialised): its record, the runs done so
/// far and the runs to fly.
using RunDone = std::function<void(const RunRecord& record, std::size_t done, std::size_t total)>;

/// What else run_all is told: a flag that stops it taking new runs (those under way finish: a
/// study stopped by Ctrl-C keeps every run it began), and the specs not to fly (a resumed
/// study's, already in its runs.csv).
struct RunControl {
  const std::atomic<bool>* stop{nullptr};
  std::vector<bool> skip;  ///< per spec; empty: fly them all
};

/// Flies the specs on `jobs` threads. `prepared[controller][cell]` are the prepare() results.
/// Run 0 of every (controller, cell) with example_cells(plan)[cell] keeps its recording in
/// `examples[controller][cell]` (the others stay empty: a recording is ~0.4 MB per second).
/// Returns the records of the runs flown, in spec order: all of them unless skipped or stopped.
std::vector<RunRecord> run_all(const StudyPlan& plan,
                               const std::vector<std::vector<run::RunInputs>>& prepared,
                               const std::vector<RunSpec>& specs, unsigned jobs,
                               std::vector<std::vector<std::vector<sim::Row>>>& examples,
                               const RunDone& on_done, const RunControl& control = {});

}  // namespace heli::study
