// Cyclone DDS readers that take despin samples as their serialized CDR, never deserialised:
// dds_takecdr + ddsi_serdata_to_ser give the 4-byte encapsulation header and the payload
// exactly as the publisher sent them (plus RTPS padding to a multiple of 4, docs/mcap.md).
// The ground segment's one raw-sample path: despin-recorder writes these bytes into MCAP,
// despin-console forwards them over the Foxglove WebSocket protocol.
//
// One taking thread waits on a waitset of every reader (and a guard condition for stop) and
// hands each batch to the handler, on that thread, in the order DDS delivered it per topic.
// log_time = receive time, publish_time = the sample's source timestamp (ns since the Unix
// epoch). Readers use reader_qos() (reliable, deep history, transient-local).
//
// min_take_interval > 0 coalesces: after a take the thread sleeps out the rest of that
// interval while samples wait in the readers' histories (deep enough for thousands), so it
// wakes, takes and hands over a batch at most 1 / interval times a second instead of once per
// sample: despin-console's CPU per pulse (docs/console.md, "Performance"). 0: take at once.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

#include "cyclone/cyclone_topics.hpp"

namespace despin::ground {

struct RawSample {
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::vector<std::uint8_t> data;  // encapsulation header + payload, as received
};

class RawSampleReaders {
 public:
  // topic_index: the position in `topics`; called on the taking thread.
  using Handler = std::function<void(std::size_t topic_index, std::vector<RawSample>&& batch)>;

  // Creates a reader per topic on `participant` (which the caller owns and deletes after
  // this object). Throws on a DDS failure. Taking starts with start().
  RawSampleReaders(dds_entity_t participant, std::vector<const CycloneTopic*> topics, Handler on_samples,
                   std::chrono::milliseconds min_take_interval = std::chrono::milliseconds(0));
  ~RawSampleReaders();
  RawSampleReaders(const RawSampleReaders&) = delete;
  RawSampleReaders& operator=(const RawSampleReaders&) = delete;

  void start();
  // Stops the taking thread after one last take of every reader; idempotent.
  void stop();

  const std::vector<const CycloneTopic*>& topics() const { return topics_; }
  // Writers currently matched by the reader of topic i (0 on error).
  int matched_writers(std::size_t i) const;

 private:
  void take_loop();
  void take_from(std::size_t i);

  std::vector<const CycloneTopic*> topics_;
  Handler on_samples_;
  std::chrono::milliseconds min_take_interval_;
  std::vector<dds_entity_t> readers_;   // deleted with the participant
  dds_entity_t waitset_ = 0;
  dds_entity_t guard_ = 0;
  std::atomic<bool> stop_{false};
  std::thread taker_;
};

}  // namespace despin::ground
