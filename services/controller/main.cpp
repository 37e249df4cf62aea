// heli-controller: the three-channel ADRC as a DDS service (see controller_app.hpp).
#include "controller_app.hpp"
#include "heli/runtime/service_main.hpp"

int main(int argc, char** argv) {
  const heli::runtime::ServiceSpec spec{
      "heli-controller", "controller",
      "heli-controller: the three-channel ADRC attitude controller (TD, ESO, NLSEF per channel,\n"
      "decoupled by G(x)^-1, paper eqs 20-24) as a DDS service. Reads heli/sensor_sample\n"
      "(gyro [rad/s], attitude [rad]) and heli/attitude_reference [rad], publishes\n"
      "heli/actuator_command (blade pitch [rad]) and heli/controller_telemetry. Uses only the\n"
      "nominal helicopter file (+ the scenario's mismatch); the ADRC starts from its first\n"
      "measured attitude. Realtime failsafe: no valid sample for 5 deadlines -> nominal trim."};
  return heli::runtime::service_main_of<heli::services::ControllerApp>(argc, argv, spec);
}
