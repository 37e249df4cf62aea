#include "heli/config/scenario_yaml.hpp"

#include <filesystem>
#include <limits>
#include <stdexcept>

#include "heli/config/yaml_reader.hpp"

namespace heli::config {
namespace {

namespace fs = std::filesystem;
using scenario::DisturbanceKind;
using scenario::SignalType;

std::string resolve(const YamlNode& node, const std::string& key, const fs::path& base) {
  const fs::path p = node.string(key);
  const fs::path full = p.is_absolute() ? p : (base / p);
  if (!fs::exists(full)) node.fail(key, "file '" + full.string() + "' does not exist");
  return fs::weakly_canonical(full).string();
}

math::Vec3 vec3(const YamlNode& node, const std::string& key) {
  const auto items = node.child(key).elements();
  if (items.size() != 3) {
    node.fail(key,
              "got a list of " + std::to_string(items.size()) + " numbers, accepted: [x, y, z]");
  }
  return {items[0].as_number(), items[1].as_number(), items[2].as_number()};
}

scenario::ReferenceSegment load_segment(const YamlNode& n) {
  n.expect_only({"type", "t_start_s", "amplitude_deg", "duration_s", "period_s"});
  scenario::ReferenceSegment s;
  s.type = n.choice("type", scenario::kSignalTypeNames);
  s.t_start_s = n.number("t_start_s");
  s.amplitude_rad = math::deg_to_rad(n.number("amplitude_deg"));
  if (s.type != SignalType::kStep) s.duration_s = n.number("duration_s");
  if (s.type == SignalType::kSine) s.period_s = n.number("period_s");
  return s;
}

scenario::DisturbanceSpec load_disturbance(const YamlNode& n) {
  n.expect_only({"type", "t_start_s", "duration_s", "torque_body_nm", "force_body_n",
                 "peak_ned_mps", "sigma_mps", "seed"});
  scenario::DisturbanceSpec d;
  d.kind = n.choice("type", scenario::kDisturbanceKindNames);
  d.t_start_s = n.number("t_start_s");
  d.duration_s = n.number_or("duration_s", std::numeric_limits<double>::infinity());
  switch (d.kind) {
    case DisturbanceKind::kTorque:
      d.vector = vec3(n, "torque_body_nm");
      break;
    case DisturbanceKind::kForce:
      d.vector = vec3(n, "force_body_n");
      break;
    case DisturbanceKind::kGust1Cos:
      d.vector = vec3(n, "peak_ned_mps");
      break;
    case DisturbanceKind::kDryden:
      d.vector = vec3(n, "sigma_mps");
      d.seed = static_cast<std::uint64_t>(n.integer_in_or("seed", 0, 1LL << 62, 1));
      break;
  }
  return d;
}

}  // namespace

scenario::Scenario load_scenario(const std::string& file) {
  const YamlNode root = YamlNode::load_file(file);
  const fs::path base = fs::path(file).parent_path();
  scenario::Scenario s;
  s.source_file = file;
  root.expect_only({"name", "description", "duration_s", "rates", "helicopter",
                    "nominal_helicopter", "sensors", "controller", "sensor_noise_scale",
                    "initial_yaw_deg", "mismatch", "references", "disturbances", "criteria",
                    "recovery_tolerance_deg"});
  s.name = root.string("name");
  s.description = root.string_or("description", "");
  s.duration_s = root.number("duration_s");
  if (root.has("rates")) {
    const YamlNode r = root.child("rates");
    r.expect_only({"plant_hz", "controller_hz", "record_hz"});
    s.plant_rate_hz = r.number_or("plant_hz", s.plant_rate_hz);
    s.controller_rate_hz = r.number_or("controller_hz", s.controller_rate_hz);
    s.record_rate_hz = r.number_or("record_hz", s.record_rate_hz);
  }
  s.helicopter_file = resolve(root, "helicopter", base);
  s.nominal_helicopter_file = root.has("nominal_helicopter")
                                  ? resolve(root, "nominal_helicopter", base)
                                  : s.helicopter_file;
  s.sensors_file = resolve(root, "sensors", base);
  s.controller_file = resolve(root, "controller", base);
  s.sensor_noise_scale = root.number_or("sensor_noise_scale", 1.0);
  s.initial_yaw_rad = math::deg_to_rad(root.number_in_or("initial_yaw_deg", -180.0, 180.0, 0.0));
  if (root.has("mismatch")) {
    const YamlNode m = root.child("mismatch");
    m.expect_only({"inertia_scale", "mass_scale", "control_effectiveness_scale"});
    if (m.has("inertia_scale")) {
      const YamlNode k = m.child("inertia_scale");
      s.mismatch.inertia_scale =
          k.is_sequence() ? vec3(m, "inertia_scale") : math::Vec3::Constant(k.as_number());
    }
    s.mismatch.mass_scale = m.number_or("mass_scale", 1.0);
    s.mismatch.control_effectiveness_scale = m.number_or("control_effectiveness_scale", 1.0);
  }
  if (root.has("references")) {
    const YamlNode refs = root.child("references");
    refs.expect_only({"roll", "pitch", "yaw"});
    for (int c = 0; c < scenario::kChannelCount; ++c) {
      const char* name = scenario::kChannelNames[static_cast<std::size_t>(c)];
      if (!refs.has(name)) continue;
      for (const YamlNode& seg : refs.child(name).elements()) {
        s.references[static_cast<std::size_t>(c)].segments.push_back(load_segment(seg));
      }
    }
  }
  if (root.has("disturbances")) {
    for (const YamlNode& d : root.child("disturbances").elements()) {
      s.disturbances.push_back(load_disturbance(d));
    }
  }
  if (root.has("criteria")) {
    for (const YamlNode& c : root.child("criteria").elements()) {
      c.expect_only({"channel", "metric", "max"});
      scenario::PassCriterion pc;
      pc.channel = c.choice("channel", {"roll", "pitch", "yaw"});
      pc.metric =
          c.choice("metric", {"rms_error_deg", "max_error_deg", "overshoot_pct", "rise_time_s",
                              "settling_time_s", "steady_state_error_deg", "eso_rms_error_deg",
                              "disturbance_peak_deg", "disturbance_recovery_s", "coupling_pct"});
      pc.max = c.number("max");
      s.criteria.push_back(pc);
    }
  }
  if (root.has("recovery_tolerance_deg")) {
    s.recovery_tolerance_rad = math::deg_to_rad(root.number("recovery_tolerance_deg"));
  }
  try {
    scenario::validate(s);
  } catch (const std::invalid_argument& e) {
    rethrow_with_file(file, e);
  }
  return s;
}

}  // namespace heli::config
