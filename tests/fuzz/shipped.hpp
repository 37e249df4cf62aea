#pragma once
// The shipped paper scenario's inputs and the library objects a service builds from them, made
// once per fuzzer process and reset before each input (the targets stay deterministic).
#include <memory>
#include <string>

#include "heli/config/run_yaml.hpp"
#include "heli/control/controller.hpp"
#include "heli/model/plant.hpp"
#include "heli/model/trim.hpp"
#include "heli/run/controller_stage.hpp"
#include "heli/sensors/sensor_suite.hpp"

namespace heli::fuzz {

inline const run::RunInputs& shipped_inputs() {
  static const run::RunInputs in =
      config::load_run_inputs(std::string(HELI_DEPLOY_DIR) + "/scenarios/paper.yaml");
  return in;
}

/// The shipped controller, as the controller service configures it.
inline control::AttitudeController& shipped_controller() {
  static const std::unique_ptr<control::AttitudeController> c = [] {
    const run::RunInputs& in = shipped_inputs();
    return control::make_controller(in.controller,
                                    run::make_nominal_model(in.nominal, in.scenario.mismatch),
                                    run::input_limits(in.nominal));
  }();
  return *c;
}

/// One controller step from a reset at `measured`, as the service's first answer.
inline control::ControllerOutput fly_once(const math::Euler& reference, const math::Euler& measured,
                                          const math::Vec3& rates_radps) {
  control::AttitudeController& c = shipped_controller();
  c.reset(measured);
  control::ControllerInput in;
  in.reference = reference;
  in.measured = measured;
  in.measured_rates_radps = rates_radps;
  in.dt_s = 1.0 / shipped_inputs().scenario.controller_rate_hz;
  return c.update(in);
}

}  // namespace heli::fuzz
