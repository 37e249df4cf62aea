#pragma once
// Loader for the helicopter plant parameters (deploy/config/helicopter/*.yaml). The file layout
// mirrors heli::model::HelicopterParams field by field; every field is required except the
// test switches aero_enabled / gravity_enabled (default true).
#include <heli/model/params.hpp>
#include <string>

namespace heli::config {

/// Parses `file`, rejects unknown keys, runs model::validate(). Throws ConfigError whose
/// message starts with the file name and names the field path.
model::HelicopterParams load_helicopter_params(const std::string& file);

}  // namespace heli::config
