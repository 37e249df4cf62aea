#pragma once
// The controller role: the attitude controller its preset names (the three-channel ADRC or a
// baseline), configured from the controller's own knowledge only: the nominal helicopter file
// with the scenario's mismatch, that file's input limits and the preset. It never sees the true
// plant, so it cannot know the true trim attitude: its first update resets it to the FIRST
// MEASURED attitude, and until then it commands the nominal trim. It runs on every
// controller_every-th plant step and holds its output between.
#include <cstdint>
#include <memory>

#include "heli/control/controller.hpp"
#include "heli/math/rotation.hpp"
#include "heli/model/params.hpp"
#include "heli/model/state.hpp"
#include "heli/run/run_inputs.hpp"
#include "heli/run/timing.hpp"
#include "heli/scenario/scenario.hpp"
#include "heli/sensors/sensor_suite.hpp"

namespace heli::run {

/// The controller's nominal model from a helicopter parameter set and a mismatch: inertia and
/// mass scaled, trimmed at hover, control moments linearised there (eq 24's G). May throw.
control::NominalModel make_nominal_model(const model::HelicopterParams& nominal,
                                         const scenario::NominalMismatch& mismatch);

/// The actuator travel the controller saturates to, in the paper's input order
/// [pedal, lon_cyclic, lat_cyclic] [rad], from the controller's own helicopter file.
control::InputLimits input_limits(const model::HelicopterParams& p);

/// A controller output as the plant's actuator command [rad].
model::ActuatorCommand to_command(const control::ControllerOutput& out) noexcept;

class ControllerStage {
 public:
  /// Checks that the preset fits the run (its h_s equals the controller period; the sensors it
  /// flies on are enabled), builds the nominal model and the controller. Throws
  /// std::invalid_argument naming the file and field.
  void configure(const RunInputs& inputs, const RunTiming& timing);

  /// Plant step k with its measurement and reference [rad]: on a controller step the controller
  /// runs (returns true), else the last output holds (false). noexcept, no allocation.
  bool step(std::uint64_t k, const math::Euler& reference,
            const sensors::SensorSample& measured) noexcept;

  /// The output now in force (the nominal trim before the first update).
  const control::ControllerOutput& output() const noexcept { return output_; }
  model::ActuatorCommand command() const noexcept { return to_command(output_); }
  /// The nominal trim, what a failsafe hold commands.
  const control::ControllerOutput& trim_output() const noexcept { return trim_output_; }
  bool started() const noexcept { return started_; }
  std::uint64_t rejected_inputs() const noexcept { return controller_->rejected_inputs(); }
  const control::NominalModel& nominal_model() const noexcept { return nominal_; }

 private:
  std::unique_ptr<control::AttitudeController> controller_;
  control::NominalModel nominal_;
  control::ControllerOutput trim_output_{};
  control::ControllerOutput output_{};
  RunTiming timing_{};
  bool started_{false};
};

}  // namespace heli::run
