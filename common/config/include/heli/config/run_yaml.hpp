#pragma once
#include <string>

#include "heli/run/run_inputs.hpp"

namespace heli::config {

/// Loads a scenario and every file it names (helicopter, nominal helicopter, sensors,
/// controller preset). `preset_override`, if not empty, replaces the scenario's controller:
/// a preset name from deploy/config/controller/ (e.g. "paper", "tuned") or a file path.
/// Throws ConfigError naming the file and the field at the first problem.
run::RunInputs load_run_inputs(const std::string& scenario_file,
                               const std::string& preset_override = "");

/// The file of a controller preset given by name or path.
std::string resolve_preset(const std::string& name_or_path);

}  // namespace heli::config
