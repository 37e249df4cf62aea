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

class McapRecording {
 public:
  /// Creates `path` with every channel and its schema, and a metadata record "run" holding
  /// `run_info`. Throws std::runtime_error naming the file.
  explicit McapRecording(const std::string& path, const McapMap& run_info = {});

  /// One message per channel for the row. Throws std::runtime_error on a write error.
  void append(const sim::Row& r);
  void flush() { writer_.flush(); }
  /// Writes the index and closes the file (nothing may be appended after).
  void finish() { writer_.finish(); }

  const std::string& path() const noexcept { return writer_.path(); }
  std::uint64_t message_count() const noexcept { return writer_.message_count(); }

 private:
  McapWriter writer_;
  std::array<std::uint16_t, kRecordedTopics> channels_{};
  std::string json_;
};

/// The JSON schema (draft 2020-12 subset Foxglove reads) of one channel's messages.
std::string json_schema(RecordedTopic t);
/// The JSON message of one channel for row `r` (non-finite values as null), into `out`.
void format_message(RecordedTopic t, const sim::Row& r, std::string& out);

}  // namespace heli::report
