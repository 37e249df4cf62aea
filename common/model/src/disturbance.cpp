#include "heli/model/disturbance.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace heli::model {
namespace {

using math::kPi;

constexpr double kMetresPerFoot = 0.3048;
// MIL-F-8785C low-altitude model validity: 10 ft <= h <= 1000 ft.
constexpr double kDrydenMinAltitudeFt = 10.0;
constexpr double kDrydenMaxAltitudeFt = 1000.0;
// Continuous white noise of two-sided PSD pi drives the spec's H(s) to output variance sigma^2
// (sigma^2 = (1/2pi) int |H|^2 S dw); sampled at dt it is a sequence of variance pi/dt.
constexpr double kWhiteNoisePsd = kPi;

[[noreturn]] void reject(const std::string& field, double value, const std::string& accepted) {
  std::ostringstream msg;
  msg << field << ": got " << value << ", accepted: " << accepted;
  throw std::invalid_argument(msg.str());
}

void check_timing(const std::string& f, double t_start, double duration) {
  if (!std::isfinite(t_start) || t_start < 0.0) reject(f + ".t_start_s", t_start, ">= 0, finite");
  if (std::isnan(duration) || !(duration > 0.0)) {
    reject(f + ".duration_s", duration, "> 0 (infinity = until the end)");
  }
}

void check_vec(const std::string& f, const Vec3& v) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v(i))) reject(f + "[" + std::to_string(i) + "]", v(i), "a finite number");
  }
}

bool active(double t, double t_start, double duration) {
  return t >= t_start && (t - t_start) < duration;
}

std::string indexed(const char* name, std::size_t i) {
  return std::string(name) + "[" + std::to_string(i) + "]";
}

// Bilinear (Tustin) discretisation of K (1 + b s) / (1 + T s)^2, one step of direct form I.
double biquad_step(double k, double b, double t, double dt, double in, double* in_hist,
                   double* out_hist) noexcept {
  const double c = 2.0 / dt;
  const double bc = b * c, tc = t * c;
  const double a0 = (1.0 + tc) * (1.0 + tc);
  const double a1 = 2.0 * (1.0 + tc) * (1.0 - tc);
  const double a2 = (1.0 - tc) * (1.0 - tc);
  const double y = (k * ((1.0 + bc) * in + 2.0 * in_hist[0] + (1.0 - bc) * in_hist[1]) -
                    a1 * out_hist[0] - a2 * out_hist[1]) /
                   a0;
  in_hist[1] = in_hist[0];
  in_hist[0] = in;
  out_hist[1] = out_hist[0];
  out_hist[0] = y;
  return y;
}

}  // namespace

void validate(const DisturbanceConfig& c) {
  for (std::size_t i = 0; i < c.torque_steps.size(); ++i) {
    const std::string f = indexed("torque_steps", i);
    check_timing(f, c.torque_steps[i].t_start_s, c.torque_steps[i].duration_s);
    check_vec(f + ".torque_body_nm", c.torque_steps[i].torque_body_nm);
  }
  for (std::size_t i = 0; i < c.force_steps.size(); ++i) {
    const std::string f = indexed("force_steps", i);
    check_timing(f, c.force_steps[i].t_start_s, c.force_steps[i].duration_s);
    check_vec(f + ".force_body_n", c.force_steps[i].force_body_n);
  }
  for (std::size_t i = 0; i < c.gusts.size(); ++i) {
    const std::string f = indexed("gusts", i);
    check_timing(f, c.gusts[i].t_start_s, c.gusts[i].duration_s);
    if (!std::isfinite(c.gusts[i].duration_s)) {
      reject(f + ".duration_s", c.gusts[i].duration_s, "> 0 and finite");
    }
    check_vec(f + ".amplitude_ned_mps", c.gusts[i].amplitude_ned_mps);
  }
  for (std::size_t i = 0; i < c.turbulence.size(); ++i) {
    const std::string f = indexed("turbulence", i);
    const DrydenTurbulence& d = c.turbulence[i];
    check_timing(f, d.t_start_s, d.duration_s);
    if (!std::isfinite(d.airspeed_mps) || !(d.airspeed_mps > 0.0)) {
      reject(f + ".airspeed_mps", d.airspeed_mps, "> 0, finite");
    }
    if (!std::isfinite(d.altitude_m) || d.altitude_m < 0.0) {
      reject(f + ".altitude_m", d.altitude_m, ">= 0, finite");
    }
    check_vec(f + ".sigma_mps", d.sigma_mps);
    for (int k = 0; k < 3; ++k) {
      if (d.sigma_mps(k) < 0.0) {
        reject(f + ".sigma_mps[" + std::to_string(k) + "]", d.sigma_mps(k), ">= 0");
      }
    }
  }
}

Vec3 dryden_scale_lengths_m(double altitude_m) {
  const double h_ft =
      std::clamp(altitude_m / kMetresPerFoot, kDrydenMinAltitudeFt, kDrydenMaxAltitudeFt);
  const double l_uv_ft = h_ft / std::pow(0.177 + 0.000823 * h_ft, 1.2);
  return Vec3(l_uv_ft, l_uv_ft, h_ft) * kMetresPerFoot;
}

void DisturbanceSet::configure(const DisturbanceConfig& config) {
  validate(config);
  config_ = config;
  dryden_.assign(config_.turbulence.size(), DrydenState{});
  reset();
}

void DisturbanceSet::reset() {
  for (std::size_t i = 0; i < dryden_.size(); ++i) {
    dryden_[i] = DrydenState{};
    dryden_[i].rng.seed(config_.turbulence[i].seed);
  }
}

Vec3 DisturbanceSet::advance(const DrydenTurbulence& d, DrydenState& s, double dt_s) noexcept {
  const Vec3 len = dryden_scale_lengths_m(d.altitude_m);
  const double speed = d.airspeed_mps;
  // u: first-order Gauss-Markov, discretised exactly: x+ = a x + sigma sqrt(1 - a^2) n.
  const double a = std::exp(-speed * dt_s / len.x());
  s.u = a * s.u + d.sigma_mps.x() * std::sqrt(1.0 - a * a) * s.rng.normal();
  // v, w: second-order spec filters, bilinear, fed with sampled white noise of PSD pi.
  const double noise_scale = std::sqrt(kWhiteNoisePsd / dt_s);
  const double tv = len.y() / speed, tw = len.z() / speed;
  const double kv = d.sigma_mps.y() * std::sqrt(len.y() / (kPi * speed));
  const double kw = d.sigma_mps.z() * std::sqrt(len.z() / (kPi * speed));
  const double root3 = std::sqrt(3.0);
  const double v =
      biquad_step(kv, root3 * tv, tv, dt_s, noise_scale * s.rng.normal(), s.v_in, s.v_out);
  const double w =
      biquad_step(kw, root3 * tw, tw, dt_s, noise_scale * s.rng.normal(), s.w_in, s.w_out);
  return Vec3(s.u, v, w);
}

Environment DisturbanceSet::at(double t_s, double dt_s) noexcept {
  Environment env;
  for (const TorqueStep& s : config_.torque_steps) {
    if (active(t_s, s.t_start_s, s.duration_s)) env.torque_body_nm += s.torque_body_nm;
  }
  for (const ForceStep& s : config_.force_steps) {
    if (active(t_s, s.t_start_s, s.duration_s)) env.force_body_n += s.force_body_n;
  }
  for (const OneMinusCosineGust& g : config_.gusts) {
    if (t_s >= g.t_start_s && t_s <= g.t_start_s + g.duration_s) {
      const double phase = 2.0 * kPi * (t_s - g.t_start_s) / g.duration_s;
      env.wind_ned_mps += 0.5 * (1.0 - std::cos(phase)) * g.amplitude_ned_mps;
    }
  }
  for (std::size_t i = 0; i < dryden_.size(); ++i) {
    const DrydenTurbulence& d = config_.turbulence[i];
    if (active(t_s, d.t_start_s, d.duration_s)) env.wind_ned_mps += advance(d, dryden_[i], dt_s);
  }
  return env;
}

}  // namespace heli::model
