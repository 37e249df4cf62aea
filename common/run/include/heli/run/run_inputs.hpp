#pragma once
// Everything one run needs, loaded and validated at the boundary (heli/config/run_yaml.hpp):
// the scenario and the four parameter sets the roles are configured from.
#include "heli/control/controller.hpp"
#include "heli/model/params.hpp"
#include "heli/scenario/scenario.hpp"
#include "heli/sensors/sensor_suite.hpp"

namespace heli::run {

struct RunInputs {
  scenario::Scenario scenario;
  model::HelicopterParams plant;    ///< the "true" helicopter
  model::HelicopterParams nominal;  ///< the controller's own belief, before mismatch scaling
  sensors::SensorConfig sensors;
  control::ControllerParams controller;  ///< ADRC or baseline preset
};

}  // namespace heli::run
