// despin-console --mcap FILE: a recording instead of the domain. The file is opened and its
// data-section CRC checked first (a corrupt file is refused before anything is served, as
// despin-replay does); a thread then hands every message, in file order, to the console
// with its recorded log time, paced by the recorded log times divided by `rate` (0: as fast
// as possible). Messages on topics the console does not serve are skipped and counted.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "mcap/reader.hpp"

namespace despin::console {

class McapPlayback {
 public:
  // topic, log time [ns], the recorded bytes
  using Handler = std::function<void(const std::string& topic, std::uint64_t log_time_ns, const std::vector<std::uint8_t>&)>;

  // Throws naming the file on a bad or corrupt recording.
  McapPlayback(const std::string& path, double rate, Handler on_message);
  ~McapPlayback();
  McapPlayback(const McapPlayback&) = delete;
  McapPlayback& operator=(const McapPlayback&) = delete;

  // Whether the recording has a channel on this topic.
  bool has_topic(std::string_view topic) const;
  void start();
  void stop();
  bool done() const { return done_.load(); }   // every message handed over
  std::uint64_t played() const { return played_.load(); }

 private:
  void play();
  mcap::Reader reader_;
  double rate_;
  Handler on_message_;
  std::atomic<bool> stop_{false}, done_{false};
  std::atomic<std::uint64_t> played_{0};
  std::thread thread_;
};

}  // namespace despin::console
