#pragma once
// The run inputs every microbenchmark starts from: the shipped paper scenario, so the timings
// are those of the configuration the project flies.
#include <string>

#include "heli/config/run_yaml.hpp"
#include "heli/sim/closed_loop.hpp"

namespace heli::bench {

inline run::RunInputs paper_inputs() {
  return config::load_run_inputs(std::string(HELI_DEPLOY_DIR) + "/scenarios/paper.yaml");
}

}  // namespace heli::bench
