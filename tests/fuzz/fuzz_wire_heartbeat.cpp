// libFuzzer target: Heartbeat from the wire, as heli-supervisor watches it; an accepted one has
// service and state inside their enums (the supervisor casts them).
#include "fuzz_wire.hpp"
#include "heartbeatPubSubTypes.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  heli::fuzz::fuzz_wire<heli::msg::HeartbeatPubSubType>(data, size, [](const auto& m) {
    heli::fuzz::require(m.service() <= heli::dds::kServiceIdMax, "accepted service id");
    heli::fuzz::require(m.state() <= heli::dds::kServiceStateMax, "accepted service state");
  });
  return 0;
}
