#include "heli/run/sensor_stage.hpp"

namespace heli::run {

sensors::SensorConfig scale_noise(sensors::SensorConfig cfg, double scale) {
  for (sensors::ChannelConfig* c : {&cfg.gyro, &cfg.accel, &cfg.attitude}) {
    c->noise.white_noise_std *= scale;
    c->noise.bias_initial_std *= scale;
    c->noise.bias_random_walk_std *= scale;
  }
  return cfg;
}

void SensorStage::configure(const RunInputs& inputs, const RunTiming& timing) {
  suite_.configure(scale_noise(inputs.sensors, inputs.scenario.sensor_noise_scale),
                   timing.plant_rate_hz);
  suite_.reset();
}

}  // namespace heli::run
