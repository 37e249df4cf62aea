#pragma once
// The interface every attitude controller implements (control_toolbox style): configured once
// by its concrete type from a validated parameter struct (may throw, not real-time), then
// update() each step (noexcept, allocation-free) and reset().
#include <cstdint>
#include <string>

#include "heli/control/controller_io.hpp"

namespace heli::control {

class AttitudeController {
 public:
  virtual ~AttitudeController() = default;
  /// Restarts at the measured attitude, at rest; output = trim.
  virtual void reset(const Euler& measured) noexcept = 0;
  /// One step. Rejects (holds the last valid output, input_valid = false, counts, changes no
  /// state) non-finite input, dt_s <= 0 or outside kDtRelTolerance of the design step, and
  /// pitch near +-90 deg.
  virtual ControllerOutput update(const ControllerInput& in) noexcept = 0;
  virtual std::uint64_t rejected_inputs() const noexcept = 0;
  /// The preset the controller was configured from (summary.json's "preset").
  virtual const std::string& preset_name() const noexcept = 0;
  /// The step the gains are designed for [s].
  virtual double step_s() const noexcept = 0;
};

}  // namespace heli::control
