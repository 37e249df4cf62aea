// libFuzzer target: a scenario file and every file it names, as heli-sim and heli-launch load
// them (config::load_run_inputs: scenario, helicopter, nominal helicopter, sensors, controller).
#include "fuzz_support.hpp"
#include "heli/config/run_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file =
      heli::fuzz::Scratch::instance().write("input", "scenario.yaml", data, size);
  heli::fuzz::config_errors_only([&] { (void)heli::config::load_run_inputs(file); });
  return 0;
}
