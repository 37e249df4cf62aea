#pragma once
// The type support every Reader and Writer registers: fastddsgen's PubSubType with a deserialize
// that never throws and never hands on a half-decoded sample.
//
// Why: fastddsgen 2.3's deserialize catches only NotEnoughMemoryException; a payload whose
// encapsulation header is not CDR (first octet not 0, or an unknown kind) makes Fast CDR throw
// BadParamException through DataReader::take_next_sample into our noexcept take_next(), which
// terminates the service. And Fast DDS 2.9 ignores deserialize's result: a truncated payload
// comes back as a valid sample, its tail still holding the previous sample's fields. Here any
// payload that does not decode leaves a sample whose sim_time_s is NaN, which validate() refuses
// first (every loop and lifecycle message starts with that header), so it is counted as rejected
// and never flown. A type without that field (the benchmark's ping) is left default-constructed.
#include <fastcdr/exceptions/Exception.h>

#include <limits>
#include <type_traits>
#include <utility>

namespace heli::dds {

namespace detail {
template <typename M, typename = void>
struct HasSimTime : std::false_type {};
template <typename M>
struct HasSimTime<M, std::void_t<decltype(std::declval<M&>().sim_time_s(0.0))>> : std::true_type {};
}  // namespace detail

template <typename PubSubType>
class CheckedPubSubType final : public PubSubType {
 public:
  using Msg = typename PubSubType::type;

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    bool decoded = false;
    try {
      decoded = PubSubType::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      decoded = false;
    }
    if (!decoded) {
      Msg& m = *static_cast<Msg*>(data);
      m = Msg{};
      if constexpr (detail::HasSimTime<Msg>::value) {
        m.sim_time_s(std::numeric_limits<double>::quiet_NaN());
      }
    }
    return decoded;
  }
};

}  // namespace heli::dds
