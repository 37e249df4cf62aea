#pragma once
// The supervisor's recording of a distributed run: one sim::Row per recorded plant step k,
// assembled from the five loop topics of step k (PlantState, AttitudeReference,
// ControllerTelemetry, ActuatorCommand, SensorSample), plus the timing of each loop topic.
// A row is complete only when all five parts of its step arrived; only complete rows reach the
// CSV and the summary (in lockstep they all arrive; in realtime a lost sample leaves its row out
// and counts it). Rows are assembled in a window of the last window_steps() steps and handed,
// in step order, to a sim::RowSink (streamed to disk) once the plant is that far ahead: memory
// does not grow with the run. Everything is preallocated in the constructor: the on_*() calls
// allocate nothing.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "actuator_command.h"
#include "attitude_reference.h"
#include "controller_telemetry.h"
#include "heli/math/rotation.hpp"
#include "heli/run/timing.hpp"
#include "heli/sim/closed_loop.hpp"
#include "plant_state.h"
#include "sensor_sample.h"

namespace heli::supervisor {

/// The loop topics the supervisor reads, in the order of TopicTiming arrays.
enum class LoopTopic : std::uint8_t {
  kPlantState = 0,
  kSensorSample,
  kActuatorCommand,
  kControllerTelemetry,
};
constexpr std::size_t kLoopTopicCount = 4;
const char* to_string(LoopTopic t) noexcept;

/// Arrival statistics of one loop topic as the supervisor saw it.
struct TopicTiming {
  std::uint64_t samples{0};          ///< valid samples taken [-]
  std::uint64_t duplicates{0};       ///< samples of a step already recorded (retransmits) [-]
  std::uint64_t invalid{0};          ///< samples refused by dds::validate [-]
  std::uint64_t out_of_range{0};     ///< samples with a step beyond the run [-]
  std::uint64_t seq_gaps{0};         ///< publication seq numbers never seen [-]
  std::uint64_t deadline_missed{0};  ///< requested-deadline-missed total of the reader [-]
  std::uint64_t late{0};  ///< samples of a step whose row was already handed on (also duplicates)
  /// Publisher stamp_ns deltas between new steps, in kPeriodBinUs bins (the last bin holds
  /// every longer one) [-].
  std::vector<std::uint32_t> period_bins;
  std::uint64_t periods{0};   ///< deltas counted [-]
  double period_max_us{0.0};  ///< the longest delta, exact [us]
  std::uint64_t last_seq{0};
  std::int64_t last_stamp_ns{-1};
  bool any{false};
};

/// Width of a period histogram bin [us]: the resolution of the reported p50 / p99.
constexpr double kPeriodBinUs = 1.0;
/// Bins of a period histogram [-]: up to 131 ms, 512 KiB per topic whatever the run's length.
constexpr std::size_t kPeriodBins = std::size_t{1} << 17;

/// p50 / p99 / max of the periods [us]; zeros when empty. The percentiles are nearest-rank on
/// the histogram: the middle of their bin (at most the exact max).
struct PeriodFigures {
  double p50_us{0.0}, p99_us{0.0}, max_us{0.0};
};
PeriodFigures period_figures(const TopicTiming& t);

class Recorder {
 public:
  /// total_steps plant steps (rows 0 .. total_steps-1 exist, PlantState(total_steps) ends the
  /// run), a row every record_every steps, a controller step every controller_every, dt_s =
  /// 1 / plant_rate_hz [s]; complete rows go to `out` (not owned).
  Recorder(const run::RunTiming& timing, sim::RowSink& out);

  /// Steps a row waits for its parts after the plant has passed it [-]: max(kMinWindowSteps,
  /// kWindowS of steps); and at least kReleaseAgeS of wall time after its first part came. Its
  /// parts were published before the plant's next step (lockstep waits for each), but each
  /// topic's data-sharing listener thread delivers on its own: a starved one delivers late
  /// (seen in lockstep at 2 600 steps/s: 32 steps were 12 ms). A part still missing then has
  /// been lost (realtime).
  std::uint64_t window_steps() const noexcept { return window_; }

  // Each returns true when the sample was new (a step not seen before on that topic) and valid;
  // the caller has already validated it (invalid ones go to count_invalid()).
  bool on_plant_state(const msg::PlantState& m) noexcept;
  bool on_reference(std::uint64_t step, const math::Euler& reference) noexcept;
  bool on_telemetry(const msg::ControllerTelemetry& m) noexcept;
  bool on_command(const msg::ActuatorCommand& m) noexcept;
  bool on_sensor(const msg::SensorSample& m) noexcept;
  void count_invalid(LoopTopic t) noexcept { ++timing_[index(t)].invalid; }
  void set_deadline_missed(LoopTopic t, std::uint64_t n) noexcept {
    timing_[index(t)].deadline_missed = n;
  }

  /// Hands on every row below end_step still held (end of run).
  void finish(std::uint64_t end_step) noexcept;
  /// Recorded steps below end_step that missed at least one part (handed on or still held).
  std::uint64_t incomplete_rows(std::uint64_t end_step) const noexcept;
  /// Complete rows handed to the sink [-].
  std::uint64_t rows_out() const noexcept { return rows_out_; }

  /// Highest plant step seen in a PlantState (0 before any).
  std::uint64_t plant_step() const noexcept { return plant_step_; }
  bool plant_seen() const noexcept { return plant_seen_; }
  /// Sensor values lost by the sensor suite (dropped_mask bits of new steps), as heli-sim counts
  /// SensorSuite::dropped_count().
  std::uint64_t sensor_dropouts() const noexcept { return sensor_dropouts_; }
  /// Commands of a controller step flagged input-rejected (the ADRC held its output).
  std::uint64_t rejected_controller_inputs() const noexcept { return rejected_inputs_; }

  const TopicTiming& timing(LoopTopic t) const noexcept { return timing_[index(t)]; }
  std::uint64_t total_steps() const noexcept { return total_steps_; }

 private:
  static constexpr std::uint8_t kPartPlant = 1U << 0U;
  static constexpr std::uint8_t kPartReference = 1U << 1U;
  static constexpr std::uint8_t kPartTelemetry = 1U << 2U;
  static constexpr std::uint8_t kPartCommand = 1U << 3U;
  static constexpr std::uint8_t kPartSensor = 1U << 4U;
  static constexpr std::uint8_t kPartsAll =
      kPartPlant | kPartReference | kPartTelemetry | kPartCommand | kPartSensor;
  static constexpr double kWindowS = 0.1;
  static constexpr std::uint64_t kMinWindowSteps = 32;
  static constexpr std::int64_t kReleaseAgeNs = 300'000'000;  // kReleaseAgeS = 0.3 s

  struct Slot {
    std::uint64_t step{0};
    std::uint8_t parts{0};
    std::int64_t first_ns{0};  ///< steady time its first part came [ns]; 0: none yet
    sim::Row row{};
  };

  static std::size_t index(LoopTopic t) noexcept { return static_cast<std::size_t>(t); }
  /// The slot of step k, or nullptr for a step already handed on (counted late on `t`).
  Slot* slot(std::uint64_t k, LoopTopic t) noexcept;
  /// Marks `part` of step k; false if it was already there (a duplicate) or k is late.
  bool claim(std::uint64_t k, std::uint8_t part, LoopTopic t) noexcept;
  void note_arrival(LoopTopic t, std::uint64_t seq, std::int64_t stamp_ns, bool fresh) noexcept;
  bool recorded(std::uint64_t k) const noexcept { return k % record_every_ == 0; }
  /// Hands on the rows of steps [base_, end) and frees their slots.
  void release_until(std::uint64_t end) noexcept;
  /// Hands on the rows that waited long enough (window_steps() and kReleaseAgeNs).
  void release_ready() noexcept;
  Slot& at(std::uint64_t k) noexcept { return slots_[static_cast<std::size_t>(k % slots_.size())]; }

  std::uint64_t total_steps_;
  std::uint64_t record_every_;
  std::uint64_t controller_every_;
  run::RunTiming run_timing_;
  sim::RowSink& out_;
  std::uint64_t window_;
  std::vector<Slot> slots_;  ///< step k in slots_[k % size], for k in [base_, base_ + size)
  std::uint64_t base_{0};    ///< lowest step not yet handed on
  std::uint64_t rows_out_{0};
  std::uint64_t incomplete_out_{0};  ///< recorded rows handed on incomplete (left out)
  std::array<TopicTiming, kLoopTopicCount> timing_{};
  std::uint64_t plant_step_{0};
  bool plant_seen_{false};
  std::uint64_t sensor_dropouts_{0};
  std::uint64_t rejected_inputs_{0};
};

}  // namespace heli::supervisor
