#pragma once
// The closed loop of one run, advanced one plant step at a time:
//   sensors sample the true state -> (at the controller rate) ADRC computes the command ->
//   the plant integrates one RK4 step under the scenario's disturbances -> a row is recorded.
// configure() allocates everything (recording included); step() allocates nothing.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "heli/control/controller.hpp"
#include "heli/model/disturbance.hpp"
#include "heli/model/params.hpp"
#include "heli/model/plant.hpp"
#include "heli/model/trim.hpp"
#include "heli/scenario/reference.hpp"
#include "heli/scenario/scenario.hpp"
#include "heli/sensors/sensor_suite.hpp"

namespace heli::sim {

using Vec3a = std::array<double, 3>;  ///< roll, pitch, yaw (or x, y, z)

/// Everything a run needs, already loaded and validated.
struct RunInputs {
  scenario::Scenario scenario;
  model::HelicopterParams plant;    ///< the "true" helicopter
  model::HelicopterParams nominal;  ///< the controller's own belief, before mismatch scaling
  sensors::SensorConfig sensors;
  control::ControllerParams controller;  ///< ADRC or baseline preset
};

/// One recorded sample. Angles [rad], rates [rad/s], blade pitch [rad], torque [N·m].
struct Row {
  double t_s{0.0};
  Vec3a reference{};                ///< commanded attitude (trim + scenario)
  Vec3a td_v1{}, td_v2{};           ///< TD outputs [rad], [rad/s]
  Vec3a angle{};                    ///< true Euler angles
  Vec3a euler_rate{};               ///< true Euler-angle rates W(phi, theta) * omega [rad/s]
  Vec3a body_rate{};                ///< true body rates p, q, r [rad/s]
  Vec3a measured{};                 ///< AHRS attitude fed to the controller
  Vec3a z1{}, z2{}, z3{};           ///< ESO states [rad], [rad/s], [rad/s^2]
  Vec3a u0{}, u{};                  ///< U0 and U = clamp((U0 - z3) / b0) [rad/s^2]
  std::array<double, 4> command{};  ///< collective, lon, lat, pedal commanded [rad]
  std::array<double, 4> servo{};    ///< the same, actual servo positions [rad]
  Vec3a disturbance_torque{};       ///< external body torque applied [N·m]
};

enum class RunStatus { kNotStarted, kRunning, kCompleted, kDiverged };

/// The one divergence rule of every run, in-process or distributed: nullptr while the attitude
/// [rad] and body rates [rad/s] are flyable, else why the run must stop (a static string).
const char* divergence_reason(const math::Euler& attitude,
                              const math::Vec3& rates_body_radps) noexcept;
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

  /// Trims the plant, builds the controller's nominal model (with the scenario's mismatch),
  /// configures every component and reserves the recording. May throw.
  void configure(const RunInputs& inputs);

  /// One plant step. Returns false once the run has completed or diverged. noexcept, no alloc.
  bool step() noexcept;

  /// Number of plant steps of the whole run.
  std::uint64_t total_steps() const { return total_steps_; }
  std::uint64_t steps_done() const { return step_; }
  RunStatus status() const { return status_; }
  const std::string& divergence_reason() const { return divergence_reason_; }
  double divergence_time_s() const { return divergence_time_s_; }

  /// The recording (empty when a RowSink takes the rows).
  const std::vector<Row>& rows() const { return rows_; }
  const model::TrimResult& plant_trim() const { return plant_trim_; }
  const control::NominalModel& nominal_model() const { return nominal_; }
  const scenario::ReferenceGenerator& references() const { return references_; }
  const RunInputs& inputs() const { return inputs_; }
  std::uint64_t rejected_controller_inputs() const { return controller_->rejected_inputs(); }
  std::uint64_t sensor_dropouts() const { return sensor_suite_.dropped_count(); }

 private:
  void record(const model::Environment& env) noexcept;
  void diverge(const char* reason) noexcept;

  RunInputs inputs_;
  model::Plant plant_;
  model::TrimResult plant_trim_;
  model::DisturbanceSet disturbances_;
  sensors::SensorSuite sensor_suite_;
  std::unique_ptr<control::AttitudeController> controller_;
  control::NominalModel nominal_;
  scenario::ReferenceGenerator references_;
  control::ControllerOutput last_output_{};
  math::Euler last_measured_{};
  model::ActuatorCommand command_{};
  double dt_s_{0.001};
  std::uint64_t controller_every_{1};
  std::uint64_t record_every_{1};
  std::uint64_t step_{0};
  std::uint64_t total_steps_{0};
  RunStatus status_{RunStatus::kNotStarted};
  std::string divergence_reason_;
  double divergence_time_s_{0.0};
  std::vector<Row> rows_;
  RowSink* sink_{nullptr};
};

/// Builds the controller's nominal model from a helicopter parameter set and a mismatch:
/// inertia and mass scaled, trimmed at hover, control moments linearised there (eq 24's G).
control::NominalModel make_nominal_model(const model::HelicopterParams& nominal,
                                         const scenario::NominalMismatch& mismatch);

/// The actuator travel the controller saturates to, in the paper's input order
/// [pedal, lon_cyclic, lat_cyclic] [rad], from the controller's own helicopter file.
control::InputLimits input_limits(const model::HelicopterParams& p);

/// The scenario's disturbances as the model's disturbance set.
model::DisturbanceSet make_disturbances(const std::vector<scenario::DisturbanceSpec>& specs);

/// The sensor configuration with every noise standard deviation scaled.
sensors::SensorConfig scale_noise(sensors::SensorConfig cfg, double scale);

}  // namespace heli::sim
