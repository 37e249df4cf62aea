// One ADRC step with the installed package: the shipped tuned preset on the shipped X-Cell 60
// parameters, a 1 deg roll reference from level hover. Prints the roll channel's command and
// exits 0 when the controller answered with a finite command of the right sign.
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "heli/config/control_yaml.hpp"
#include "heli/config/model_yaml.hpp"
#include "heli/control/controller.hpp"
#include "heli/run/controller_stage.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: one_adrc_step DATA_DIR (the package's share/heli-adrc)\n");
    return 2;
  }
  const std::string data = argv[1];
  constexpr double kStepS = 0.001;               // the tuned preset's controller period [s]
  constexpr double kRollStepRad = 0.0174532925;  // 1 deg [rad]
  try {
    const heli::model::HelicopterParams heli =
        heli::config::load_helicopter_params(data + "/config/helicopter/xcell60.yaml");
    const heli::control::ControllerParams preset =
        heli::config::load_controller_preset(data + "/config/controller/tuned.yaml", kStepS);
    const auto controller = heli::control::make_controller(
        preset, heli::run::make_nominal_model(heli, {}), heli::run::input_limits(heli));
    heli::control::ControllerInput in;
    in.dt_s = kStepS;
    controller->reset(in.measured);
    in.reference.roll_rad = kRollStepRad;
    heli::control::ControllerOutput out{};
    for (int k = 0; k < 10; ++k) out = controller->update(in);
    const double u_roll = out.channel[0].u;
    std::printf("preset %s: roll U after 10 steps towards +1 deg: %.6g rad/s^2\n",
                controller->preset_name().c_str(), u_roll);
    return std::isfinite(u_roll) && u_roll > 0.0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
