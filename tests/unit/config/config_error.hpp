#pragma once
// The message of the ConfigError a loader call throws, "" if it throws none (config tests).
#include <functional>
#include <string>

#include "heli/config/yaml_reader.hpp"

namespace heli::config {

inline std::string config_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace heli::config
