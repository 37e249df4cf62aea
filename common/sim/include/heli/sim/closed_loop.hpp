#pragma once
// The closed loop of one run in one process, advanced one plant step at a time: the four roles
// of heli/run (the DDS services wrap the same four, one each) in the order of a distributed
// lockstep run:
//   sensors sample x_k -> (on controller steps) the controller computes the command ->
//   the row of step k is recorded -> the plant integrates x_k -> x_{k+1}.
// configure() allocates everything (recording included); step() allocates nothing.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "heli/run/controller_stage.hpp"
#include "heli/run/plant_stage.hpp"
#include "heli/run/reference_stage.hpp"
#include "heli/run/run_inputs.hpp"
#include "heli/run/sensor_stage.hpp"
#include "heli/run/timing.hpp"

namespace heli::sim {

using Vec3a = std::array<double, 3>;  ///< roll, pitch, yaw (or x, y, z)

/// One recorded sample. Angles [rad], rates [rad/s], blade pitch [rad], torque [N·m].
struct Row {
  double t_s{0.0};
  Vec3a reference{};                      ///< commanded attitude (trim + scenario)
  Vec3a ref_shaped{}, ref_shaped_rate{};  ///< tracked reference [rad] and rate [rad/s] (TD)
  Vec3a angle{};                          ///< true Euler angles
  Vec3a euler_rate{};                     ///< true Euler-angle rates W(phi, theta) * omega [rad/s]
  Vec3a body_rate{};                      ///< true body rates p, q, r [rad/s]
  Vec3a measured{};                       ///< AHRS attitude fed to the controller
  Vec3a angle_est{}, rate_est{};    ///< the controller's estimates [rad], [rad/s] (ESO z1, z2)
  Vec3a disturbance_est{};          ///< total-disturbance estimate [rad/s^2] (ESO z3)
  Vec3a u0{}, u{};                  ///< U0 and U = clamp((U0 - z3) / b0) [rad/s^2]
  std::array<double, 4> command{};  ///< collective, lon, lat, pedal commanded [rad]
  std::array<double, 4> servo{};    ///< the same, actual servo positions [rad]
  Vec3a disturbance_torque{};       ///< external body torque applied [N·m]
};

enum class RunStatus { kNotStarted, kRunning, kCompleted, kDiverged };

const char* to_string(RunStatus s) noexcept;

/// Where a ClosedLoop's rows go when they are not kept in rows() (a recording streamed to
/// disk while the run goes on: memory flat in the run's length).
class RowSink {
 public:
  virtual ~RowSink() = default;
  /// Called from step() for every recorded row: noexcept, and should not allocate.
  virtual void take(const Row& r) noexcept = 0;
};

class ClosedLoop {
 public:
  /// Before configure(): rows go to `sink` (not owned; nullptr: kept in rows(), the default).
  void set_row_sink(RowSink* sink) noexcept { sink_ = sink; }

  /// Configures the four roles from `inputs` and reserves the recording. May throw.
  void configure(const run::RunInputs& inputs);

  /// One plant step. Returns false once the run has completed or diverged. noexcept, no alloc.
  bool step() noexcept;

  /// Number of plant steps of the whole run.
  std::uint64_t total_steps() const { return timing_.total_steps; }
  const run::RunTiming& timing() const { return timing_; }
  std::uint64_t steps_done() const { return step_; }
  RunStatus status() const { return status_; }
  const std::string& divergence_reason() const { return divergence_reason_; }
  double divergence_time_s() const { return divergence_time_s_; }

  /// The recording (empty when a RowSink takes the rows).
  const std::vector<Row>& rows() const { return rows_; }
  const model::TrimResult& plant_trim() const { return plant_.trim(); }
  const control::NominalModel& nominal_model() const { return controller_.nominal_model(); }
  const scenario::ReferenceGenerator& references() const { return references_.generator(); }
  const run::RunInputs& inputs() const { return inputs_; }
  std::uint64_t rejected_controller_inputs() const { return controller_.rejected_inputs(); }
  std::uint64_t sensor_dropouts() const { return sensors_.dropped_count(); }

 private:
  void record(const math::Euler& reference) noexcept;
  void diverge(const char* reason) noexcept;
  /// `u` plus the oracle's torque cancellation (RunInputs::oracle_torque_feedforward).
  model::ActuatorCommand with_oracle(const model::ActuatorCommand& u) const noexcept;

  run::RunInputs inputs_;
  run::RunTiming timing_;
  run::PlantStage plant_;
  run::SensorStage sensors_;
  run::ControllerStage controller_;
  run::ReferenceStage references_;
  math::Euler last_measured_{};
  model::ActuatorCommand command_{};
  math::Mat3 oracle_moment_inverse_{math::Mat3::Identity()};  // B^-1 [rad per N·m]
  std::uint64_t step_{0};
  RunStatus status_{RunStatus::kNotStarted};
  std::string divergence_reason_;
  double divergence_time_s_{0.0};
  std::vector<Row> rows_;
  RowSink* sink_{nullptr};
};

}  // namespace heli::sim
