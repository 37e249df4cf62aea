// libFuzzer target: ControllerTelemetry from the wire, as heli-supervisor records it.
#include <cmath>

#include "controller_telemetryPubSubTypes.h"
#include "fuzz_wire.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  heli::fuzz::fuzz_wire<heli::msg::ControllerTelemetryPubSubType>(data, size, [](const auto& m) {
    for (const heli::control::ChannelTelemetry& c : heli::dds::telemetry_from_msg(m)) {
      for (double v : {c.ref_shaped, c.ref_shaped_rate, c.angle_est, c.rate_est, c.disturbance_est,
                       c.u0, c.u}) {
        heli::fuzz::require(std::isfinite(v), "accepted telemetry converts to a non-finite value");
      }
    }
  });
  return 0;
}
