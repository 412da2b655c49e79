// Type-erased halves of Writer<T> / Reader<T> (dds/writer.hpp, dds/reader.hpp): entity
// creation from a QoS profile by name, status counters, blocking take. Use the typed
// templates; these live here so the Fast DDS plumbing is compiled once, in endpoint.cpp.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <array>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "dds/endpoint_status.hpp"
#include "dds/participant.hpp"

namespace eprosima::fastdds::dds {
class DataReader;
class DataWriter;
}  // namespace eprosima::fastdds::dds

namespace despin::dds::detail {

class WriterBase {
 public:
  // heartbeat_period > 0 replaces the profile's periodic heartbeat for this writer alone (a
  // writer whose readers acknowledge only on a heartbeat, Cyclone's, and that waits for them at
  // its stop; Fast DDS sends it only while a sample is unacknowledged). Only at creation: Fast
  // DDS 2.9 ignores it in set_qos on an enabled writer (and says OK).
  WriterBase(std::shared_ptr<ParticipantCore> core, eprosima::fastdds::dds::Topic* topic,
             std::string_view profile, std::chrono::nanoseconds heartbeat_period = {});
  ~WriterBase();  // deletes the DataWriter, then releases the core
  WriterBase(const WriterBase&) = delete;
  WriterBase& operator=(const WriterBase&) = delete;

  // Publishes one sample (of the topic's type). Throws DdsError when Fast DDS refuses it,
  // e.g. a reliable history full of unacknowledged samples past max_blocking_time.
  void write_raw(const void* sample);
  // Waits until at least n readers are matched; false on timeout.
  bool wait_for_readers(int n, std::chrono::nanoseconds timeout) const;
  // Waits until every matched reliable reader acknowledged every sample; false on timeout.
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) const;
  // The same until a deadline shared by several writers (a service's stop: a reader that never
  // answers, e.g. a kill -9'd peer's, matched until its lease ends, costs the deadline once, not
  // once per writer); false at once when the deadline has passed and a sample is unacknowledged.
  bool wait_for_acknowledgments_until(std::chrono::steady_clock::time_point deadline) const;
  // The participant names of the readers matched now (one entry per reader; "" when its
  // participant's name is not known yet).
  std::vector<std::string> matched_reader_names() const;
  WriterStatus status() const;
  const std::string& topic_name() const { return topic_name_; }
  eprosima::fastdds::dds::DataWriter& native() const { return *writer_; }

 private:
  struct Listener;
  std::shared_ptr<ParticipantCore> core_;  // keeps publisher and topic alive
  std::unique_ptr<Listener> listener_;     // outlives writer_ (deleted after it)
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;  // owned: deleted in ~WriterBase
  std::string topic_name_;
};

class ReaderBase {
 public:
  ReaderBase(std::shared_ptr<ParticipantCore> core, eprosima::fastdds::dds::Topic* topic,
             std::string_view profile);
  ~ReaderBase();  // deletes the DataReader, then releases the core
  ReaderBase(const ReaderBase&) = delete;
  ReaderBase& operator=(const ReaderBase&) = delete;

  // Takes the next valid sample into *sample (of the topic's type), waiting up to timeout;
  // false when none arrived in time. Instance-state-only samples (dispose, unregister)
  // are skipped. Throws DdsError when Fast DDS fails.
  bool take_raw(void* sample, std::chrono::nanoseconds timeout);
  bool wait_for_writers(int n, std::chrono::nanoseconds timeout) const;
  // The participant names of the writers matched now (one entry per writer; "" when unknown).
  std::vector<std::string> matched_writer_names() const;
  ReaderStatus status() const;
  // Called from a Fast DDS thread whenever data arrives (e.g. to wake a loop waiting on
  // several readers). Keep it short; it must not call back into this reader's take.
  void on_data(std::function<void()> callback);
  // The writers whose samples are accepted: those of participants named in `names`, and of
  // several live writers with one name only the first matched (a restarted peer's new writer
  // takes over when the old one is gone). take_raw still returns every sample; after each,
  // last_from_accepted_writer() says whether its writer is one of these.
  void accept_writers_from(std::vector<std::string> names);
  bool last_from_accepted_writer() const { return last_accepted_; }
  const std::string& last_writer_name() const { return last_writer_name_; }  // "" when unknown
  int64_t last_source_time_ns() const { return last_source_time_ns_; }  // the writer's clock
  const std::string& topic_name() const { return topic_name_; }
  eprosima::fastdds::dds::DataReader& native() const { return *reader_; }

 private:
  struct Listener;
  bool accepted_writer(const void* sample_info);
  std::vector<std::string> accepted_names_;  // empty: every writer
  bool last_accepted_ = true;
  std::set<std::array<std::uint8_t, 16>> unnamed_writers_;  // writer GUIDs waited for once, still unnamed
  std::string last_writer_name_;
  int64_t last_source_time_ns_ = -1;
  std::shared_ptr<ParticipantCore> core_;
  std::unique_ptr<Listener> listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;  // owned: deleted in ~ReaderBase
  std::string topic_name_;
};

}  // namespace despin::dds::detail
