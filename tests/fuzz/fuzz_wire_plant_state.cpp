// libFuzzer target: PlantState from the wire, as heli-sensors and heli-supervisor take it; an
// accepted state goes on, as in the sensors service, into the shipped sensor suite.
#include "fuzz_wire.hpp"
#include "plant_statePubSubTypes.h"
#include "shipped.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  heli::fuzz::fuzz_wire<heli::msg::PlantStatePubSubType>(data, size, [](const auto& m) {
    heli::fuzz::require(heli::dds::state_from_msg(m).allFinite(), "accepted state not finite");
    static heli::sensors::SensorSuite suite = [] {
      heli::sensors::SensorSuite s;
      s.configure(heli::fuzz::shipped_inputs().sensors,
                  heli::fuzz::shipped_inputs().scenario.plant_rate_hz);
      return s;
    }();
    suite.reset();
    const heli::sensors::SensorSample s = suite.update(heli::dds::truth_from_msg(m));
    heli::msg::SensorSample out;
    heli::dds::to_msg(s, out);
  });
  return 0;
}
