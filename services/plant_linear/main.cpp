// heli-plant-linear: the independent second plant (see linear_plant_app.hpp).
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "heli/config/linear_hover_yaml.hpp"
#include "heli/runtime/service_main.hpp"
#include "linear_plant_app.hpp"

namespace {

std::string default_model_file() {
  const char* dir = std::getenv(heli::runtime::kDeployDirEnv);
  const std::filesystem::path deploy =
      (dir != nullptr && dir[0] != '\0') ? dir : HELI_DEPLOY_DIR_DEFAULT;
  return (deploy / "config" / "helicopter" / "linear_hover.yaml").string();
}

}  // namespace

int main(int argc, char** argv) {
  std::string model_file = default_model_file();
  heli::runtime::ServiceSpec spec{
      "heli-plant-linear", "bridge",
      "heli-plant-linear: a second, independent plant serving the plant contract\n"
      "(docs/hil-contract.md) the way a hardware bridge would: the helicopter's attitude\n"
      "dynamics linearised about hover (first-order flapping and servos, its own parameter\n"
      "file) stepped with RK4 on steady_clock at the scenario's plant_rate_hz [Hz]. Publishes\n"
      "heli/plant_state (SI units, rad, rad/s), applies heli/actuator_command (blade pitch\n"
      "[rad]). Realtime or lockstep, as the supervisor runs; scenario disturbances are not\n"
      "applied. Use it in place of heli-plant: heli-launch --plant heli-plant-linear ..."};
  spec.extra_options = [&model_file](CLI::App& app) {
    app.add_option("--model", model_file,
                   "linear hover model YAML (default: $HELI_DEPLOY_DIR/config/helicopter/"
                   "linear_hover.yaml, else the source tree's)");
  };
  return heli::runtime::service_main(
      argc, argv, spec, [&model_file](heli::runtime::ServiceContext& c) {
        // A bad model file is a configuration error (ConfigError names file and field).
        heli::linear_hover::Params model;
        try {
          model = heli::config::load_linear_hover_params(model_file);
        } catch (const std::exception& e) {
          throw std::invalid_argument(std::string("--model: ") + e.what());
        }
        heli::services::LinearPlantApp app(c.participant, c.wait_set, c.options, c.inputs, model,
                                           c.log);
        return app.run();
      });
}
