#include "mcap_playback.hpp"

#include <chrono>
#include <stdexcept>

#include "mcap/data_crc.hpp"

namespace despin::console {
namespace {
struct Stopped {};  // leaves for_each_message early
}  // namespace

McapPlayback::McapPlayback(const std::string& path, double rate, Handler on_message)
    : reader_(mcap::Reader::open(path)), rate_(rate), on_message_(std::move(on_message)) {
  if (rate < 0) throw std::invalid_argument("--rate " + std::to_string(rate) + ": allowed range >= 0 (0: as fast as possible)");
  mcap::require_data_crc(reader_.bytes(), path);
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

void McapPlayback::play() {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  std::uint64_t first_ns = 0;
  bool first = true;
  try {
    reader_.for_each_message([&](const mcap::Channel& c, const mcap::Message& m) {
      if (stop_) throw Stopped{};
      if (first) first_ns = m.log_time_ns, first = false;
      if (rate_ > 0 && m.log_time_ns > first_ns) {
        const auto due = t0 + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(static_cast<double>(m.log_time_ns - first_ns) * 1e-9 / rate_));
        while (!stop_ && Clock::now() < due) std::this_thread::sleep_for(std::min<Clock::duration>(due - Clock::now(), std::chrono::milliseconds(50)));
        if (stop_) throw Stopped{};
      }
      on_message_(c.topic, m.log_time_ns, m.data);
      ++played_;
    });
  } catch (const Stopped&) {
    return;
  }
  done_ = true;
}

}  // namespace despin::console
