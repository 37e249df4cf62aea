#include "heli/report/mcap_recording.hpp"

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <utility>

namespace heli::report {
namespace {

constexpr const char* kAxes[] = {"roll", "pitch", "yaw"};
constexpr const char* kBodyAxes[] = {"p", "q", "r"};
constexpr const char* kInputs[] = {"collective", "lon_cyclic", "lat_cyclic", "pedal"};
constexpr const char* kTorqueAxes[] = {"x", "y", "z"};

/// One object-valued field of a message: its name (unit suffixed), its keys, where the row
/// holds its values (contiguous doubles), and what it is.
struct Group {
  const char* name;
  const char* const* keys;
  std::size_t size;
  const double* (*values)(const sim::Row&);
  const char* description;
};

struct Topic {
  const char* name;
  const char* schema_name;
  const char* description;
  std::initializer_list<Group> groups;
};

// Field names and units follow timeseries.csv's columns (report::csv_columns()).
const Topic kTopics[kRecordedTopics] = {
    {"heli/attitude_reference",
     "heli.AttitudeReference",
     "The commanded attitude: hover trim plus the scenario's reference.",
     {{"reference_rad", kAxes, 3, [](const sim::Row& r) { return r.reference.data(); },
       "ZYX Euler angles [rad]"}}},
    {"heli/plant_state",
     "heli.PlantState",
     "The true state of the plant (or of the hardware behind the plant contract).",
     {{"angle_rad", kAxes, 3, [](const sim::Row& r) { return r.angle.data(); },
       "ZYX Euler angles roll, pitch, yaw of the FRD body frame in NED [rad]"},
      {"euler_rate_radps", kAxes, 3, [](const sim::Row& r) { return r.euler_rate.data(); },
       "Euler-angle rates W(phi, theta) * omega [rad/s]"},
      {"body_rate_radps", kBodyAxes, 3, [](const sim::Row& r) { return r.body_rate.data(); },
       "body rates p, q, r about x, y, z [rad/s]"},
      {"servo_rad", kInputs, 4, [](const sim::Row& r) { return r.servo.data(); },
       "actual servo positions: collective and cyclic blade pitch, tail-rotor pitch [rad]"},
      {"disturbance_torque_nm", kTorqueAxes, 3,
       [](const sim::Row& r) { return r.disturbance_torque.data(); },
       "external torque applied, FRD body frame [N m]"}}},
    {"heli/sensor_sample",
     "heli.SensorSample",
     "What the controller was given: the AHRS attitude (noise, bias, delay as configured).",
     {{"measured_rad", kAxes, 3, [](const sim::Row& r) { return r.measured.data(); },
       "ZYX Euler angles [rad]"}}},
    {"heli/actuator_command",
     "heli.ActuatorCommand",
     "The controller's command u = G(x)^-1 U, before the servos.",
     {{"command_rad", kInputs, 4, [](const sim::Row& r) { return r.command.data(); },
       "collective and cyclic blade pitch, tail-rotor pitch [rad]"}}},
    {"heli/controller_telemetry",
     "heli.ControllerTelemetry",
     "The ADRC's internals per channel: tracking differentiator, extended state observer "
     "(z1, z2, z3) and the control law's U0 and U.",
     {{"ref_shaped_rad", kAxes, 3, [](const sim::Row& r) { return r.ref_shaped.data(); },
       "tracking differentiator output v1 [rad]"},
      {"ref_shaped_rate_radps", kAxes, 3,
       [](const sim::Row& r) { return r.ref_shaped_rate.data(); },
       "tracking differentiator output v2 [rad/s]"},
      {"angle_est_rad", kAxes, 3, [](const sim::Row& r) { return r.angle_est.data(); },
       "ESO z1 [rad]"},
      {"rate_est_radps", kAxes, 3, [](const sim::Row& r) { return r.rate_est.data(); },
       "ESO z2 [rad/s]"},
      {"disturbance_est_radps2", kAxes, 3,
       [](const sim::Row& r) { return r.disturbance_est.data(); },
       "ESO z3, the total disturbance [rad/s^2]"},
      {"u0_radps2", kAxes, 3, [](const sim::Row& r) { return r.u0.data(); },
       "nonlinear state-error feedback U0 [rad/s^2]"},
      {"u_radps2", kAxes, 3, [](const sim::Row& r) { return r.u.data(); },
       "U = clamp((U0 - z3) / b0) [rad/s^2]"}}},
};

const Topic& topic(RecordedTopic t) {
  return kTopics[static_cast<std::size_t>(t)];
}

/// Shortest text that reads back as the same double; null where JSON has no number.
void number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

}  // namespace

const char* topic_name(RecordedTopic t) noexcept {
  return topic(t).name;
}

std::string json_schema(RecordedTopic t) {
  const Topic& tp = topic(t);
  std::string s = "{\"$schema\":\"https://json-schema.org/draft/2020-12/schema\",\"title\":" +
                  quoted(tp.schema_name) + ",\"description\":" + quoted(tp.description) +
                  ",\"type\":\"object\",\"properties\":{\"t_s\":{\"type\":\"number\","
                  "\"description\":\"simulation time of the plant step [s]\"}";
  for (const Group& g : tp.groups) {
    s += "," + quoted(g.name) + ":{\"type\":\"object\",\"description\":" + quoted(g.description) +
         ",\"properties\":{";
    for (std::size_t i = 0; i < g.size; ++i) {
      s += (i > 0 ? "," : "") + quoted(g.keys[i]) + ":{\"type\":[\"number\",\"null\"]}";
    }
    s += "}}";
  }
  return s + "}}";
}

void format_message(RecordedTopic t, const sim::Row& r, std::string& out) {
  out.clear();
  out += "{\"t_s\":";
  number(out, r.t_s);
  for (const Group& g : topic(t).groups) {
    out += ",\"";
    out += g.name;
    out += "\":{";
    const double* v = g.values(r);
    for (std::size_t i = 0; i < g.size; ++i) {
      if (i > 0) out += ',';
      out += '"';
      out += g.keys[i];
      out += "\":";
      number(out, v[i]);
    }
    out += '}';
  }
  out += '}';
}

namespace {

/// kHeartbeatTopic's fields: name, JSON type, description.
struct HeartbeatField {
  const char* name;
  const char* type;
  const char* description;
};
const HeartbeatField kHeartbeatFields[] = {
    {"service", "string", "who sent it: plant, sensors, controller or supervisor"},
    {"state", "integer", "heli::dds::ServiceState (idl/heartbeat.idl)"},
    {"state_name", "string", "the state's name"},
    {"seq", "integer", "the sender's heartbeat counter"},
    {"sim_time_s", "number", "the sender's simulation time [s]"},
    {"taken_s", "number", "when the supervisor took it, since its first heartbeat [s]"},
    {"loop_count", "integer", "loop iterations of the sender"},
    {"deadline_missed", "integer", "deadline misses the sender counted"},
    {"rejected_inputs", "integer", "inputs the sender rejected (NaN, Inf, out of range, stale)"},
    {"seq_gaps", "integer", "sequence gaps on the sender's inputs"},
    {"period_p50_us", "number", "loop period median [us]"},
    {"period_p99_us", "number", "loop period 99th percentile [us]"},
    {"period_max_us", "number", "loop period maximum [us]"},
    {"latency_us", "number", "taken - published, steady clock of one host [us]"},
};

/// [s] -> [ns] since the run's start. Times here are finite and >= 0 (a step's time, a steady
/// clock's difference); anything else is stamped 0 rather than wrapped far into the future.
std::uint64_t to_ns(double s) {
  const double v = std::round(s * 1e9);
  return std::isfinite(v) && v > 0.0 ? static_cast<std::uint64_t>(v) : std::uint64_t{0};
}

void integer(std::string& out, std::uint64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace

std::string heartbeat_schema() {
  std::string s =
      "{\"$schema\":\"https://json-schema.org/draft/2020-12/schema\",\"title\":\"heli.Heartbeat\","
      "\"description\":\"A service's heartbeat as the supervisor took it (heartbeats.csv).\","
      "\"type\":\"object\",\"properties\":{";
  bool first = true;
  for (const HeartbeatField& f : kHeartbeatFields) {
    s += (first ? "" : ",") + quoted(f.name) + ":{\"type\":" +
         (std::string(f.type) == "number" ? std::string("[\"number\",\"null\"]") : quoted(f.type)) +
         ",\"description\":" + quoted(f.description) + "}";
    first = false;
  }
  return s + "}}";
}

void format_heartbeat(const HeartbeatRecord& h, std::string& out) {
  const auto key = [&out](const char* name) {
    out += ",\"";
    out += name;
    out += "\":";
  };
  out.clear();
  // Service and state names are the program's own identifiers: nothing to escape.
  out += "{\"service\":\"";
  out += h.service;
  out += '"';
  key("state");
  integer(out, h.state);
  key("state_name");
  out += '"';
  out += h.state_name;
  out += '"';
  key("seq");
  integer(out, h.seq);
  key("sim_time_s");
  number(out, h.sim_time_s);
  key("taken_s");
  number(out, h.taken_s);
  for (const auto& [name, v] : {std::pair<const char*, std::uint64_t>{"loop_count", h.loop_count},
                                {"deadline_missed", h.deadline_missed},
                                {"rejected_inputs", h.rejected_inputs},
                                {"seq_gaps", h.seq_gaps}}) {
    key(name);
    integer(out, v);
  }
  for (const auto& [name, v] : {std::pair<const char*, double>{"period_p50_us", h.period_p50_us},
                                {"period_p99_us", h.period_p99_us},
                                {"period_max_us", h.period_max_us},
                                {"latency_us", h.latency_us}}) {
    key(name);
    number(out, v);
  }
  out += '}';
}

McapRecording::McapRecording(const std::string& path, const McapMap& run_info, bool heartbeats)
    : writer_(path, McapWriter::Options{}) {
  for (std::size_t i = 0; i < kRecordedTopics; ++i) {
    const auto t = static_cast<RecordedTopic>(i);
    const std::uint16_t schema =
        writer_.add_schema(topic(t).schema_name, "jsonschema", json_schema(t));
    channels_[i] = writer_.add_channel(schema, topic(t).name, "json");
  }
  if (heartbeats) {
    heartbeat_channel_ =
        writer_.add_channel(writer_.add_schema("heli.Heartbeat", "jsonschema", heartbeat_schema()),
                            kHeartbeatTopic, "json");
  }
  if (!run_info.empty()) writer_.add_metadata("run", run_info);
  json_.reserve(2048);
}

void McapRecording::append(const HeartbeatRecord& h) {
  if (heartbeat_channel_ < 0) throw std::logic_error(path() + ": no heartbeat channel");
  format_heartbeat(h, json_);
  writer_.write(static_cast<std::uint16_t>(heartbeat_channel_), to_ns(h.sim_time_s),
                to_ns(h.taken_s), json_.data(), json_.size());
}

void McapRecording::append(const sim::Row& r) {
  const std::uint64_t t = to_ns(r.t_s);
  for (std::size_t i = 0; i < kRecordedTopics; ++i) {
    format_message(static_cast<RecordedTopic>(i), r, json_);
    writer_.write(channels_[i], t, t, json_.data(), json_.size());
  }
}

}  // namespace heli::report
