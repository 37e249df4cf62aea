#pragma once
// The wire targets: the fuzz input is a CDR SerializedPayload_t (encapsulation header + body) as
// a DataReader receives it. Each target decodes it with the type support the services register,
// into a sample that still holds a valid earlier one (a service's scratch sample does), runs
// heli::dds::validate() and, for an accepted sample, the conversion and the library call the
// service makes next.
//
// Findings: an exception out of deserialize (it would terminate the noexcept take_next()), a
// payload that does not decode but passes validate(), an accepted sample that does not survive
// a serialise / deserialise round trip unchanged, a Validation without a field name, UB or a
// leak anywhere below.
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>

#include "fuzz_support.hpp"
#include "heli/dds/checked_type.hpp"
#include "heli/dds/conversions.hpp"
#include "wire_samples.hpp"

namespace heli::fuzz {

/// The type support under test: the one heli::dds::Reader registers. Building with
/// -DHELI_FUZZ_PLAIN_TYPES uses fastddsgen's own instead (to show what the wrapper fixes).
#ifdef HELI_FUZZ_PLAIN_TYPES
template <typename PubSubType>
using WireType = PubSubType;
#else
template <typename PubSubType>
using WireType = dds::CheckedPubSubType<PubSubType>;
#endif

template <typename PubSubType, typename Consume>
void fuzz_wire(const std::uint8_t* data, std::size_t size, Consume&& consume) {
  using Msg = typename PubSubType::type;
  static WireType<PubSubType> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);

  Msg m = valid_sample<Msg>();
  bool decoded = false;
  try {
    decoded = type.deserialize(&payload, &m);
  } catch (const std::exception& e) {
    fail((std::string("deserialize threw (take_next is noexcept: the service terminates): ") +
          e.what())
             .c_str());
  }
  const dds::Validation v = dds::validate(m);
  require(v.field != nullptr && dds::to_string(v.reason) != nullptr, "Validation without names");
  require(v.ok() == (*v.field == '\0'), "an accepted sample names a field, or a refusal none");
  if (!decoded) {
    require(!v.ok(), "a payload that does not decode passes validate()");
    return;
  }
  if (!v.ok()) return;

  eprosima::fastrtps::rtps::SerializedPayload_t again(type.getSerializedSizeProvider(&m)());
  require(type.serialize(&m, &again), "an accepted sample does not serialise");
  Msg back{};
  require(type.deserialize(&again, &back) && back == m, "round trip changed an accepted sample");
  consume(m);
}

}  // namespace heli::fuzz
