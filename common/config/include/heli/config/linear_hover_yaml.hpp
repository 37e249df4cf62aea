#pragma once
#include <string>

#include "heli/config/yaml_reader.hpp"
#include "heli/linear_hover/linear_hover.hpp"

namespace heli::config {

/// Loads and validates a linear hover model file (layout: deploy/config/helicopter/
/// linear_hover.yaml). Every field is required, unknown keys are refused. Throws ConfigError
/// "file: field: got X, accepted: Y".
linear_hover::Params load_linear_hover_params(const std::string& file);

}  // namespace heli::config
