// libFuzzer target: a controller preset (ADRC or cascaded PID) at each controller rate the shipped
// presets use; a preset the loader accepts must also configure its controller (make_controller)
// against the shipped helicopter, and a few steps of it must stay free of UB.
#include <array>

#include "fuzz_support.hpp"
#include "heli/config/control_yaml.hpp"
#include "heli/config/run_yaml.hpp"
#include "heli/run/controller_stage.hpp"

namespace {

// 1 kHz (the shipped scenarios), 500 Hz and 100 Hz (the bench presets) [s].
constexpr std::array<double, 3> kStepsS{1e-3, 2e-3, 1e-2};
constexpr int kSteps = 5;
// A small attitude error [rad], so the controller has something to do.
constexpr double kRollErrorRad = 0.05;

const heli::run::RunInputs& shipped() {
  static const heli::run::RunInputs in =
      heli::config::load_run_inputs(std::string(HELI_DEPLOY_DIR) + "/scenarios/paper.yaml");
  return in;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file =
      heli::fuzz::Scratch::instance().write("input", "preset.yaml", data, size);
  const heli::run::RunInputs& in = shipped();
  for (double h : kStepsS) {
    heli::fuzz::config_errors_only([&] {
      const heli::control::ControllerParams p = heli::config::load_controller_preset(file, h);
      std::unique_ptr<heli::control::AttitudeController> c;
      try {
        c = heli::control::make_controller(p, heli::run::make_nominal_model(in.nominal, {}),
                                           heli::run::input_limits(in.nominal));
      } catch (const std::invalid_argument& e) {
        // The loader ran validate(): a preset it accepts must configure.
        heli::fuzz::fail(
            (std::string("preset accepted by the loader, refused by configure: ") + e.what())
                .c_str());
      }
      c->reset(heli::math::Euler{});
      heli::control::ControllerInput u;
      u.reference.roll_rad = kRollErrorRad;
      u.dt_s = h;
      for (int k = 0; k < kSteps; ++k) (void)c->update(u);
    });
  }
  return 0;
}
