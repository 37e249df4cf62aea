// libFuzzer target: RunStatus from the wire (the supervisor's latched verdict); an accepted one
// has state and failsafe inside their enums.
#include "fuzz_wire.hpp"
#include "run_statusPubSubTypes.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  heli::fuzz::fuzz_wire<heli::msg::RunStatusPubSubType>(data, size, [](const auto& m) {
    heli::fuzz::require(m.state() <= heli::dds::kRunStateMax, "accepted run state");
    heli::fuzz::require(m.failsafe() <= heli::dds::kFailsafeMax, "accepted failsafe");
  });
  return 0;
}
