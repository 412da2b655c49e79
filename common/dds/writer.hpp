// Writer<T>: a DataWriter of one despin type, QoS from a profile by name.
//
//   dds::Participant p;                       // loopback guard + DESPIN_DOMAIN_ID
//   dds::Writer<despin::TwinState> w(p);      // topic despin_TwinState, profile despin_pulse_cycle
//   w.write(state);
#pragma once

#include <chrono>
#include <string_view>

#include "dds/endpoint.hpp"

namespace despin::dds {

// The heartbeat of a low-rate writer whose last samples someone waits to see acknowledged (a
// service's status at its exit, the twin's forecast, the supervisor's commands): Cyclone's
// readers (the recorder, the console) acknowledge only on a heartbeat, so with the profile's
// 100 ms each such wait took up to 0.1 s. Fast DDS sends it only while a sample is
// unacknowledged, so at these writers' rates it costs nothing.
inline constexpr std::chrono::milliseconds kPromptAckHeartbeat{10};

template <class T>
class Writer {
 public:
  explicit Writer(Participant& participant,
                  std::string_view topic_name = ::despin::dds::topic_name<T>(),
                  std::string_view profile = ::despin::dds::profile_name<T>(),
                  std::chrono::nanoseconds heartbeat_period = {})  // > 0: replaces the profile's
      : base_(participant.core(), participant.topic<T>(topic_name), profile, heartbeat_period) {}

  void write(const T& sample) { base_.write_raw(&sample); }
  bool wait_for_readers(int n, std::chrono::nanoseconds timeout) const {
    return base_.wait_for_readers(n, timeout);
  }
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) const {
    return base_.wait_for_acknowledgments(timeout);
  }
  bool wait_for_acknowledgments_until(std::chrono::steady_clock::time_point deadline) const {
    return base_.wait_for_acknowledgments_until(deadline);
  }
  std::vector<std::string> matched_reader_names() const { return base_.matched_reader_names(); }
  WriterStatus status() const { return base_.status(); }
  const std::string& topic_name() const { return base_.topic_name(); }
  eprosima::fastdds::dds::DataWriter& native() const { return base_.native(); }

 private:
  detail::WriterBase base_;
};

}  // namespace despin::dds
