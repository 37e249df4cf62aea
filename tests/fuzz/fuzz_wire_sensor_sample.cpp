// libFuzzer target: SensorSample from the wire, as heli-controller takes it; an accepted sample
// is flown one step by the shipped controller, as the service's answer to it.
#include "fuzz_wire.hpp"
#include "sensor_samplePubSubTypes.h"
#include "shipped.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  heli::fuzz::fuzz_wire<heli::msg::SensorSamplePubSubType>(data, size, [](const auto& m) {
    const heli::sensors::SensorSample s = heli::dds::from_msg(m);
    const heli::control::ControllerOutput o =
        heli::fuzz::fly_once(heli::math::Euler{}, s.attitude, s.gyro_radps);
    heli::msg::ActuatorCommand cmd;
    heli::dds::to_msg(heli::run::to_command(o), s.seq, heli::dds::command_flags(o), cmd);
  });
  return 0;
}
