#include "mcap_playback.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "mcap/data_crc.hpp"

namespace despin::console {
namespace {
using Clock = std::chrono::steady_clock;
// What a seek replays of the time before its target: the last message of each of these.
bool backfill_topic(const std::string& t) {
  return t == "despin_ScenarioAnnouncement" || t == "despin_RunControl" || t == "/despin/scene/target";
}
}  // namespace

McapPlayback::McapPlayback(const std::string& path, double rate, Handler on_message, std::function<void()> on_seek)
    : reader_(mcap::Reader::open(path)), on_message_(std::move(on_message)), on_seek_(std::move(on_seek)), rate_(rate) {
  if (rate < 0) throw std::invalid_argument("--rate " + std::to_string(rate) + ": allowed range >= 0 (0: as fast as possible)");
  mcap::require_data_crc(reader_.bytes(), path);
  bool any = false;
  reader_.for_each_message([&](const mcap::Channel&, const mcap::Message& m) {
    first_ns_ = any ? std::min(first_ns_, m.log_time_ns) : m.log_time_ns;
    last_ns_ = any ? std::max(last_ns_, m.log_time_ns) : m.log_time_ns;
    any = true;
  });
  position_ns_ = first_ns_;
}

McapPlayback::~McapPlayback() { stop(); }

bool McapPlayback::has_topic(std::string_view topic) const {
  for (const auto& [id, c] : reader_.channels())
    if (c.topic == topic) return true;
  return false;
}

void McapPlayback::start() {
  if (!thread_.joinable()) thread_ = std::thread([this] { play(); });
}

void McapPlayback::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

PlaybackState McapPlayback::state() const {
  PlaybackState s;
  s.paused = paused_;
  s.rate = rate_;
  s.position_s = static_cast<double>(position_ns_ - first_ns_) * 1e-9;
  s.duration_s = static_cast<double>(last_ns_ - first_ns_) * 1e-9;
  s.seek_s = static_cast<double>(seek_ns_) * 1e-9;
  s.seeks = seeks_;
  s.done = done_;
  return s;
}

void McapPlayback::set_paused(bool paused) {
  paused_ = paused;
  reanchor_ = true;
}

void McapPlayback::set_rate(double rate) {
  rate_ = rate;
  reanchor_ = true;
}

void McapPlayback::seek(double offset_s) {
  seek_ns_ = static_cast<std::uint64_t>(std::max(0.0, offset_s) * 1e9);
  restart_ = true;
}

void McapPlayback::wait_due(std::uint64_t log_ns) {
  while (true) {
    if (stop_) throw Stopped{};
    if (restart_) throw Restart{};
    if (paused_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    if (reanchor_.exchange(false)) {
      anchor_wall_ = Clock::now();
      anchor_log_ns_ = std::min<std::uint64_t>(position_ns_, log_ns);
    }
    const double rate = rate_;
    if (rate <= 0) return;
    const auto due = anchor_wall_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                        static_cast<double>(log_ns - anchor_log_ns_) * 1e-9 / rate));
    const auto now = Clock::now();
    if (now >= due) return;
    std::this_thread::sleep_for(std::min<Clock::duration>(due - now, std::chrono::milliseconds(20)));
  }
}

void McapPlayback::play() {
  while (!stop_) {
    const bool seeking = restart_.exchange(false);
    const std::uint64_t from = seeking ? first_ns_ + seek_ns_ : 0;
    if (seeking) {
      ++seeks_;
      done_ = false;
      if (on_seek_) on_seek_();
    }
    reanchor_ = true;
    std::map<std::string, std::pair<std::uint64_t, std::vector<std::uint8_t>>> backfill;
    bool backfilled = !seeking;
    auto hand_backfill = [&] {
      std::vector<std::pair<std::uint64_t, std::string>> order;
      for (const auto& [t, m] : backfill) order.push_back({m.first, t});
      std::sort(order.begin(), order.end());
      for (const auto& [ns, t] : order) on_message_(t, ns, backfill[t].second);
      backfilled = true;
    };
    try {
      reader_.for_each_message([&](const mcap::Channel& c, const mcap::Message& m) {
        if (stop_) throw Stopped{};
        if (restart_) throw Restart{};
        if (m.log_time_ns < from) {
          if (backfill_topic(c.topic)) backfill[c.topic] = {m.log_time_ns, m.data};
          return;
        }
        if (!backfilled) {
          hand_backfill();
          position_ns_ = m.log_time_ns;
        }
        wait_due(m.log_time_ns);
        on_message_(c.topic, m.log_time_ns, m.data);
        position_ns_ = m.log_time_ns;
        ++played_;
      });
      if (!backfilled) hand_backfill();
    } catch (const Stopped&) {
      return;
    } catch (const Restart&) {
      restart_ = true;
      continue;
    }
    done_ = true;
    while (!stop_ && !restart_) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace despin::console
