#pragma once
// Loads a shipped scenario and runs it to the end in-process.
#include <string>

#include "heli/config/run_yaml.hpp"
#include "heli/sim/closed_loop.hpp"
#include "heli/sim/summary.hpp"

namespace heli::testing_support {

inline std::string scenario_path(const std::string& name) {
  return std::string(HELI_DEPLOY_DIR) + "/scenarios/" + name + ".yaml";
}

inline sim::RunSummary run_to_end(sim::ClosedLoop& loop, const run::RunInputs& inputs) {
  loop.configure(inputs);
  while (loop.step()) {
  }
  return sim::summarise(loop, 0.0);
}

inline sim::RunSummary run_scenario(const std::string& name, const std::string& preset = "") {
  sim::ClosedLoop loop;
  return run_to_end(loop, config::load_run_inputs(scenario_path(name), preset));
}

}  // namespace heli::testing_support
