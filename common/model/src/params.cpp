#include "heli/model/params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace heli::model {
namespace {

[[noreturn]] void reject(const std::string& field, double value, const std::string& accepted) {
  std::ostringstream msg;
  msg << field << ": got " << value << ", accepted: " << accepted;
  throw std::invalid_argument(msg.str());
}

void finite(const std::string& field, double v) {
  if (!std::isfinite(v)) reject(field, v, "a finite number");
}

void positive(const std::string& field, double v) {
  finite(field, v);
  if (!(v > 0.0)) reject(field, v, "> 0");
}

void non_negative(const std::string& field, double v) {
  finite(field, v);
  if (!(v >= 0.0)) reject(field, v, ">= 0");
}

void in_range(const std::string& field, double v, double lo, double hi) {
  finite(field, v);
  if (!(v >= lo && v <= hi)) {
    std::ostringstream acc;
    acc << "[" << lo << ", " << hi << "]";
    reject(field, v, acc.str());
  }
}

void validate_limits(const std::string& field, const ChannelLimits& c) {
  // Blade pitch beyond +-45 deg is outside any rotor model here (and a units mistake).
  constexpr double kMaxPitchRad = 0.7853981633974483;
  in_range(field + ".min_rad", c.min_rad, -kMaxPitchRad, kMaxPitchRad);
  in_range(field + ".max_rad", c.max_rad, -kMaxPitchRad, kMaxPitchRad);
  if (!(c.max_rad > c.min_rad)) {
    std::ostringstream acc;
    acc << "> min_rad (" << c.min_rad << ")";
    reject(field + ".max_rad", c.max_rad, acc.str());
  }
}

void validate_surface(const std::string& f, const LiftingSurfaceParams& s) {
  non_negative(f + ".area_m2", s.area_m2);
  non_negative(f + ".lift_slope_per_rad", s.lift_slope_per_rad);
  in_range(f + ".stall_angle_rad", s.stall_angle_rad, 0.01, 1.5);
  finite(f + ".arm_m", s.arm_m);
  finite(f + ".height_m", s.height_m);
  in_range(f + ".downwash_factor", s.downwash_factor, 0.0, 2.0);
}

}  // namespace

void validate(const HelicopterParams& p) {
  positive("mass_kg", p.mass_kg);
  positive("inertia_kgm2.xx", p.inertia_kgm2.x());
  positive("inertia_kgm2.yy", p.inertia_kgm2.y());
  positive("inertia_kgm2.zz", p.inertia_kgm2.z());
  non_negative("gravity_mps2", p.gravity_mps2);
  positive("air_density_kgpm3", p.air_density_kgpm3);

  const MainRotorParams& m = p.main_rotor;
  positive("main_rotor.radius_m", m.radius_m);
  positive("main_rotor.speed_radps", m.speed_radps);
  positive("main_rotor.chord_m", m.chord_m);
  if (m.blade_count < 1 || m.blade_count > 8) {
    reject("main_rotor.blade_count", m.blade_count, "an integer in [1, 8]");
  }
  positive("main_rotor.lift_slope_per_rad", m.lift_slope_per_rad);
  non_negative("main_rotor.profile_drag_coeff", m.profile_drag_coeff);
  in_range("main_rotor.ct_max", m.ct_max, 1e-6, 0.1);
  finite("main_rotor.hub_height_m", m.hub_height_m);
  non_negative("main_rotor.hub_stiffness_nm_per_rad", m.hub_stiffness_nm_per_rad);
  positive("main_rotor.flap_time_constant_s", m.flap_time_constant_s);
  finite("main_rotor.a_lon_rad_per_rad", m.a_lon_rad_per_rad);
  finite("main_rotor.a_lat_rad_per_rad", m.a_lat_rad_per_rad);
  finite("main_rotor.b_lat_rad_per_rad", m.b_lat_rad_per_rad);
  finite("main_rotor.b_lon_rad_per_rad", m.b_lon_rad_per_rad);
  // The cyclics must be able to tilt the disc both ways: [a1s, b1s] = K [lon, lat] needs an
  // invertible K, or no cyclic reaches some tip-path-plane tilt (and G of eq 24 is singular).
  constexpr double kMinCyclicGainDet = 1e-6;  // [rad^2/rad^2], far below the X-Cell's 17.6
  const double det =
      m.a_lon_rad_per_rad * m.b_lat_rad_per_rad - m.a_lat_rad_per_rad * m.b_lon_rad_per_rad;
  if (!(std::fabs(det) > kMinCyclicGainDet)) {
    reject("main_rotor.a_lon_rad_per_rad", m.a_lon_rad_per_rad,
           "cyclic gains with A_lon*B_lat - A_lat*B_lon away from 0 (got " + std::to_string(det) +
               ": the cyclic gain matrix is singular)");
  }
  non_negative("main_rotor.blowback_scale", m.blowback_scale);

  const TailRotorParams& t = p.tail_rotor;
  positive("tail_rotor.radius_m", t.radius_m);
  positive("tail_rotor.gear_ratio", t.gear_ratio);
  positive("tail_rotor.chord_m", t.chord_m);
  if (t.blade_count < 1 || t.blade_count > 8) {
    reject("tail_rotor.blade_count", t.blade_count, "an integer in [1, 8]");
  }
  positive("tail_rotor.lift_slope_per_rad", t.lift_slope_per_rad);
  in_range("tail_rotor.ct_max", t.ct_max, 1e-6, 0.5);
  positive("tail_rotor.arm_m", t.arm_m);
  finite("tail_rotor.height_m", t.height_m);

  non_negative("fuselage.drag_area_x_m2", p.fuselage.drag_area_x_m2);
  non_negative("fuselage.drag_area_y_m2", p.fuselage.drag_area_y_m2);
  non_negative("fuselage.drag_area_z_m2", p.fuselage.drag_area_z_m2);
  validate_surface("fin", p.fin);
  validate_surface("stabiliser", p.stabiliser);

  positive("servo.time_constant_s", p.servo.time_constant_s);
  positive("servo.rate_limit_radps", p.servo.rate_limit_radps);

  validate_limits("limits.collective", p.limits.collective);
  validate_limits("limits.lon_cyclic", p.limits.lon_cyclic);
  validate_limits("limits.lat_cyclic", p.limits.lat_cyclic);
  validate_limits("limits.pedal", p.limits.pedal);
}

HelicopterParams xcell60_params() {
  // The struct defaults are the X-Cell 60 set; their sources are listed in
  // deploy/config/helicopter/xcell60.yaml, which must stay equal to this (a test checks it).
  return HelicopterParams{};
}

HelicopterParams scaled(const HelicopterParams& p, double inertia_scale, double mass_scale) {
  positive("inertia_scale", inertia_scale);
  positive("mass_scale", mass_scale);
  HelicopterParams out = p;
  out.inertia_kgm2 *= inertia_scale;
  out.mass_kg *= mass_scale;
  return out;
}

bool operator==(const ChannelLimits& a, const ChannelLimits& b) {
  return a.min_rad == b.min_rad && a.max_rad == b.max_rad;
}

bool operator==(const MainRotorParams& a, const MainRotorParams& b) {
  return a.radius_m == b.radius_m && a.speed_radps == b.speed_radps && a.chord_m == b.chord_m &&
         a.blade_count == b.blade_count && a.lift_slope_per_rad == b.lift_slope_per_rad &&
         a.profile_drag_coeff == b.profile_drag_coeff && a.ct_max == b.ct_max &&
         a.hub_height_m == b.hub_height_m &&
         a.hub_stiffness_nm_per_rad == b.hub_stiffness_nm_per_rad &&
         a.flap_time_constant_s == b.flap_time_constant_s &&
         a.a_lon_rad_per_rad == b.a_lon_rad_per_rad && a.a_lat_rad_per_rad == b.a_lat_rad_per_rad &&
         a.b_lat_rad_per_rad == b.b_lat_rad_per_rad && a.b_lon_rad_per_rad == b.b_lon_rad_per_rad &&
         a.blowback_scale == b.blowback_scale && a.spin == b.spin;
}

bool operator==(const TailRotorParams& a, const TailRotorParams& b) {
  return a.radius_m == b.radius_m && a.gear_ratio == b.gear_ratio && a.chord_m == b.chord_m &&
         a.blade_count == b.blade_count && a.lift_slope_per_rad == b.lift_slope_per_rad &&
         a.ct_max == b.ct_max && a.arm_m == b.arm_m && a.height_m == b.height_m;
}

bool operator==(const FuselageParams& a, const FuselageParams& b) {
  return a.drag_area_x_m2 == b.drag_area_x_m2 && a.drag_area_y_m2 == b.drag_area_y_m2 &&
         a.drag_area_z_m2 == b.drag_area_z_m2;
}

bool operator==(const LiftingSurfaceParams& a, const LiftingSurfaceParams& b) {
  return a.area_m2 == b.area_m2 && a.lift_slope_per_rad == b.lift_slope_per_rad &&
         a.stall_angle_rad == b.stall_angle_rad && a.arm_m == b.arm_m && a.height_m == b.height_m &&
         a.downwash_factor == b.downwash_factor;
}

bool operator==(const ServoParams& a, const ServoParams& b) {
  return a.time_constant_s == b.time_constant_s && a.rate_limit_radps == b.rate_limit_radps;
}

bool operator==(const ControlLimits& a, const ControlLimits& b) {
  return a.collective == b.collective && a.lon_cyclic == b.lon_cyclic &&
         a.lat_cyclic == b.lat_cyclic && a.pedal == b.pedal;
}

bool operator==(const HelicopterParams& a, const HelicopterParams& b) {
  return a.mass_kg == b.mass_kg && a.inertia_kgm2 == b.inertia_kgm2 &&
         a.gravity_mps2 == b.gravity_mps2 && a.air_density_kgpm3 == b.air_density_kgpm3 &&
         a.main_rotor == b.main_rotor && a.tail_rotor == b.tail_rotor && a.fuselage == b.fuselage &&
         a.fin == b.fin && a.stabiliser == b.stabiliser && a.servo == b.servo &&
         a.limits == b.limits && a.aero_enabled == b.aero_enabled &&
         a.gravity_enabled == b.gravity_enabled;
}

}  // namespace heli::model
