// libFuzzer target: a helicopter file, read both as the nonlinear plant's parameters
// (config::load_helicopter_params) and as the linear hover model (load_linear_hover_params).
#include "fuzz_support.hpp"
#include "heli/config/linear_hover_yaml.hpp"
#include "heli/config/model_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file =
      heli::fuzz::Scratch::instance().write("input", "helicopter.yaml", data, size);
  heli::fuzz::config_errors_only([&] { (void)heli::config::load_helicopter_params(file); });
  heli::fuzz::config_errors_only([&] { (void)heli::config::load_linear_hover_params(file); });
  return 0;
}
