// despin-recorder's core: Cyclone DDS readers on despin topics take each sample as its
// serialized CDR (cyclone/raw_sample_readers.hpp: the 4-byte encapsulation header and the
// payload exactly as the publisher sent them) and a writer thread hands them to an
// mcap::MessageSink. log_time = receive time, publish_time = the sample's source
// timestamp (both ns since the Unix epoch). Between the two threads a bounded queue
// (max_queue_bytes) drops new samples when full and counts every drop per topic. The
// sink is flushed every flush_interval, so a killed recorder loses at most the samples
// of the last interval (the open chunk).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "cyclone/cyclone_topics.hpp"
#include "cyclone/discovery_nudger.hpp"
#include "cyclone/raw_sample_readers.hpp"
#include "mcap/message_sink.hpp"
#include "recorded_derived.hpp"

namespace despin::ground {

struct RecorderOptions {
  std::string topics;                                   // comma-separated, "" = all
  std::size_t max_queue_bytes = 256u << 20;
  std::chrono::milliseconds flush_interval{500};
  std::string security_dir;                             // --security-dir; "" = no DDS Security
  bool derived_channels = true;                         // also write the derived Foxglove channels (recorded_derived.hpp)
};

struct TopicCounters {
  std::uint64_t received = 0;
  std::uint64_t written = 0;
  std::uint64_t dropped = 0;
};

class Recorder {
 public:
  // Registers the schemas and channels of the selected topics on sink and starts the
  // DDS readers and the writer thread. sink must outlive the recorder.
  Recorder(mcap::MessageSink& sink, RecorderOptions options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Stops taking, writes what is queued, flushes the sink (does not close it).
  void stop();
  // Waits until every selected topic's reader has matched at least n writers... or the
  // total matched count reaches n; returns false on timeout.
  bool wait_for_writers(const std::string& topic, int n, std::chrono::milliseconds timeout) const;

  // One ServiceStatus heartbeat of despin-recorder (RUNNING, or STOPPING): samples received,
  // written and dropped (samples_dropped), so the operator console can raise recorder_drops
  // (docs/console.md). Call it every 250 ms; stop() sends the STOPPING one.
  void beat(bool stopping = false);
  std::map<std::string, TopicCounters> counters() const;
  std::uint64_t dropped() const;
  // The last error of the writer thread ("" when none): the sink failed (disk full...).
  std::string error() const;

 private:
  struct Sample {
    std::uint16_t channel;
    std::uint64_t log_time_ns, publish_time_ns;
    std::vector<std::uint8_t> data;
  };
  struct Input {
    const CycloneTopic* topic;
    std::uint16_t channel = 0;
    std::uint32_t sequence = 0;
  };
  void on_samples(std::size_t input, std::vector<RawSample>&& batch);
  void write_loop();

  mcap::MessageSink& sink_;
  RecorderOptions opt_;
  dds_entity_t participant_ = 0;
  std::unique_ptr<DiscoveryNudger> nudger_;     // its announcements (cyclone/discovery_nudger.hpp)
  dds_entity_t status_writer_ = 0;             // the heartbeat (beat())
  std::uint64_t beat_seq_ = 0;
  std::vector<Input> inputs_;
  std::unique_ptr<RawSampleReaders> readers_;   // the taking thread; stopped before the writer
  std::map<std::uint16_t, std::size_t> input_of_channel_;
  std::unique_ptr<RecordedDerived> derived_;    // writer thread only

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Sample> queue_;
  std::size_t queue_bytes_ = 0;
  std::map<std::string, TopicCounters> counters_;
  std::string error_;
  bool stopping_ = false;
  bool taking_done_ = false;
  std::thread writer_;
  bool stopped_ = false;
};

}  // namespace despin::ground
