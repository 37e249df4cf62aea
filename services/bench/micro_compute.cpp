// Microbenchmarks of one step of each compute part, on the shipped configuration.
// Run: build/bin/heli-microbench   (add --benchmark_repetitions=5 for spread)
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "heli/model/dynamics.hpp"
#include "heli/sim/closed_loop.hpp"
#include "micro_inputs.hpp"

namespace {

using heli::bench::paper_inputs;

void BM_AdrcThreeChannelStep(benchmark::State& state) {
  const heli::run::RunInputs in = paper_inputs();
  const heli::control::NominalModel nominal =
      heli::run::make_nominal_model(in.nominal, in.scenario.mismatch);
  heli::control::ThreeChannelAdrc adrc;
  adrc.configure(in.controller.adrc, nominal, heli::run::input_limits(in.nominal));
  adrc.reset(heli::math::Euler{});
  // Measurements from a precomputed table (a slow oscillation that keeps fhan and the ESO in
  // their nonlinear ranges), so the loop times the controller, not std::sin.
  constexpr std::size_t kTable = 4096;
  std::vector<heli::math::Euler> measured(kTable);
  for (std::size_t i = 0; i < kTable; ++i) {
    const double t = 1e-3 * static_cast<double>(i);
    measured[i] = {0.01 * std::sin(t), 0.01 * std::cos(t), 0.0};
  }
  heli::control::ControllerInput input;
  input.dt_s = in.controller.h_s();
  input.reference.roll_rad = 0.1;
  std::size_t i = 0;
  for (auto _ : state) {
    input.measured = measured[i];
    i = (i + 1) % kTable;
    benchmark::DoNotOptimize(adrc.update(input));
  }
}
BENCHMARK(BM_AdrcThreeChannelStep);

void BM_PlantRk4Step(benchmark::State& state) {
  const heli::run::RunInputs in = paper_inputs();
  const heli::model::TrimResult trim = heli::model::trim_hover(in.plant);
  heli::model::Plant plant;
  plant.configure(in.plant);
  plant.reset(trim.state);
  heli::model::ActuatorCommand cmd = trim.command;
  const heli::model::Environment env{};
  for (auto _ : state) {
    cmd.lat_cyclic_rad = trim.command.lat_cyclic_rad + 1e-4;
    plant.step(cmd, env, 1e-3);
    benchmark::DoNotOptimize(plant.state());
  }
}
BENCHMARK(BM_PlantRk4Step);

void BM_PlantDerivative(benchmark::State& state) {
  const heli::run::RunInputs in = paper_inputs();
  const heli::model::TrimResult trim = heli::model::trim_hover(in.plant);
  const heli::model::Environment env{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(heli::model::derivative(in.plant, trim.state, trim.command, env));
  }
}
BENCHMARK(BM_PlantDerivative);

void BM_SensorSuiteStep(benchmark::State& state) {
  const heli::run::RunInputs in = paper_inputs();
  heli::sensors::SensorSuite suite;
  suite.configure(in.sensors, in.scenario.plant_rate_hz);
  suite.reset();
  heli::sensors::SensorTruth truth{};
  for (auto _ : state) {
    truth.t_s += 1e-3;
    benchmark::DoNotOptimize(suite.update(truth));
  }
}
BENCHMARK(BM_SensorSuiteStep);

// The whole paper scenario in-process; reports the real-time factor (target >= 200x).
void BM_PaperScenario(benchmark::State& state) {
  const heli::run::RunInputs in = paper_inputs();
  heli::sim::ClosedLoop loop;
  double sim_s = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    loop.configure(in);
    state.ResumeTiming();
    while (loop.step()) {
    }
    sim_s += in.scenario.duration_s;
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PaperScenario)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
