#include "heli/config/model_yaml.hpp"

#include <stdexcept>

#include "heli/config/yaml_reader.hpp"

namespace heli::config {
namespace {

constexpr auto kSpinNames =
    util::enum_names<model::SpinDirection>("ccw_from_above", "cw_from_above");

// Blade counts beyond this are not small helicopters; model::validate() has the same bound.
constexpr long long kMaxBladeCount = 8;

model::ChannelLimits read_channel(const YamlNode& n) {
  n.expect_only({"min_rad", "max_rad"});
  return model::ChannelLimits{n.number("min_rad"), n.number("max_rad")};
}

model::LiftingSurfaceParams read_surface(const YamlNode& n) {
  n.expect_only(
      {"area_m2", "lift_slope_per_rad", "stall_angle_rad", "arm_m", "height_m", "downwash_factor"});
  model::LiftingSurfaceParams s;
  s.area_m2 = n.number("area_m2");
  s.lift_slope_per_rad = n.number("lift_slope_per_rad");
  s.stall_angle_rad = n.number("stall_angle_rad");
  s.arm_m = n.number("arm_m");
  s.height_m = n.number("height_m");
  s.downwash_factor = n.number("downwash_factor");
  return s;
}

model::MainRotorParams read_main_rotor(const YamlNode& n) {
  n.expect_only({"radius_m", "speed_radps", "chord_m", "blade_count", "lift_slope_per_rad",
                 "profile_drag_coeff", "ct_max", "hub_height_m", "hub_stiffness_nm_per_rad",
                 "flap_time_constant_s", "a_lon_rad_per_rad", "a_lat_rad_per_rad",
                 "b_lat_rad_per_rad", "b_lon_rad_per_rad", "blowback_scale", "spin"});
  model::MainRotorParams m;
  m.radius_m = n.number("radius_m");
  m.speed_radps = n.number("speed_radps");
  m.chord_m = n.number("chord_m");
  m.blade_count = static_cast<int>(n.integer_in("blade_count", 1, kMaxBladeCount));
  m.lift_slope_per_rad = n.number("lift_slope_per_rad");
  m.profile_drag_coeff = n.number("profile_drag_coeff");
  m.ct_max = n.number("ct_max");
  m.hub_height_m = n.number("hub_height_m");
  m.hub_stiffness_nm_per_rad = n.number("hub_stiffness_nm_per_rad");
  m.flap_time_constant_s = n.number("flap_time_constant_s");
  m.a_lon_rad_per_rad = n.number("a_lon_rad_per_rad");
  m.a_lat_rad_per_rad = n.number("a_lat_rad_per_rad");
  m.b_lat_rad_per_rad = n.number("b_lat_rad_per_rad");
  m.b_lon_rad_per_rad = n.number("b_lon_rad_per_rad");
  m.blowback_scale = n.number("blowback_scale");
  m.spin = n.choice("spin", kSpinNames);
  return m;
}

model::TailRotorParams read_tail_rotor(const YamlNode& n) {
  n.expect_only({"radius_m", "gear_ratio", "chord_m", "blade_count", "lift_slope_per_rad", "ct_max",
                 "arm_m", "height_m"});
  model::TailRotorParams t;
  t.radius_m = n.number("radius_m");
  t.gear_ratio = n.number("gear_ratio");
  t.chord_m = n.number("chord_m");
  t.blade_count = static_cast<int>(n.integer_in("blade_count", 1, kMaxBladeCount));
  t.lift_slope_per_rad = n.number("lift_slope_per_rad");
  t.ct_max = n.number("ct_max");
  t.arm_m = n.number("arm_m");
  t.height_m = n.number("height_m");
  return t;
}

}  // namespace

model::HelicopterParams load_helicopter_params(const std::string& file) {
  const YamlNode root = YamlNode::load_file(file);
  root.expect_only({"mass_kg", "inertia_kgm2", "gravity_mps2", "air_density_kgpm3", "main_rotor",
                    "tail_rotor", "fuselage", "fin", "stabiliser", "servo", "limits",
                    "aero_enabled", "gravity_enabled"});
  model::HelicopterParams p;
  p.mass_kg = root.number("mass_kg");
  const YamlNode inertia = root.child("inertia_kgm2");
  inertia.expect_only({"xx", "yy", "zz"});
  p.inertia_kgm2 = model::Vec3(inertia.number("xx"), inertia.number("yy"), inertia.number("zz"));
  p.gravity_mps2 = root.number("gravity_mps2");
  p.air_density_kgpm3 = root.number("air_density_kgpm3");
  p.main_rotor = read_main_rotor(root.child("main_rotor"));
  p.tail_rotor = read_tail_rotor(root.child("tail_rotor"));

  const YamlNode fus = root.child("fuselage");
  fus.expect_only({"drag_area_x_m2", "drag_area_y_m2", "drag_area_z_m2"});
  p.fuselage.drag_area_x_m2 = fus.number("drag_area_x_m2");
  p.fuselage.drag_area_y_m2 = fus.number("drag_area_y_m2");
  p.fuselage.drag_area_z_m2 = fus.number("drag_area_z_m2");

  p.fin = read_surface(root.child("fin"));
  p.stabiliser = read_surface(root.child("stabiliser"));

  const YamlNode servo = root.child("servo");
  servo.expect_only({"time_constant_s", "rate_limit_radps"});
  p.servo.time_constant_s = servo.number("time_constant_s");
  p.servo.rate_limit_radps = servo.number("rate_limit_radps");

  const YamlNode lim = root.child("limits");
  lim.expect_only({"collective", "lon_cyclic", "lat_cyclic", "pedal"});
  p.limits.collective = read_channel(lim.child("collective"));
  p.limits.lon_cyclic = read_channel(lim.child("lon_cyclic"));
  p.limits.lat_cyclic = read_channel(lim.child("lat_cyclic"));
  p.limits.pedal = read_channel(lim.child("pedal"));

  p.aero_enabled = root.boolean_or("aero_enabled", true);
  p.gravity_enabled = root.boolean_or("gravity_enabled", true);

  try {
    model::validate(p);
  } catch (const std::invalid_argument& e) {
    rethrow_with_file(file, e);
  }
  return p;
}

}  // namespace heli::config
