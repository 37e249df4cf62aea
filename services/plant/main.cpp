// heli-plant: the simulated helicopter as a DDS service (see plant_app.hpp for the protocol).
#include "heli/runtime/service_main.hpp"
#include "plant_app.hpp"

int main(int argc, char** argv) {
  return heli::runtime::service_main_of<heli::services::PlantApp>(argc, argv);
}
