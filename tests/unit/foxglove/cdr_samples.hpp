// Fast DDS-serialized despin samples for the derived-channel tests: the bytes a DDS writer
// puts on the wire (encapsulation header + XCDR1), from the generated types' own encoder.
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <vector>

#include "despin.h"
#include "despinPubSubTypes.h"

template <class T, class PubSub>
std::vector<std::uint8_t> cdr_of(T sample) {
  PubSub ts;
  eprosima::fastrtps::rtps::SerializedPayload_t p(ts.getSerializedSizeProvider(&sample)());
  if (!ts.serialize(&sample, &p)) return {};
  return {p.data, p.data + p.length};
}
