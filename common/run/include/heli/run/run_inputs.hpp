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
  /// Simulation only, an anchor for what disturbance rejection can reach: the closed loop adds
  /// to the controller's command, at every plant step, the inputs that cancel this fraction of
  /// the body-torque disturbance acting at that step, -B^-1 tau (B the nominal control moment
  /// derivatives). It is an oracle that knows the torque from its onset; the cancellation still
  /// goes through the servo, the rotor's flapping lag and the actuator limits, which is what
  /// bounds it. 0 = off. The services never read it. [-]
  double oracle_torque_feedforward{0.0};
};

}  // namespace heli::run
