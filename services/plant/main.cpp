// heli-plant: the simulated helicopter as a DDS service (see plant_app.hpp for the protocol).
#include "heli/runtime/service_main.hpp"
#include "plant_app.hpp"

int main(int argc, char** argv) {
  const heli::runtime::ServiceSpec spec{
      "heli-plant", "plant",
      "heli-plant: the 'true' helicopter (6-DOF rigid body, flapping, servos; RK4 at the\n"
      "scenario's plant_rate_hz [Hz]) under the scenario's disturbances, as a DDS service.\n"
      "Publishes heli/plant_state (SI units: m, m/s, rad, rad/s, N·m), applies\n"
      "heli/actuator_command (blade pitch [rad]). Starts in state ready and steps only after\n"
      "mode=run from the supervisor; lockstep steps k only when the command for step k came,\n"
      "realtime runs on steady_clock at plant_rate_hz."};
  return heli::runtime::service_main_of<heli::services::PlantApp>(argc, argv, spec);
}
