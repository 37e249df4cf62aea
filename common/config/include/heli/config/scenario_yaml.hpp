#pragma once
#include <string>

#include "heli/scenario/scenario.hpp"

namespace heli::config {

/// Loads a scenario file. Angles in the file are in degrees (`amplitude_deg`), times in seconds.
/// Relative file names (helicopter, sensors, controller) are resolved against the scenario
/// file's folder. Throws ConfigError naming the file, the field, the value and what is accepted.
scenario::Scenario load_scenario(const std::string& file);

}  // namespace heli::config
