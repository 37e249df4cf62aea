// heli-sensors: the IMU / AHRS emulation as a DDS service (see sensors_app.hpp).
#include "heli/runtime/service_main.hpp"
#include "sensors_app.hpp"

int main(int argc, char** argv) {
  return heli::runtime::service_main_of<heli::services::SensorsApp>(argc, argv);
}
