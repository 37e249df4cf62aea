#pragma once
// Which attitude controller a preset file describes, and the one place that builds it. The
// closed loop and the controller service hold an AttitudeController and never ask its type.
#include <memory>
#include <string>

#include "heli/control/adrc.hpp"
#include "heli/control/cascaded_pid.hpp"
#include "heli/util/enum_names.hpp"

namespace heli::control {

enum class ControllerType {
  kAdrc,         ///< ThreeChannelAdrc (paper, tuned and linear-ADRC presets)
  kCascadedPid,  ///< CascadedPid (the PX4 / ArduPilot style baseline)
};

/// "adrc" | "cascaded_pid"
/// The names of the values (YAML, logs, CSV).
inline constexpr auto kControllerTypeNames =
    util::enum_names<ControllerType>("adrc", "cascaded_pid");
const char* to_string(ControllerType t) noexcept;

struct ControllerParams {
  ControllerType type{ControllerType::kAdrc};
  AdrcParams adrc{};        ///< used when type == kAdrc
  CascadedPidParams pid{};  ///< used when type == kCascadedPid

  const std::string& preset_name() const noexcept;
  double h_s() const noexcept;  ///< the step the gains are designed for [s]
  /// True when the controller reads the gyro (every PID; an ADRC with rotor rate compensation).
  bool uses_body_rates() const noexcept;
};

/// Validates the active member (see its validate()).
void validate(const ControllerParams& p);

/// Configures the controller the parameters describe (throws std::invalid_argument naming the
/// field, as the concrete configure() does).
std::unique_ptr<AttitudeController> make_controller(const ControllerParams& p,
                                                    const NominalModel& m, const InputLimits& l);

}  // namespace heli::control
