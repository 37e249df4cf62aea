#pragma once
// The clock of a run, computed once from its scenario: every role, the recorder and the
// supervisor count plant steps k = 0 .. total_steps with t_k = k * dt_s.
#include <cstdint>

#include "heli/scenario/scenario.hpp"

namespace heli::run {

struct RunTiming {
  double plant_rate_hz{1000.0};       ///< [Hz]
  double dt_s{0.001};                 ///< plant step 1 / plant_rate_hz [s]
  std::uint64_t total_steps{0};       ///< plant steps of the run: round(duration * rate) [-]
  std::uint64_t controller_every{1};  ///< plant steps per controller update [-]
  std::uint64_t record_every{1};      ///< plant steps per recorded row [-]
  double controller_dt_s{0.001};      ///< controller period h = dt_s * controller_every [s]

  /// Simulation time of plant step k [s]: k * dt_s (not k / rate: the two differ in the last
  /// bit, and every process must compute the same t_k for a lockstep run to equal heli-sim).
  double time_s(std::uint64_t k) const noexcept { return static_cast<double>(k) * dt_s; }
  bool controller_step(std::uint64_t k) const noexcept { return k % controller_every == 0; }
  bool record_step(std::uint64_t k) const noexcept { return k % record_every == 0; }
};

/// Validates the scenario (scenario::validate: rates that divide the plant rate, duration of at
/// least one step; throws std::invalid_argument naming the field) and derives its timing.
RunTiming make_timing(const scenario::Scenario& s);

}  // namespace heli::run
