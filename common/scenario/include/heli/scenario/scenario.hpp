#pragma once
// A scenario: everything one closed-loop run asks for. Files are named, not embedded, so the
// same helicopter, sensor and controller files serve many scenarios.
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "heli/math/rotation.hpp"
#include "heli/scenario/reference.hpp"
#include "heli/util/enum_names.hpp"

namespace heli::scenario {

enum class DisturbanceKind {
  kTorque,    ///< body torque [N·m] for duration (infinite = step)
  kForce,     ///< body force [N] for duration
  kGust1Cos,  ///< 1-cosine wind gust, peak vector [m/s] in NED, over duration
  kDryden,    ///< Dryden turbulence, per-axis sigma [m/s], over duration
};

/// The names of the values (YAML, logs, CSV).
inline constexpr auto kDisturbanceKindNames =
    util::enum_names<DisturbanceKind>("torque", "force", "gust_1cos", "dryden");
const char* to_string(DisturbanceKind kind) noexcept;

struct DisturbanceSpec {
  DisturbanceKind kind{DisturbanceKind::kTorque};
  double t_start_s{0.0};
  double duration_s{std::numeric_limits<double>::infinity()};
  math::Vec3 vector{0.0, 0.0, 0.0};  ///< torque [N·m], force [N], gust peak or sigma [m/s]
  std::uint64_t seed{1};             ///< Dryden only
};

/// The controller's nominal model is built from its own helicopter file, then scaled: a value of
/// 1.3 means the controller believes the helicopter has 30 % more inertia than its file says.
struct NominalMismatch {
  math::Vec3 inertia_scale{1.0, 1.0, 1.0};  ///< per axis Ixx, Iyy, Izz [-]
  double mass_scale{1.0};                   ///< [-]
  double control_effectiveness_scale{1.0};  ///< scales the nominal control moments [-]
};

/// A bound on one metric of summary.json: `channel.metric <= max`. Checked after the run.
struct PassCriterion {
  std::string channel;  ///< roll, pitch, yaw
  std::string metric;   ///< a summary.json per-channel field, e.g. overshoot_pct
  double max{0.0};
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source_file;            ///< where it was loaded from (for messages)
  double duration_s{10.0};            ///< simulated time [s]
  double plant_rate_hz{1000.0};       ///< plant RK4 step rate [Hz]
  double controller_rate_hz{1000.0};  ///< ADRC rate [Hz]; divides the plant rate
  double record_rate_hz{1000.0};      ///< CSV rows per simulated second; divides the plant rate
  std::string helicopter_file;        ///< the true plant's parameters (absolute path after loading)
  std::string
      nominal_helicopter_file;  ///< the controller's own model (defaults to helicopter_file)
  std::string sensors_file;
  std::string controller_file;     ///< the ADRC preset
  double sensor_noise_scale{1.0};  ///< multiplies every noise std of the sensor file [-]
  double initial_yaw_rad{0.0};
  NominalMismatch mismatch;
  std::array<ChannelReference, kChannelCount> references{};
  std::vector<DisturbanceSpec> disturbances;
  std::vector<PassCriterion> criteria;
  /// Tolerance [rad] for "back within" in disturbance-rejection metrics (the 0.5 deg).
  double recovery_tolerance_rad{0.5 * math::kRadPerDeg};
};

/// Throws std::invalid_argument naming the field, the value and what is accepted.
void validate(const Scenario& s);

}  // namespace heli::scenario
