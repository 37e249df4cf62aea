#include "heli/config/run_yaml.hpp"

#include <cstdlib>
#include <filesystem>

#include "heli/config/control_yaml.hpp"
#include "heli/config/model_yaml.hpp"
#include "heli/config/scenario_yaml.hpp"
#include "heli/config/sensors_yaml.hpp"
#include "heli/config/yaml_reader.hpp"

namespace heli::config {

std::string resolve_preset(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  if (fs::is_regular_file(name_or_path)) return fs::weakly_canonical(name_or_path).string();
  // HELI_DEPLOY_DIR in the environment points an installed binary at its deploy/ folder.
  const char* env = std::getenv("HELI_DEPLOY_DIR");
  const fs::path deploy =
      (env != nullptr && *env != '\0') ? fs::path(env) : fs::path(HELI_DEPLOY_DIR);
  const fs::path by_name = deploy / "config" / "controller" / (name_or_path + ".yaml");
  if (fs::is_regular_file(by_name)) return by_name.string();
  std::string known;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(by_name.parent_path(), ec)) {
    if (e.path().extension() == ".yaml") {
      known += (known.empty() ? "" : ", ") + e.path().stem().string();
    }
  }
  if (ec) known = "(none: cannot read " + by_name.parent_path().string() + ")";
  throw ConfigError("--preset: '" + name_or_path + "' is neither a file nor a preset name; " +
                    "accepted: a YAML file or one of: " + known);
}

run::RunInputs load_run_inputs(const std::string& scenario_file,
                               const std::string& preset_override) {
  run::RunInputs in;
  in.scenario = load_scenario(scenario_file);
  if (!preset_override.empty()) in.scenario.controller_file = resolve_preset(preset_override);
  in.plant = load_helicopter_params(in.scenario.helicopter_file);
  in.nominal = load_helicopter_params(in.scenario.nominal_helicopter_file);
  in.sensors = load_sensor_config(in.scenario.sensors_file, in.scenario.plant_rate_hz);
  in.controller =
      load_controller_preset(in.scenario.controller_file, 1.0 / in.scenario.controller_rate_hz);
  return in;
}

}  // namespace heli::config
