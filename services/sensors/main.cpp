// heli-sensors: the IMU / AHRS emulation as a DDS service (see sensors_app.hpp).
#include "heli/runtime/service_main.hpp"
#include "sensors_app.hpp"

int main(int argc, char** argv) {
  const heli::runtime::ServiceSpec spec{
      "heli-sensors", "sensors",
      "heli-sensors: the IMU (gyro [rad/s], accelerometer [m/s^2]) and AHRS (ZYX Euler [rad])\n"
      "emulation of the scenario's sensor file (noise, bias, decimation, delay, dropouts) as a\n"
      "DDS service. Samples each heli/plant_state once and publishes heli/sensor_sample with\n"
      "the same step; starts in state ready and samples only after mode=run."};
  return heli::runtime::service_main_of<heli::services::SensorsApp>(argc, argv, spec);
}
