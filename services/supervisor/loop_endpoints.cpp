#include "loop_endpoints.hpp"

#include <optional>
#include <stdexcept>

#include "heli/dds/topics.hpp"

namespace heli::supervisor {
namespace {

const char* checked_record_qos(const runtime::ServiceOptions& o) {
  if (!dds::reader_profile_exists(kQosRecord)) {
    throw std::invalid_argument(o.profiles_file + ": data_reader profile '" + kQosRecord +
                                "': missing, accepted: a profiles file that defines it (as "
                                "deploy/dds/profiles.xml and make_lan_profiles.sh's output do)");
  }
  return kQosRecord;
}

std::optional<double> reader_deadline(const runtime::ServiceOptions& o, double rate_hz) {
  if (o.clock != dds::ClockMode::kRealtime) return std::nullopt;
  return dds::deadline_for_rate(rate_hz);
}

}  // namespace

LoopEndpoints::LoopEndpoints(dds::Participant& p, dds::WaitSet& ws,
                             const runtime::ServiceOptions& o, const scenario::Scenario& sc)
    : reference_(p, dds::kTopicAttitudeReference, o.loop_qos),
      plant_(p, dds::kTopicPlantState, checked_record_qos(o), reader_deadline(o, sc.plant_rate_hz)),
      sensor_(p, dds::kTopicSensorSample, kQosRecord, reader_deadline(o, sc.plant_rate_hz)),
      command_(p, dds::kTopicActuatorCommand, kQosRecord,
               reader_deadline(o, sc.controller_rate_hz)),
      telemetry_(p, dds::kTopicControllerTelemetry, kQosRecord) {
  single_writer_ = {{dds::kTopicPlantState, &plant_.counters()},
                    {dds::kTopicSensorSample, &sensor_.counters()},
                    {dds::kTopicActuatorCommand, &command_.counters()},
                    {dds::kTopicControllerTelemetry, &telemetry_.counters()}};
  ws.attach(plant_);
}

std::vector<std::string> LoopEndpoints::unmatched(const runtime::ModeWriter& mode) const {
  std::vector<std::string> missing;
  const auto need = [&missing](bool ok, const char* what) {
    if (!ok) missing.emplace_back(what);
  };
  need(mode.matched() >= 3, "mode_command writer (3 services)");
  need(reference_.matched() >= 1, "attitude_reference writer (controller)");
  need(plant_.matched() >= 1, "plant_state reader (plant)");
  need(sensor_.matched() >= 1, "sensor_sample reader (sensors)");
  need(command_.matched() >= 1, "actuator_command reader (controller)");
  need(telemetry_.matched() >= 1, "controller_telemetry reader (controller)");
  return missing;
}

std::string LoopEndpoints::incompatible_qos() const {
  return "plant_state " + std::to_string(plant_.counters().incompatible_qos.load()) +
         ", sensor_sample " + std::to_string(sensor_.counters().incompatible_qos.load()) +
         ", actuator_command " + std::to_string(command_.counters().incompatible_qos.load()) +
         ", controller_telemetry " + std::to_string(telemetry_.counters().incompatible_qos.load()) +
         ", attitude_reference " + std::to_string(reference_.counters().incompatible_qos.load());
}

std::string LoopEndpoints::second_writers() const {
  if (!runtime::has_second_writer(single_writer_)) return std::string();
  return runtime::describe_second_writers(single_writer_);
}

std::vector<std::string> LoopEndpoints::reader_figures() const {
  const auto line = [this](LoopTopic t, const dds::ReaderCounters& c) {
    return std::string(to_string(t)) + " reader: " + std::to_string(c.sample_lost.load()) +
           " sample lost, " + std::to_string(c.sample_rejected.load()) +
           " sample rejected (last reason " + std::to_string(c.sample_rejected_reason.load()) +
           "), at most " + std::to_string(max_backlog_[static_cast<std::size_t>(t)]) +
           " taken at once";
  };
  return {line(LoopTopic::kPlantState, plant_.counters()),
          line(LoopTopic::kSensorSample, sensor_.counters()),
          line(LoopTopic::kActuatorCommand, command_.counters()),
          line(LoopTopic::kControllerTelemetry, telemetry_.counters())};
}

}  // namespace heli::supervisor
