// libFuzzer target: AttitudeReference from the wire, as heli-controller takes it; the accepted
// reference (and its look-ahead when flagged) is flown one step from level.
#include "attitude_referencePubSubTypes.h"
#include "fuzz_wire.hpp"
#include "shipped.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  heli::fuzz::fuzz_wire<heli::msg::AttitudeReferencePubSubType>(data, size, [](const auto& m) {
    (void)heli::fuzz::fly_once(heli::dds::from_msg(m), heli::math::Euler{},
                               heli::math::Vec3::Zero());
    if ((m.flags() & heli::dds::kReferenceFlagNext) != 0U) {
      (void)heli::fuzz::fly_once(heli::dds::next_from_msg(m), heli::math::Euler{},
                                 heli::math::Vec3::Zero());
    }
  });
  return 0;
}
