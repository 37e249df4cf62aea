#pragma once
// What a run achieved, computed from its recording by heli_metrics (never typed in): the
// per-channel figures of summary.json and the scenario's pass criteria.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "heli/scenario/scenario.hpp"
#include "heli/sim/closed_loop.hpp"

namespace heli::sim {

/// One reference step of one channel, measured until the next reference change or disturbance.
struct StepResult {
  double t_step_s{0.0};
  double amplitude_deg{0.0};
  double overshoot_pct{0.0};
  double rise_time_s{0.0};             ///< 10-90 %
  double settling_time_s{0.0};         ///< into +-2 % of the step and staying
  double steady_state_error_deg{0.0};  ///< mean |error| over the window's last 0.5 s
  bool settled{false};
};

/// One body-torque disturbance about this channel's axis.
struct DisturbanceResult {
  double t_start_s{0.0};
  double torque_nm{0.0};
  double peak_deviation_deg{0.0};
  double recovery_time_s{0.0};  ///< until back within the scenario's tolerance, and staying
  /// Integrated |error - error just before the onset| over the window [deg·s]: what the torque
  /// did, not an offset the channel already had (an attitude sensor's 0.1 deg bias held over a
  /// 3 s window weighs as much as a well-rejected torque's whole response). The error is against
  /// the true attitude, so its value at one sample carries no sensor noise.
  double iae_deg_s{0.0};
  bool recovered{false};
};

/// Another channel's reference jump as this channel felt it: how far this channel's tracking
/// error moved from its value at the jump, until the next event (any reference jump, a change of
/// this channel's own reference, a disturbance, the end of the run). Not measured for a jump at
/// the same time as a change of this channel's own reference (simultaneous steps are judged by
/// each channel's step metrics).
struct CouplingResult {
  double t_s{0.0};            ///< when the other channel's reference jumped [s]
  std::size_t from{0};        ///< the channel that jumped (index into kChannelNames)
  double amplitude_deg{0.0};  ///< its jump [deg]
  double deviation_deg{0.0};  ///< this channel's largest error change in the window [deg]
  double coupling_pct{0.0};   ///< |deviation| as % of |amplitude| [%]
};

struct ChannelSummary {
  double rms_error_deg{0.0};  ///< true angle vs reference, whole run
  double max_error_deg{0.0};
  double td_rms_error_deg{0.0};   ///< true angle vs TD output v1 (what the loop is asked to follow)
  double eso_rms_error_deg{0.0};  ///< ESO z1 vs true angle, whole run
  bool has_step{false};           ///< the channel has a step; first_step is its first one
  StepResult first_step;
  std::vector<StepResult> steps;  ///< every step, each until the next event (see summarise)
  std::vector<DisturbanceResult> disturbances;
  std::vector<CouplingResult> couplings;  ///< one per reference jump of another channel
};

/// A channel's value of one metric and the event it came from: for the step, disturbance and
/// coupling metrics the worst over all of the channel's steps, disturbances or couplings.
struct MetricValue {
  double value{std::numeric_limits<double>::quiet_NaN()};
  /// When the worst event began [s]; NaN for whole-run metrics (rms, max, ESO error).
  double event_t_s{std::numeric_limits<double>::quiet_NaN()};
  std::string event;  ///< "step", "disturbance", "coupling from pitch", ...; "" for whole-run
};

struct CriterionResult {
  scenario::PassCriterion criterion;
  MetricValue value;
  bool pass{false};
};

struct RunSummary {
  std::string scenario;
  std::string preset;
  std::string status;  ///< completed | diverged
  std::string divergence_reason;
  double divergence_time_s{0.0};
  double sim_time_s{0.0};
  double wall_time_s{0.0};
  std::uint64_t steps{0};  ///< plant steps simulated
  double plant_rate_hz{0.0}, controller_rate_hz{0.0};
  std::uint64_t rejected_controller_inputs{0};
  std::uint64_t sensor_dropouts{0};
  std::array<ChannelSummary, scenario::kChannelCount> channels{};
  std::vector<CriterionResult> criteria;
  bool pass{true};  ///< completed and every criterion met
};

/// How a run ended and what it counted, besides its recording.
struct RunOutcome {
  RunStatus status{RunStatus::kCompleted};
  std::string divergence_reason;
  double divergence_time_s{0.0};
  std::uint64_t steps{0};  ///< plant steps simulated
  std::uint64_t rejected_controller_inputs{0};
  std::uint64_t sensor_dropouts{0};
  double wall_time_s{0.0};
};

/// What the metrics take of one recorded row: its time and, per channel, the tracking error
/// (angle - reference), the ESO error (z1 - angle) and the TD error (angle - v1), each wrapped
/// to (-pi, pi] so a yaw crossing +-180 deg is no 360 deg error [s], [rad].
struct MetricSample {
  double t_s{0.0};
  Vec3a err{}, eso_err{}, td_err{};
};
MetricSample metric_sample(const Row& r) noexcept;

/// A recording as summarise() reads it: the number of rows, the times of the first two and the
/// last [s] (the windows' ends), and a replay of every sample in time order.
struct SeriesView {
  std::size_t count{0};
  double t_first_s{0.0}, t_second_s{0.0}, t_last_s{0.0};
  std::function<void(const std::function<void(const MetricSample&)>&)> replay;
};

/// Computes the summary from a recording: the rows and the scenario that produced them. Any
/// recorder (heli-sim, or a supervisor recording topics) can call it.
/// Each step and disturbance is measured until the next event that is not its own doing: a
/// change of its channel's reference, a disturbance, or a jump of another channel's reference
/// (whose effect is that channel's coupling, measured apart). Steps that start at the same time
/// on several channels share their windows; another channel's ramp or sine does not end one.
RunSummary summarise(const scenario::Scenario& scenario, const std::string& preset,
                     const std::vector<Row>& rows, const RunOutcome& outcome);

/// The same from a recording replayed once (sim::SeriesSpill: a run of any length in constant
/// memory); bit for bit what the rows' overload gives for the same rows.
RunSummary summarise(const scenario::Scenario& scenario, const std::string& preset,
                     const SeriesView& series, const RunOutcome& outcome);

/// The same for an in-process run.
RunSummary summarise(const ClosedLoop& loop, double wall_time_s);
/// ... whose rows went to a RowSink that kept them as `series`.
RunSummary summarise(const ClosedLoop& loop, const SeriesView& series, double wall_time_s);

/// The value of a per-channel metric by its summary.json name, with the event it came from.
/// Step metrics (overshoot_pct, rise_time_s, settling_time_s, steady_state_error_deg) are the
/// worst over every step of the channel; a step where one does not exist (never rose, never
/// settled) is the worst of all (value NaN, which fails any criterion). disturbance_peak_deg,
/// disturbance_recovery_s (infinite if one never recovered) and coupling_pct likewise over every
/// disturbance or coupling. NaN with no event when the channel has none.
MetricValue channel_metric(const ChannelSummary& c, const std::string& metric);

}  // namespace heli::sim
