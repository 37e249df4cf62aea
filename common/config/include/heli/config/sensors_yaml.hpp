#pragma once
#include <string>

#include "heli/config/yaml_reader.hpp"
#include "heli/sensors/sensor_config.hpp"

namespace heli::config {

/// Reads a sensor file (see deploy/config/sensors/default.yaml for the layout) into a
/// SensorConfig without checking it against a base rate. Every channel field is required;
/// unknown keys are refused (typos must not silently fall back to a default).
/// Throws ConfigError naming the file and the field.
sensors::SensorConfig parse_sensor_config(const YamlNode& root);

/// Loads and validates a sensor file for a plant stepped at `base_rate_hz` [Hz]: channel rates
/// must divide it and delays be whole steps of it. Throws ConfigError "file: field: got X,
/// accepted: Y".
sensors::SensorConfig load_sensor_config(const std::string& file, double base_rate_hz);

}  // namespace heli::config
