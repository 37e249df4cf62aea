#pragma once
// The sensors role: the IMU / AHRS emulation (sensors::SensorSuite) at the plant rate, its noise
// scaled by the scenario's sensor_noise_scale. One sample per plant step: the noise RNG draws
// exactly once per step k, wherever the stage runs.
#include <cstdint>

#include "heli/run/run_inputs.hpp"
#include "heli/run/timing.hpp"
#include "heli/sensors/sensor_suite.hpp"

namespace heli::run {

/// The sensor configuration with every noise standard deviation scaled (dropouts unchanged).
sensors::SensorConfig scale_noise(sensors::SensorConfig cfg, double scale);

class SensorStage {
 public:
  /// Configures and resets the suite. May throw (the suite validates its configuration).
  void configure(const RunInputs& inputs, const RunTiming& timing);
  /// The measurement of one plant step's truth. noexcept, no allocation.
  sensors::SensorSample sample(const sensors::SensorTruth& truth) noexcept {
    return suite_.update(truth);
  }
  std::uint64_t dropped_count() const noexcept { return suite_.dropped_count(); }
  const sensors::SensorConfig& config() const noexcept { return suite_.config(); }

 private:
  sensors::SensorSuite suite_;
};

}  // namespace heli::run
