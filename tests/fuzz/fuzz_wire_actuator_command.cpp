// libFuzzer target: ActuatorCommand from the wire, as heli-plant takes it; an accepted command
// steps the shipped plant once from hover trim, as the plant service applies it.
#include "actuator_commandPubSubTypes.h"
#include "fuzz_wire.hpp"
#include "shipped.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  heli::fuzz::fuzz_wire<heli::msg::ActuatorCommandPubSubType>(data, size, [](const auto& m) {
    const heli::run::RunInputs& in = heli::fuzz::shipped_inputs();
    static const heli::model::TrimResult trim = heli::model::trim_hover(in.plant);
    static heli::model::Plant plant = [&] {
      heli::model::Plant p;
      p.configure(in.plant);
      return p;
    }();
    plant.reset(trim.state);
    plant.step(heli::dds::from_msg(m), heli::model::Environment{}, 1.0 / in.scenario.plant_rate_hz);
  });
  return 0;
}
