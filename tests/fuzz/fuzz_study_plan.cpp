// libFuzzer target: a study file (study::load_plan), placed beside config/ and scenarios/ like
// deploy/study/ so that its relative references resolve.
#include "fuzz_support.hpp"
#include "heli/study/plan_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = heli::fuzz::Scratch::instance().write("study", "plan.yaml", data, size);
  heli::fuzz::config_errors_only([&] { (void)heli::study::load_plan(file); });
  return 0;
}
