#pragma once
// Loader of a study file (deploy/study/*.yaml). Layout:
//
//   name: default
//   description: ...
//   seed: 1                  # base seed; run i of every cell uses the same derived seed
//   runs_per_cell: 50        # Monte Carlo runs of a cell with anything random in it (>= 1)
//   controllers: [tuned, ladrc, pid, paper]   # preset names (deploy/config/controller/) or files
//   cells:
//     - {name: paper_test, group: tracking, scenario: ../scenarios/paper.yaml}
//     - {group: noise, scenario: ..., change: noise_scale, values: [0, 1, 3]}
//     - {group: mc, scenario: ..., change: random_mismatch, value: 0.3, controllers: [tuned, pid]}
//
// A cell with `values` becomes one cell per value, named <group>_<value>. `change` is one of
// noise_scale, sensor_delay_ms, inertia_scale, mass_scale, cyclic_travel_scale,
// random_mismatch (study::Change); `controllers` (optional) limits the cell to those labels.
// Paths are relative to the study file. Errors name the file, the field, the value and what is
// accepted (heli::config::ConfigError).
#include <string>

#include "heli/study/study.hpp"

namespace heli::study {

StudyPlan load_plan(const std::string& file);

}  // namespace heli::study
