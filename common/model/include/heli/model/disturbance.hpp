#pragma once
// Scenario disturbances, evaluated once per step outside the ODE (held constant over the step,
// which is what Plant::step expects of its Environment).
#include <cstdint>
#include <heli/model/state.hpp>
#include <limits>
#include <vector>

#include "heli/math/random.hpp"

namespace heli::model {

constexpr double kForever = std::numeric_limits<double>::infinity();

/// Body torque active on [t_start_s, t_start_s + duration_s): duration kForever = step,
/// finite = pulse.
struct TorqueStep {
  double t_start_s{0.0};
  double duration_s{kForever};
  Vec3 torque_body_nm{0, 0, 0};
};

/// Body force at the cg, same timing rule as TorqueStep.
struct ForceStep {
  double t_start_s{0.0};
  double duration_s{kForever};
  Vec3 force_body_n{0, 0, 0};
};

/// Discrete gust w(t) = A/2 (1 - cos(2 pi (t - t0)/T)) on [t0, t0 + T] (MIL-F-8785C 1-cos
/// shape): peak A at mid-time, zero outside.
struct OneMinusCosineGust {
  double t_start_s{0.0};
  double duration_s{1.0};
  Vec3 amplitude_ned_mps{0, 0, 0};
};

/// Continuous turbulence, MIL-F-8785C low-altitude Dryden model (also MIL-HDBK-1797):
///   L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2   [h, L in ft; 10 ft <= h <= 1000 ft]
///   H_u(s) = sigma_u sqrt(2 L_u/(pi V)) / (1 + (L_u/V) s)
///   H_v(s) = sigma_v sqrt(L_v/(pi V)) (1 + sqrt(3) (L_v/V) s) / (1 + (L_v/V) s)^2, H_w alike.
/// The spec's forms are frozen-field (Taylor) filters of the relative airspeed V; in hover V
/// -> 0 makes them degenerate (infinite correlation time), so a small reference airspeed such
/// as 1 m/s stands for the slow drift of the air mass past the helicopter. The along-wind (u),
/// lateral (v) and vertical (w) components are applied as north, east and down.
struct DrydenTurbulence {
  double t_start_s{0.0};
  double duration_s{kForever};
  double airspeed_mps{1.0};  ///< reference V for the filters [m/s], > 0
  double altitude_m{10.0};   ///< height above ground [m] (clamped to the spec's 10-1000 ft)
  Vec3 sigma_mps{0, 0, 0};   ///< intensities sigma_u, sigma_v, sigma_w [m/s]
  std::uint64_t seed{1};     ///< RNG seed: equal seeds give bit-identical sequences
};

struct DisturbanceConfig {
  std::vector<TorqueStep> torque_steps;
  std::vector<ForceStep> force_steps;
  std::vector<OneMinusCosineGust> gusts;
  std::vector<DrydenTurbulence> turbulence;
};

/// Throws std::invalid_argument naming e.g. "turbulence[0].airspeed_mps".
void validate(const DisturbanceConfig& c);

/// Dryden scale lengths [m] (u, v, w) for an altitude [m], MIL-F-8785C low altitude.
Vec3 dryden_scale_lengths_m(double altitude_m);

class DisturbanceSet {
 public:
  /// Validates and copies the configuration, preallocates the filter states (may allocate).
  void configure(const DisturbanceConfig& config);
  /// Filters and RNGs back to their seeded initial state.
  void reset();
  /// Sum of all active disturbances at t_s [s]; advances each active Dryden filter by dt_s [s]
  /// and returns its new output. Call once per step with increasing t_s. No allocation.
  Environment at(double t_s, double dt_s) noexcept;

 private:
  struct DrydenState {
    math::Rng rng;
    double u{0.0};             // along-wind output [m/s] (exact first-order update)
    double v_in[2]{0.0, 0.0};  // last two inputs of the lateral bilinear biquad
    double v_out[2]{0.0, 0.0};
    double w_in[2]{0.0, 0.0};
    double w_out[2]{0.0, 0.0};
  };
  Vec3 advance(const DrydenTurbulence& d, DrydenState& s, double dt_s) noexcept;

  DisturbanceConfig config_;
  std::vector<DrydenState> dryden_;
};

}  // namespace heli::model
