// despin-console --mcap FILE: a recording instead of the domain. The file is opened and its
// data-section CRC checked first (a corrupt file is refused before anything is served, as
// despin-replay does); a thread then hands every message, in file order, to the console
// with its recorded log time, paced by the recorded log times divided by the rate (0: as
// fast as possible). Pause, rate and seek are the PlaybackControl of playback_parameters.hpp
// (the page's and Foxglove's parameters): a seek re-reads the file from the start, hands out
// nothing before the target but, first, the last message before it of each backfill topic
// (the scenario, the run command, the target mesh: what a view needs to stand), then goes on
// from the first message at or after the target. At the end it waits for a seek or the stop.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "mcap/reader.hpp"
#include "playback_parameters.hpp"

namespace despin::console {

class McapPlayback : public PlaybackControl {
 public:
  // topic, log time [ns], the recorded bytes
  using Handler = std::function<void(const std::string& topic, std::uint64_t log_time_ns, const std::vector<std::uint8_t>&)>;

  // Throws naming the file on a bad or corrupt recording. on_seek runs on the playback
  // thread when a seek starts, before anything of the new position is handed out.
  McapPlayback(const std::string& path, double rate, Handler on_message, std::function<void()> on_seek = {});
  ~McapPlayback() override;
  McapPlayback(const McapPlayback&) = delete;
  McapPlayback& operator=(const McapPlayback&) = delete;

  // Whether the recording has a channel on this topic.
  bool has_topic(std::string_view topic) const;
  void start();
  void stop();
  bool done() const { return done_.load(); }   // every message handed over
  std::uint64_t played() const { return played_.load(); }

  PlaybackState state() const override;
  void set_paused(bool paused) override;
  void set_rate(double rate) override;
  void seek(double offset_s) override;

 private:
  struct Stopped {};
  struct Restart {};
  void play();
  void wait_due(std::uint64_t log_ns);  // throws Stopped / Restart
  mcap::Reader reader_;
  Handler on_message_;
  std::function<void()> on_seek_;
  std::uint64_t first_ns_ = 0, last_ns_ = 0;
  std::atomic<double> rate_;
  std::atomic<bool> paused_{false}, reanchor_{true}, restart_{false};
  std::atomic<std::uint64_t> seek_ns_{0}, seeks_{0}, position_ns_{0};
  std::atomic<bool> stop_{false}, done_{false};
  std::atomic<std::uint64_t> played_{0};
  std::chrono::steady_clock::time_point anchor_wall_;  // playback thread only
  std::uint64_t anchor_log_ns_ = 0;
  std::thread thread_;
};

}  // namespace despin::console
