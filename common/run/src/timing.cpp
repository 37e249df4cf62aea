#include "heli/run/timing.hpp"

#include <cmath>

namespace heli::run {

RunTiming make_timing(const scenario::Scenario& s) {
  scenario::validate(s);  // the ratios below are whole numbers from here on
  RunTiming t;
  t.plant_rate_hz = s.plant_rate_hz;
  t.dt_s = 1.0 / s.plant_rate_hz;
  t.total_steps = static_cast<std::uint64_t>(std::llround(s.duration_s * s.plant_rate_hz));
  t.controller_every =
      static_cast<std::uint64_t>(std::llround(s.plant_rate_hz / s.controller_rate_hz));
  t.record_every = static_cast<std::uint64_t>(std::llround(s.plant_rate_hz / s.record_rate_hz));
  t.controller_dt_s = t.dt_s * static_cast<double>(t.controller_every);
  return t;
}

}  // namespace heli::run
