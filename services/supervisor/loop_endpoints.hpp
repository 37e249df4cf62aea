#pragma once
// The supervisor's endpoints on the loop topics: the attitude reference it publishes, and its
// readers of the four topics it records (QoS heli_supervisor_record, from the profiles file
// only). Deadline QoS only on the three topics that time the loop (plant state, sensor
// samples, commands) and only in realtime (lockstep is not paced): in 2.9 every sample of a
// deadline-monitored endpoint wakes the participant's event thread twice (timer cancel +
// restart, ~2 % of a core per 1 kHz endpoint). Only the plant state wakes the loop; the other
// three are drained from their 64-deep histories before each plant state taken.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "actuator_commandPubSubTypes.h"
#include "attitude_referencePubSubTypes.h"
#include "controller_telemetryPubSubTypes.h"
#include "heli/dds/conversions.hpp"
#include "heli/dds/endpoint.hpp"
#include "heli/dds/participant.hpp"
#include "heli/dds/wait_set.hpp"
#include "heli/runtime/interleaved_drain.hpp"
#include "heli/runtime/mode_follower.hpp"
#include "heli/runtime/options.hpp"
#include "heli/runtime/single_writer.hpp"
#include "heli/scenario/scenario.hpp"
#include "plant_statePubSubTypes.h"
#include "recorder.hpp"
#include "sensor_samplePubSubTypes.h"

namespace heli::supervisor {

/// The supervisor's reader QoS for the loop topics (deploy/dds/profiles.xml says why).
constexpr const char* kQosRecord = "heli_supervisor_record";

using PlantReader = dds::Reader<msg::PlantState, msg::PlantStatePubSubType>;
using SensorReader = dds::Reader<msg::SensorSample, msg::SensorSamplePubSubType>;
using CommandReader = dds::Reader<msg::ActuatorCommand, msg::ActuatorCommandPubSubType>;
using TelemetryReader = dds::Reader<msg::ControllerTelemetry, msg::ControllerTelemetryPubSubType>;
using ReferenceWriter = dds::Writer<msg::AttitudeReference, msg::AttitudeReferencePubSubType>;

class LoopEndpoints {
 public:
  /// Throws std::invalid_argument naming the profiles file when it lacks kQosRecord.
  LoopEndpoints(dds::Participant& p, dds::WaitSet& ws, const runtime::ServiceOptions& o,
                const scenario::Scenario& sc);

  /// What is not matched yet, with `mode` (the mode writer, matched by the three services):
  /// one "plant_state reader (plant)" per endpoint; empty once everything is.
  std::vector<std::string> unmatched(const runtime::ModeWriter& mode) const;
  /// The incompatible-QoS counts of every endpoint, for the log of a match timeout.
  std::string incompatible_qos() const;
  /// "topic: N writers (GUIDs)" for every recorded topic with more than its one writer (a stale
  /// process of this run id, or an intruder); "" when there is none.
  std::string second_writers() const;

  /// Records every pending sensor sample, command and telemetry sample into `r` (invalid ones
  /// counted), then hands each plant state to `on_state(msg, valid)`, recording again after
  /// each: taking the plant state publishes the next reference, which lets the loop run on, so
  /// under load the next plant state can be waiting before the loop here takes the next one
  /// (runtime::drain_interleaved says why the recorded three are taken in between).
  template <typename OnState>
  void drain(Recorder& r, OnState&& on_state) {
    const std::uint64_t states =
        runtime::drain_interleaved([this, &r] { drain_recorded(r); },
                                   [this, &on_state] {
                                     if (!plant_.take_next(plant_msg_)) return false;
                                     on_state(plant_msg_, dds::validate(plant_msg_).ok());
                                     return true;
                                   });
    note_backlog(LoopTopic::kPlantState, states);
  }

  /// One line per recorded topic: the reader's DDS sample-lost and sample-rejected totals and
  /// the most samples taken at once (how close its history came to the profile's depth: a
  /// KEEP_LAST history overwrites beyond it with neither status; plant state: the most taken
  /// in one drain(), i.e. loop steps run meanwhile).
  std::vector<std::string> reader_figures() const;

  ReferenceWriter& reference() noexcept { return reference_; }
  const PlantReader& plant() const noexcept { return plant_; }
  const SensorReader& sensor() const noexcept { return sensor_; }
  const CommandReader& command() const noexcept { return command_; }

 private:
  void drain_recorded(Recorder& r) {
    std::uint64_t n = 0;
    while (sensor_.take_next(sensor_msg_)) {
      dds::validate(sensor_msg_).ok() ? static_cast<void>(r.on_sensor(sensor_msg_))
                                      : r.count_invalid(LoopTopic::kSensorSample);
      ++n;
    }
    note_backlog(LoopTopic::kSensorSample, n);
    n = 0;
    while (command_.take_next(command_msg_)) {
      dds::validate(command_msg_).ok() ? static_cast<void>(r.on_command(command_msg_))
                                       : r.count_invalid(LoopTopic::kActuatorCommand);
      ++n;
    }
    note_backlog(LoopTopic::kActuatorCommand, n);
    n = 0;
    while (telemetry_.take_next(telemetry_msg_)) {
      dds::validate(telemetry_msg_).ok() ? static_cast<void>(r.on_telemetry(telemetry_msg_))
                                         : r.count_invalid(LoopTopic::kControllerTelemetry);
      ++n;
    }
    note_backlog(LoopTopic::kControllerTelemetry, n);
  }

  /// Keeps the most samples of topic `t` taken in one pass (plant state: in one drain()).
  void note_backlog(LoopTopic t, std::uint64_t n) noexcept {
    std::uint64_t& m = max_backlog_[static_cast<std::size_t>(t)];
    if (n > m) m = n;
  }

  ReferenceWriter reference_;
  PlantReader plant_;
  SensorReader sensor_;
  CommandReader command_;
  TelemetryReader telemetry_;
  std::vector<runtime::SingleWriterTopic> single_writer_;
  std::array<std::uint64_t, kLoopTopicCount> max_backlog_{};
  msg::PlantState plant_msg_{};
  msg::SensorSample sensor_msg_{};
  msg::ActuatorCommand command_msg_{};
  msg::ControllerTelemetry telemetry_msg_{};
};

}  // namespace heli::supervisor
