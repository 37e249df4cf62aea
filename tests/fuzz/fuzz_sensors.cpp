// libFuzzer target: a sensor file at each plant rate the shipped scenarios use; a file the loader
// accepts must configure the sensor suite, and a few of its steps must stay free of UB.
#include <array>

#include "fuzz_support.hpp"
#include "heli/config/sensors_yaml.hpp"
#include "heli/sensors/sensor_suite.hpp"

namespace {

constexpr std::array<double, 3> kBaseRatesHz{1000.0, 500.0, 100.0};
constexpr int kSteps = 8;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file =
      heli::fuzz::Scratch::instance().write("input", "sensors.yaml", data, size);
  for (double rate : kBaseRatesHz) {
    heli::fuzz::config_errors_only([&] {
      const heli::sensors::SensorConfig cfg = heli::config::load_sensor_config(file, rate);
      heli::sensors::SensorSuite suite;
      try {
        suite.configure(cfg, rate);
      } catch (const std::invalid_argument& e) {
        heli::fuzz::fail(
            (std::string("sensor file accepted by the loader, refused by configure: ") + e.what())
                .c_str());
      }
      heli::sensors::SensorTruth t;
      for (int k = 0; k < kSteps; ++k) {
        t.t_s = k / rate;
        (void)suite.update(t);
      }
    });
  }
  return 0;
}
