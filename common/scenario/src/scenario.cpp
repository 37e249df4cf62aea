#include "heli/scenario/scenario.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace heli::scenario {

const char* to_string(DisturbanceKind kind) noexcept {
  return util::name_of(kDisturbanceKindNames, kind);
}

namespace {

[[noreturn]] void reject(const std::string& field, double value, const std::string& accepted) {
  std::ostringstream msg;
  msg.precision(10);  // std::to_string would print 1e-7 as 0.000000
  msg << field << ": got " << value << ", accepted: " << accepted;
  throw std::invalid_argument(msg.str());
}

bool divides(double base_hz, double rate_hz) {
  const double ratio = base_hz / rate_hz;
  return std::abs(ratio - std::round(ratio)) < 1e-9 * ratio;
}

}  // namespace

void validate(const Scenario& s) {
  // A day of simulated flight is far more than any scenario needs and bounds the recording.
  constexpr double kMaxDurationS = 86400.0;
  constexpr double kMaxRateHz = 100000.0;
  if (!(s.duration_s > 0.0 && s.duration_s <= kMaxDurationS)) {
    reject("duration_s", s.duration_s, "0 < duration_s <= 86400");
  }
  if (!(s.plant_rate_hz >= 10.0 && s.plant_rate_hz <= kMaxRateHz)) {
    reject("rates.plant_hz", s.plant_rate_hz, "10 to 100000");
  }
  // A run of no plant step has nothing to record or judge (the step count is
  // round(duration_s * plant_hz)); the relative slack keeps duration_s = 1 / plant_hz itself.
  constexpr double kStepSlack = 1e-9;
  if (s.duration_s * s.plant_rate_hz < 1.0 - kStepSlack) {
    std::ostringstream accepted;
    accepted.precision(10);
    accepted << "at least one plant step (1 / rates.plant_hz = " << 1.0 / s.plant_rate_hz
             << " s) up to 86400";
    reject("duration_s", s.duration_s, accepted.str());
  }
  if (!(s.controller_rate_hz > 0.0 && s.controller_rate_hz <= s.plant_rate_hz) ||
      !divides(s.plant_rate_hz, s.controller_rate_hz)) {
    reject("rates.controller_hz", s.controller_rate_hz,
           "a whole divisor of rates.plant_hz (" + std::to_string(s.plant_rate_hz) + ")");
  }
  if (!(s.record_rate_hz > 0.0 && s.record_rate_hz <= s.plant_rate_hz) ||
      !divides(s.plant_rate_hz, s.record_rate_hz)) {
    reject("rates.record_hz", s.record_rate_hz,
           "a whole divisor of rates.plant_hz (" + std::to_string(s.plant_rate_hz) + ")");
  }
  if (!(s.sensor_noise_scale >= 0.0 && s.sensor_noise_scale <= 100.0)) {
    reject("sensor_noise_scale", s.sensor_noise_scale, "0 to 100");
  }
  for (int i = 0; i < 3; ++i) {
    const double k = s.mismatch.inertia_scale[i];
    if (!(k >= 0.1 && k <= 10.0)) {
      reject("mismatch.inertia_scale[" + std::to_string(i) + "]", k, "0.1 to 10");
    }
  }
  if (!(s.mismatch.mass_scale >= 0.1 && s.mismatch.mass_scale <= 10.0)) {
    reject("mismatch.mass_scale", s.mismatch.mass_scale, "0.1 to 10");
  }
  if (!(s.mismatch.control_effectiveness_scale >= 0.1 &&
        s.mismatch.control_effectiveness_scale <= 10.0)) {
    reject("mismatch.control_effectiveness_scale", s.mismatch.control_effectiveness_scale,
           "0.1 to 10");
  }
  // Segments add up: the sum must also stay clear of the Euler singularity at pitch +-90 deg
  // (and of a roll the helicopter cannot hold). Checked at every change time and at every
  // sine's extremes, where a sum of steps, ramps, doublets and sines reaches its extremes.
  constexpr double kMaxSumRad = 80.0 * math::kRadPerDeg;
  for (int c = 0; c < kChannelCount; ++c) {
    const ChannelReference& ref = s.references[static_cast<std::size_t>(c)];
    const auto& segs = ref.segments;
    for (std::size_t i = 0; i < segs.size(); ++i) {
      validate(segs[i], kChannelNames[static_cast<std::size_t>(c)], i);
    }
    if (c == kYaw) continue;  // yaw wraps; any heading is fine
    std::vector<double> probes = ref.change_times();
    for (const auto& seg : segs) {
      if (seg.type != SignalType::kSine) continue;
      for (double k = 0.25; seg.period_s * k < seg.duration_s; k += 0.5) {
        probes.push_back(seg.t_start_s + seg.period_s * k);
      }
    }
    for (double t : probes) {
      const double v = ref.value(t);
      if (std::abs(v) > kMaxSumRad) {
        reject(std::string("references.") + kChannelNames[static_cast<std::size_t>(c)] +
                   " (sum of segments at t = " + std::to_string(t) + " s) [deg]",
               v * math::kDegPerRad, "-80 to 80");
      }
    }
  }
  for (std::size_t i = 0; i < s.disturbances.size(); ++i) {
    const auto& d = s.disturbances[i];
    const std::string where = "disturbances[" + std::to_string(i) + "].";
    if (!(std::isfinite(d.t_start_s) && d.t_start_s >= 0.0)) {
      reject(where + "t_start_s", d.t_start_s, "a finite time >= 0");
    }
    if (!(d.duration_s > 0.0)) reject(where + "duration_s", d.duration_s, "> 0 (or omitted)");
    if (!d.vector.allFinite()) reject(where + "vector", d.vector.norm(), "finite components");
    if (d.kind == DisturbanceKind::kDryden) {
      for (int k = 0; k < 3; ++k) {
        if (d.vector[k] < 0.0) {
          reject(where + "sigma_mps[" + std::to_string(k) + "]", d.vector[k], ">= 0 [m/s]");
        }
      }
    }
    if ((d.kind == DisturbanceKind::kGust1Cos || d.kind == DisturbanceKind::kDryden) &&
        !std::isfinite(d.duration_s)) {
      reject(where + "duration_s", d.duration_s, "a finite duration for gusts and turbulence");
    }
  }
  if (!(s.recovery_tolerance_rad > 0.0)) {
    reject("recovery_tolerance_deg", s.recovery_tolerance_rad * math::kDegPerRad, "> 0");
  }
}

}  // namespace heli::scenario
