// The console's ring buffer: the last `max_age` of every channel's samples (receive time),
// bounded by `max_bytes` over all channels (the oldest sample of all goes first), so a
// client that subscribes late first gets what it missed (docs/console.md, "history").
// Thread-safe (one mutex): the server appends and reads on its I/O thread, the console's
// poll loop prunes and asks for sizes.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

namespace despin::console {

struct HistorySample {
  std::uint64_t log_time_ns;
  std::shared_ptr<const std::vector<std::uint8_t>> payload;
};

class History {
 public:
  History(std::chrono::nanoseconds max_age, std::size_t max_bytes) : max_age_(max_age), max_bytes_(max_bytes) {}

  // Appends one sample (log times per channel non-decreasing) and drops what exceeds the bounds.
  void add(std::uint32_t channel, HistorySample s);
  // The channel's samples, oldest first.
  std::vector<HistorySample> samples(std::uint32_t channel) const;
  // Drops every sample older than now_ns - max_age.
  void prune(std::uint64_t now_ns);
  std::size_t count(std::uint32_t channel) const;
  std::size_t bytes() const;
  std::uint64_t evicted() const;  // samples dropped for the byte bound
  // A latched channel keeps its newest sample whatever its age and the byte bound (the
  // target mesh of the 3D view: a late subscriber must still get it).
  void set_latched(std::uint32_t channel);
  // Drops every sample but the newest of each latched channel.
  void clear_unlatched();

 private:
  bool drop_oldest_locked();  // false: nothing may go
  const std::chrono::nanoseconds max_age_;
  const std::size_t max_bytes_;
  mutable std::mutex mu_;
  bool keeps(std::uint32_t channel, const std::deque<HistorySample>& q) const { return q.size() == 1 && latched_.count(channel); }
  std::map<std::uint32_t, std::deque<HistorySample>> by_channel_;
  std::set<std::uint32_t> latched_;
  std::size_t bytes_ = 0;
  std::uint64_t evicted_ = 0;
};

}  // namespace despin::console
