// heli-sensors: the IMU / AHRS emulation as a DDS service (see sensors_app.hpp).
#include "heli/runtime/service_main.hpp"
#include "sensors_app.hpp"

int main(int argc, char** argv) {
  heli::runtime::ServiceSpec spec;
  spec.name = "heli-sensors";
  spec.identity = "sensors";
  spec.description =
      "heli-sensors: the IMU (gyro [rad/s], accelerometer [m/s^2]) and AHRS (ZYX Euler [rad])\n"
      "emulation of the scenario's sensor file (noise, bias, decimation, delay, dropouts) as a\n"
      "DDS service. Samples each heli/plant_state once and publishes heli/sensor_sample with\n"
      "the same step; starts in state ready and samples only after mode=run.";
  return heli::runtime::service_main(argc, argv, spec, [](heli::runtime::ServiceContext& c) {
    heli::services::SensorsApp app(c.participant, c.wait_set, c.options, c.inputs, c.log);
    return app.run();
  });
}
