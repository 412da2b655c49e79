// Reader<T>: a DataReader of one despin type, QoS from a profile by name, take with timeout.
//
//   dds::Reader<despin::PulseResult> r(p);
//   if (auto pulse = r.take(std::chrono::milliseconds(100))) { ... } else { /* no data */ }
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "dds/endpoint.hpp"

namespace despin::dds {

template <class T>
class Reader {
 public:
  explicit Reader(Participant& participant,
                  std::string_view topic_name = ::despin::dds::topic_name<T>(),
                  std::string_view profile = ::despin::dds::profile_name<T>())
      : base_(participant.core(), participant.topic<T>(topic_name), profile) {}

  // The next sample, waiting up to timeout; std::nullopt ("no data") after the timeout.
  std::optional<T> take(std::chrono::nanoseconds timeout = std::chrono::nanoseconds::zero()) {
    T sample;
    if (base_.take_raw(&sample, timeout)) return sample;
    return std::nullopt;
  }
  // Everything available now, oldest first, without waiting.
  std::vector<T> take_all() {
    std::vector<T> out;
    T sample;
    while (base_.take_raw(&sample, std::chrono::nanoseconds::zero())) out.push_back(sample);
    return out;
  }
  bool wait_for_writers(int n, std::chrono::nanoseconds timeout) const {
    return base_.wait_for_writers(n, timeout);
  }
  std::vector<std::string> matched_writer_names() const { return base_.matched_writer_names(); }
  ReaderStatus status() const { return base_.status(); }
  void on_data(std::function<void()> callback) { base_.on_data(std::move(callback)); }
  // Accept only the first live writer of each participant named in `names` (the topology's
  // publishers of the topic): after each take, last_from_accepted_writer() says whether the
  // sample came from one (kit/take_valid.hpp judges with it).
  void accept_writers_from(std::vector<std::string> names) { base_.accept_writers_from(std::move(names)); }
  bool last_from_accepted_writer() const { return base_.last_from_accepted_writer(); }
  const std::string& last_writer_name() const { return base_.last_writer_name(); }
  // The source timestamp of the last sample taken (ns on the writer's system clock): when
  // it was written, whatever the link did to its delivery.
  int64_t last_source_time_ns() const { return base_.last_source_time_ns(); }
  const std::string& topic_name() const { return base_.topic_name(); }
  eprosima::fastdds::dds::DataReader& native() const { return base_.native(); }

 private:
  detail::ReaderBase base_;
};

}  // namespace despin::dds
