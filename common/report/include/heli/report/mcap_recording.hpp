#pragma once
// A run's recording as MCAP (heli/report/mcap_writer.hpp): the rows timeseries.csv holds, split
// back into the DDS topics their fields come from, one JSON message per topic and row, each with
// a JSON schema that states units and frames. Foxglove Studio plots them by field path (e.g.
// /heli/plant_state.angle_rad.roll); log and publish time are the row's simulation time [ns].
#include <array>
#include <cstdint>
#include <string>

#include "heli/report/mcap_writer.hpp"
#include "heli/sim/closed_loop.hpp"

namespace heli::report {

/// The channels of a recording, in channel-id order.
enum class RecordedTopic : std::uint8_t {
  kReference,
  kPlantState,
  kSensorSample,
  kActuatorCommand,
  kTelemetry,
};
constexpr std::size_t kRecordedTopics = 5;

/// The MCAP topic name of each channel (the DDS topic it stands for).
const char* topic_name(RecordedTopic t) noexcept;

/// One heartbeat as the supervisor took it (the fields of heartbeats.csv; this library knows
/// no DDS type).
struct HeartbeatRecord {
  const char* service{""};     ///< plant, sensors, controller, supervisor (a static string)
  const char* state_name{""};  ///< the state's name (starting, ready, armed, running, ...)
  std::uint64_t seq{0};
  unsigned state{0};
  double sim_time_s{0.0};  ///< the service's simulation time when it sent it [s]
  double taken_s{0.0};     ///< steady clock when taken, since the first heartbeat taken [s]
  std::uint64_t loop_count{0}, deadline_missed{0}, rejected_inputs{0}, seq_gaps{0};
  double period_p50_us{0.0}, period_p99_us{0.0}, period_max_us{0.0};  ///< loop period [us]
  double latency_us{0.0};  ///< taken - published, steady clock of one host [us]
};

/// The MCAP topic of heartbeats.
constexpr const char* kHeartbeatTopic = "heli/heartbeat";

class McapRecording {
 public:
  /// Creates `path` with every channel and its schema (with `heartbeats`, also
  /// kHeartbeatTopic), and a metadata record "run" holding `run_info`. Throws
  /// std::runtime_error naming the file.
  explicit McapRecording(const std::string& path, const McapMap& run_info = {},
                         bool heartbeats = false);

  /// One message per channel for the row. Throws std::runtime_error on a write error.
  void append(const sim::Row& r);
  /// One message on kHeartbeatTopic, log time its sim_time_s, publish time its taken_s (a
  /// heartbeat sent before the run is at 0). Throws std::logic_error without the channel.
  void append(const HeartbeatRecord& h);
  void flush() { writer_.flush(); }
  /// Writes the index and closes the file (nothing may be appended after).
  void finish() { writer_.finish(); }

  const std::string& path() const noexcept { return writer_.path(); }
  std::uint64_t message_count() const noexcept { return writer_.message_count(); }

 private:
  McapWriter writer_;
  std::array<std::uint16_t, kRecordedTopics> channels_{};
  int heartbeat_channel_{-1};  ///< -1: none
  std::string json_;
};

/// The JSON schema (draft 2020-12 subset Foxglove reads) of one channel's messages.
std::string json_schema(RecordedTopic t);
/// The JSON message of one channel for row `r` (non-finite values as null), into `out`.
void format_message(RecordedTopic t, const sim::Row& r, std::string& out);
/// The JSON schema and message of kHeartbeatTopic.
std::string heartbeat_schema();
void format_heartbeat(const HeartbeatRecord& h, std::string& out);

}  // namespace heli::report
