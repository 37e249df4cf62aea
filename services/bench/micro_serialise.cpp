// Microbenchmarks of the CDR serialisation and deserialisation of each loop message, through the
// fastddsgen-generated <Type>PubSubType exactly as a DataWriter serialises a sample before it
// leaves and a DataReader deserialises it on arrival (Fast DDS 2.9, the 2.x API). Counters:
// bytes = the serialised size, 4-byte encapsulation included (what a sample costs on the wire
// or in shared memory); max_bytes = the type's bound m_typeSize (what Fast DDS reserves per
// sample); bytes_per_second = bytes processed per second.
// Built into heli-microbench only with HELI_BUILD_SERVICES=ON (it needs Fast DDS).
#include <benchmark/benchmark.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <string>
#include <tuple>

#include "actuator_commandPubSubTypes.h"
#include "attitude_referencePubSubTypes.h"
#include "controller_telemetryPubSubTypes.h"
#include "heartbeatPubSubTypes.h"
#include "heli/dds/codes.hpp"
#include "heli/dds/conversions.hpp"
#include "heli/model/dynamics.hpp"
#include "heli/model/plant.hpp"
#include "heli/model/trim.hpp"
#include "heli/run/controller_stage.hpp"
#include "micro_inputs.hpp"
#include "plant_statePubSubTypes.h"
#include "sensor_samplePubSubTypes.h"

namespace {

namespace msg = heli::msg;
using eprosima::fastrtps::rtps::SerializedPayload_t;

using LoopSamples = std::tuple<msg::PlantState, msg::SensorSample, msg::ActuatorCommand,
                               msg::AttitudeReference, msg::ControllerTelemetry, msg::Heartbeat>;

// One of each loop message from a short run of the real plant, sensors and ADRC, 0.2 s into a
// 10 deg roll step, passed between them as the services do (through the messages and
// heli::dds conversions), so that every field holds a value like those the services publish:
// CDR copies fixed-size fields whatever they hold, but zeros would hide a field left unset.
LoopSamples make_loop_samples() {
  const heli::run::RunInputs in = heli::bench::paper_inputs();
  const heli::model::TrimResult trim = heli::model::trim_hover(in.plant);
  heli::model::Plant plant;
  plant.configure(in.plant);
  plant.reset(trim.state);
  heli::sensors::SensorSuite suite;
  suite.configure(in.sensors, in.scenario.plant_rate_hz);
  suite.reset();
  heli::control::ThreeChannelAdrc adrc;
  adrc.configure(in.controller.adrc,
                 heli::run::make_nominal_model(in.nominal, in.scenario.mismatch),
                 heli::run::input_limits(in.nominal));
  adrc.reset(trim.attitude);

  LoopSamples s;
  auto& [plant_state, sensor_sample, command, reference, telemetry, heartbeat] = s;
  heli::control::ControllerInput input;
  input.reference = trim.attitude;
  input.reference.roll_rad += 10.0 * heli::math::kRadPerDeg;
  input.dt_s = in.controller.h_s();
  heli::dds::PlantExtras extras;
  extras.disturbance_torque_body_nm = heli::math::Vec3(0.02, -0.01, 0.005);
  heli::model::Environment env{};
  env.torque_body_nm = extras.disturbance_torque_body_nm;
  const double dt_s = 1.0 / in.scenario.plant_rate_hz;
  constexpr std::uint64_t kSteps = 200;
  for (std::uint64_t step = 0; step < kSteps; ++step) {
    extras.sim_time_s = plant.time_s();
    extras.step = step;
    extras.specific_force_body_mps2 =
        heli::model::specific_force_body(in.plant, plant.state(), env);
    heli::dds::to_msg(plant.state(), extras, plant_state);
    heli::dds::to_msg(suite.update(heli::dds::truth_from_msg(plant_state)), sensor_sample);
    const heli::sensors::SensorSample measured = heli::dds::from_msg(sensor_sample);
    input.measured = measured.attitude;
    input.measured_rates_radps = measured.gyro_radps;
    const heli::control::ControllerOutput out = adrc.update(input);
    heli::dds::to_msg(heli::run::to_command(out), step, heli::dds::command_flags(out), command);
    heli::dds::to_msg(out, measured.t_s, telemetry);
    heli::dds::to_msg(input.reference, measured.t_s, reference);
    reference.step(step);
    plant.step(heli::dds::from_msg(command), env, dt_s);
  }
  heartbeat.sim_time_s(plant.time_s());
  heartbeat.service(static_cast<std::uint8_t>(heli::dds::ServiceId::kController));
  heartbeat.state(static_cast<std::uint8_t>(heli::dds::ServiceState::kRunning));
  heartbeat.loop_count(kSteps);
  heartbeat.deadline_missed(1);
  heartbeat.rejected_inputs(adrc.rejected_inputs());
  heartbeat.seq_gaps(2);
  heartbeat.period_p50_us(1000.2);
  heartbeat.period_p99_us(1012.7);
  heartbeat.period_max_us(1093.4);
  std::apply([](auto&... m) { (heli::dds::stamp(m, kSteps), ...); }, s);
  return s;
}

template <typename Msg>
const Msg& loop_sample() {
  static const LoopSamples kSamples = make_loop_samples();
  return std::get<Msg>(kSamples);
}

// Fails the benchmark (JSON error_occurred, which bench.microbench_smoke refuses) when the
// sample is not one a service would accept, or when the size provider a DataWriter asks before
// it serialises disagrees with what serialize() wrote (the counters would not be the wire size).
template <typename PubSub>
void check_and_report(benchmark::State& state, PubSub& type, typename PubSub::type& sample,
                      std::uint32_t length) {
  if (!heli::dds::validate(sample).ok()) {
    state.SkipWithError("the sample is refused by heli::dds::validate()");
  }
  if (type.getSerializedSizeProvider(&sample)() != length) {
    state.SkipWithError("getSerializedSizeProvider disagrees with serialize()");
  }
  state.counters["bytes"] = length;
  state.counters["max_bytes"] = type.m_typeSize;
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(length));
}

template <typename PubSub>
void BM_Serialise(benchmark::State& state) {
  PubSub type;
  typename PubSub::type sample = loop_sample<typename PubSub::type>();
  SerializedPayload_t payload(type.m_typeSize);
  for (auto _ : state) {
    if (!type.serialize(&sample, &payload)) {
      state.SkipWithError("serialize() failed");
      break;
    }
    benchmark::DoNotOptimize(payload.data);
    benchmark::ClobberMemory();
  }
  check_and_report(state, type, sample, payload.length);
}

template <typename PubSub>
void BM_Deserialise(benchmark::State& state) {
  PubSub type;
  typename PubSub::type sample = loop_sample<typename PubSub::type>();
  SerializedPayload_t payload(type.m_typeSize);
  if (!type.serialize(&sample, &payload)) {
    state.SkipWithError("serialize() failed");
    return;
  }
  typename PubSub::type received;
  for (auto _ : state) {
    if (!type.deserialize(&payload, &received)) {
      state.SkipWithError("deserialize() failed");
      break;
    }
    benchmark::DoNotOptimize(received);
  }
  if (received != sample) state.SkipWithError("the round trip changed the sample");
  check_and_report(state, type, sample, payload.length);
}

template <typename PubSub>
void register_type(const std::string& name) {
  benchmark::RegisterBenchmark(("BM_Serialise/" + name).c_str(), &BM_Serialise<PubSub>);
  benchmark::RegisterBenchmark(("BM_Deserialise/" + name).c_str(), &BM_Deserialise<PubSub>);
}

// Registered during static initialisation, as BENCHMARK() does, so that BENCHMARK_MAIN() in
// micro_compute.cpp runs them.
[[maybe_unused]] const bool kRegistered = [] {
  register_type<msg::PlantStatePubSubType>("PlantState");
  register_type<msg::SensorSamplePubSubType>("SensorSample");
  register_type<msg::ActuatorCommandPubSubType>("ActuatorCommand");
  register_type<msg::AttitudeReferencePubSubType>("AttitudeReference");
  register_type<msg::ControllerTelemetryPubSubType>("ControllerTelemetry");
  register_type<msg::HeartbeatPubSubType>("Heartbeat");
  return true;
}();

}  // namespace
