// Counters that Writer<T> / Reader<T> keep from Fast DDS status callbacks, so that adapters
// report health (ServiceStatus) without touching listeners.
#pragma once

#include <cstdint>

namespace despin::dds {

struct WriterStatus {
  int matched_readers = 0;                  // currently matched
  std::uint64_t samples_written = 0;
  std::uint64_t offered_deadline_missed = 0;  // this writer let an instance go past its deadline
  std::uint64_t liveliness_lost = 0;          // this writer failed to assert liveliness in time
  std::uint64_t incompatible_qos = 0;         // readers refused for incompatible QoS
};

struct ReaderStatus {
  int matched_writers = 0;                    // currently matched
  int alive_writers = 0;                      // matched writers whose liveliness holds
  std::uint64_t samples_taken = 0;
  std::uint64_t requested_deadline_missed = 0;  // an instance went past its deadline
  std::uint64_t liveliness_lost = 0;            // times a writer turned not-alive
  std::uint64_t samples_lost = 0;
  std::uint64_t samples_rejected = 0;           // refused for resource limits
  std::uint64_t incompatible_qos = 0;           // writers refused for incompatible QoS
};

}  // namespace despin::dds
