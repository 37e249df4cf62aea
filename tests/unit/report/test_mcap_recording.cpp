// unit.report.mcap_recording: each recorded topic's JSON message holds the row's values under
// the names its schema declares, and nothing a JSON parser would refuse.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>

#include "heli/report/mcap_recording.hpp"

namespace heli::report {
namespace {

using nlohmann::json;

/// A row whose every value is distinct: 1.25 * (its place in the row + 1).
sim::Row numbered_row() {
  sim::Row r;
  double v = 1.25;
  r.t_s = 0.125;
  for (sim::Vec3a* a : {&r.reference, &r.ref_shaped, &r.ref_shaped_rate, &r.angle, &r.euler_rate,
                        &r.body_rate, &r.measured, &r.angle_est, &r.rate_est, &r.disturbance_est,
                        &r.u0, &r.u, &r.disturbance_torque}) {
    for (double& x : *a) x = (v += 1.25);
  }
  for (double& x : r.command) x = (v += 1.25);
  for (double& x : r.servo) x = (v += 1.25);
  return r;
}

RecordedTopic topic_at(std::size_t i) {
  return static_cast<RecordedTopic>(i);
}

TEST(McapRecording, GivenARow_WhenFormatted_ThenEveryTopicCarriesItsValuesByName) {
  // GIVEN a row of distinct values
  const sim::Row r = numbered_row();
  std::string s;
  // WHEN the plant state and the telemetry are formatted
  format_message(RecordedTopic::kPlantState, r, s);
  const json plant = json::parse(s);
  format_message(RecordedTopic::kTelemetry, r, s);
  const json tel = json::parse(s);
  format_message(RecordedTopic::kActuatorCommand, r, s);
  const json cmd = json::parse(s);
  // THEN each field holds the row member of its name, exactly (shortest round-trip text)
  EXPECT_EQ(plant["t_s"].get<double>(), 0.125);
  EXPECT_EQ(plant["angle_rad"]["pitch"].get<double>(), r.angle[1]);
  EXPECT_EQ(plant["body_rate_radps"]["r"].get<double>(), r.body_rate[2]);
  EXPECT_EQ(plant["servo_rad"]["lat_cyclic"].get<double>(), r.servo[2]);
  EXPECT_EQ(plant["disturbance_torque_nm"]["x"].get<double>(), r.disturbance_torque[0]);
  EXPECT_EQ(tel["disturbance_est_radps2"]["yaw"].get<double>(), r.disturbance_est[2]);
  EXPECT_EQ(tel["ref_shaped_rate_radps"]["roll"].get<double>(), r.ref_shaped_rate[0]);
  EXPECT_EQ(tel["u_radps2"]["pitch"].get<double>(), r.u[1]);
  EXPECT_EQ(cmd["command_rad"]["pedal"].get<double>(), r.command[3]);
}

TEST(McapRecording, GivenAnyTopic_WhenFormatted_ThenItsFieldsAreItsSchemasAndValuesDistinct) {
  // GIVEN a row of distinct values
  const sim::Row r = numbered_row();
  std::set<double> values;
  std::size_t count = 0;
  for (std::size_t i = 0; i < kRecordedTopics; ++i) {
    // WHEN each topic's schema and message are made
    const json schema = json::parse(json_schema(topic_at(i)));
    std::string s;
    format_message(topic_at(i), r, s);
    const json m = json::parse(s);
    SCOPED_TRACE(topic_name(topic_at(i)));
    // THEN the message's fields are the schema's, group by group
    ASSERT_EQ(m.size(), schema["properties"].size());
    for (const auto& [name, value] : m.items()) {
      ASSERT_TRUE(schema["properties"].contains(name)) << name;
      if (name == "t_s") continue;
      const json& keys = schema["properties"][name]["properties"];
      ASSERT_EQ(value.size(), keys.size()) << name;
      for (const auto& [k, x] : value.items()) {
        EXPECT_TRUE(keys.contains(k)) << name << "." << k;
        values.insert(x.get<double>());
        ++count;
      }
    }
  }
  // AND together the topics hold each of the row's 47 values once (no member twice, none left)
  EXPECT_EQ(count, 47U);
  EXPECT_EQ(values.size(), 47U);
}

TEST(McapRecording, GivenNonFiniteValues_WhenFormatted_ThenNullsInValidJson) {
  // GIVEN a row with NaN and infinite values (a diverging plant)
  sim::Row r = numbered_row();
  r.angle[0] = std::numeric_limits<double>::quiet_NaN();
  r.angle[1] = std::numeric_limits<double>::infinity();
  std::string s;
  // WHEN formatted THEN the JSON parses and holds null there
  format_message(RecordedTopic::kPlantState, r, s);
  json m;
  ASSERT_NO_THROW(m = json::parse(s)) << s;
  EXPECT_TRUE(m["angle_rad"]["roll"].is_null());
  EXPECT_TRUE(m["angle_rad"]["pitch"].is_null());
  EXPECT_EQ(m["angle_rad"]["yaw"].get<double>(), r.angle[2]);
}

TEST(McapRecording, GivenAHeartbeat_WhenFormatted_ThenItsSchemasFieldsWithItsValues) {
  // GIVEN a heartbeat of the controller
  HeartbeatRecord h;
  h.service = "controller";
  h.state_name = "running";
  h.state = 2;
  h.seq = 41;
  h.sim_time_s = 1.5;
  h.taken_s = 0.25;
  h.loop_count = 1500;
  h.deadline_missed = 3;
  h.rejected_inputs = 7;
  h.seq_gaps = 1;
  h.period_p50_us = 1000.5;
  h.period_p99_us = 1200.25;
  h.period_max_us = std::numeric_limits<double>::quiet_NaN();
  h.latency_us = 42.125;
  // WHEN formatted
  std::string s;
  format_heartbeat(h, s);
  const json m = json::parse(s);
  const json schema = json::parse(heartbeat_schema());
  // THEN its fields are the schema's, each with the heartbeat's value (NaN as null)
  ASSERT_EQ(m.size(), schema["properties"].size()) << s;
  for (const auto& [name, value] : m.items()) {
    EXPECT_TRUE(schema["properties"].contains(name)) << name;
  }
  EXPECT_EQ(m["service"], "controller");
  EXPECT_EQ(m["state_name"], "running");
  EXPECT_EQ(m["state"].get<unsigned>(), 2U);
  EXPECT_EQ(m["seq"].get<std::uint64_t>(), 41U);
  EXPECT_EQ(m["sim_time_s"].get<double>(), 1.5);
  EXPECT_EQ(m["taken_s"].get<double>(), 0.25);
  EXPECT_EQ(m["loop_count"].get<std::uint64_t>(), 1500U);
  EXPECT_EQ(m["deadline_missed"].get<std::uint64_t>(), 3U);
  EXPECT_EQ(m["rejected_inputs"].get<std::uint64_t>(), 7U);
  EXPECT_EQ(m["seq_gaps"].get<std::uint64_t>(), 1U);
  EXPECT_EQ(m["period_p50_us"].get<double>(), 1000.5);
  EXPECT_EQ(m["period_p99_us"].get<double>(), 1200.25);
  EXPECT_TRUE(m["period_max_us"].is_null());
  EXPECT_EQ(m["latency_us"].get<double>(), 42.125);
}

TEST(McapRecording, GivenNoHeartbeatChannel_WhenAHeartbeatIsAppended_ThenRefused) {
  // GIVEN a recording made without the heartbeat channel
  McapRecording rec(testing::TempDir() + "/mcap_recording_no_hb.mcap");
  // WHEN a heartbeat is appended THEN refused
  EXPECT_THROW(rec.append(HeartbeatRecord{}), std::logic_error);
}

TEST(McapRecording, GivenTheTopics_WhenNamed_ThenEachIsItsDdsTopicAndUnique) {
  // GIVEN the recorded topics WHEN named THEN as the DDS topics, no two alike
  std::set<std::string> names;
  for (std::size_t i = 0; i < kRecordedTopics; ++i) names.insert(topic_name(topic_at(i)));
  EXPECT_EQ(names.size(), kRecordedTopics);
  EXPECT_EQ(names.count("heli/plant_state"), 1U);
  EXPECT_EQ(names.count("heli/controller_telemetry"), 1U);
}

}  // namespace
}  // namespace heli::report
