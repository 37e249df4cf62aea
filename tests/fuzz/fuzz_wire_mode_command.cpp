// libFuzzer target: ModeCommand from the wire, as every service's mode follower takes it; an
// accepted one has mode and clock inside their enums (the follower casts them).
#include "fuzz_wire.hpp"
#include "mode_commandPubSubTypes.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  heli::fuzz::fuzz_wire<heli::msg::ModeCommandPubSubType>(data, size, [](const auto& m) {
    heli::fuzz::require(m.mode() <= heli::dds::kModeMax, "accepted mode");
    heli::fuzz::require(m.clock() <= heli::dds::kClockModeMax, "accepted clock");
  });
  return 0;
}
