// SafeType<PubSubType>: the fastddsgen type support of a despin type with a deserialize()
// that a peer's bytes cannot crash. The generated deserialize() lets fastcdr's
// BadParamException (e.g. an unknown encapsulation id) escape into DataReader::take(), and
// fastcdr resizes a sequence to whatever length the payload claims (a 40-byte MeritMap can
// ask for 16 GiB). Here a sequence length is checked against the payload first, and any
// exception becomes "not a sample": deserialize() returns false, Fast DDS drops the sample,
// and the drop is counted (rejected_samples()) and said once on stderr. Found by
// fuzz/fuzz_dds_samples; every despin topic is created with it (participant.hpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <exception>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "despinPubSubTypes.h"

namespace despin::dds {

namespace detail {
// True when every sequence length a payload of T claims fits in the payload's remaining
// bytes (types without sequences: always). Defined for MeritMap in safe_type.cpp.
template <class T>
bool sequences_fit(const eprosima::fastrtps::rtps::SerializedPayload_t&) {
  return true;
}
template <>
bool sequences_fit<::despin::MeritMap>(const eprosima::fastrtps::rtps::SerializedPayload_t& payload);

std::atomic<std::uint64_t>& rejected_counter();
void report_rejected(const char* type_name, const char* why);
}  // namespace detail

// Samples of any despin type dropped because they could not be decoded, since start.
inline std::uint64_t rejected_samples() { return detail::rejected_counter().load(); }

template <class PubSubType>
class SafeType final : public PubSubType {
 public:
  using type = typename PubSubType::type;

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    const char* why = nullptr;
    try {
      if (!detail::sequences_fit<type>(*payload)) why = "a sequence length exceeds the payload";
      else if (PubSubType::deserialize(payload, data)) return true;
      else why = "truncated payload";
    } catch (const std::exception& e) {
      why = e.what();
    }
    detail::report_rejected(PubSubType::getName(), why);
    return false;
  }
};

}  // namespace despin::dds
