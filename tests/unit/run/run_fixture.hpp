#pragma once
// The shipped paper scenario's inputs, the starting point each test changes one field of.
#include <string>

#include "heli/config/run_yaml.hpp"
#include "heli/run/run_inputs.hpp"

namespace heli::test {

inline run::RunInputs paper_inputs() {
  return config::load_run_inputs(std::string(HELI_DEPLOY_DIR) + "/scenarios/paper.yaml");
}

}  // namespace heli::test
