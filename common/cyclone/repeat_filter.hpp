// RepeatFilter: recognises a sample delivered a second time (a transient-local history sent
// again on a new match): the same writer, source timestamp and bytes as the original. A sample
// its writer wrote again (the twin's republished TwinState, docs/mcap.md) has a new source
// timestamp and is not a repeat here. The filter remembers a hash of the triple for the last
// `window` samples of one topic.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string_view>
#include <unordered_set>

namespace despin::ground {

class RepeatFilter {
 public:
  explicit RepeatFilter(std::size_t window = 4096) : window_(window) {}

  // True when (writer, source time, bytes) was seen in the last `window` samples; otherwise
  // remembers it and returns false.
  bool repeat(std::uint64_t writer, std::int64_t source_time_ns, std::string_view bytes) {
    std::uint64_t key = std::hash<std::string_view>{}(bytes);
    const auto mix = [&key](std::uint64_t v) { key ^= v + 0x9e3779b97f4a7c15ULL + (key << 6) + (key >> 2); };
    mix(std::hash<std::uint64_t>{}(writer));
    mix(std::hash<std::int64_t>{}(source_time_ns));
    if (keys_.count(key) != 0) return true;
    keys_.insert(key);
    order_.push_back(key);
    if (order_.size() > window_) {
      keys_.erase(keys_.find(order_.front()));
      order_.pop_front();
    }
    return false;
  }

 private:
  std::size_t window_;
  std::deque<std::uint64_t> order_;
  std::unordered_multiset<std::uint64_t> keys_;
};

}  // namespace despin::ground
