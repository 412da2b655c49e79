#include "history.hpp"

namespace despin::console {

void History::add(std::uint32_t channel, HistorySample s) {
  std::lock_guard lock(mu_);
  if (max_age_.count() <= 0 || max_bytes_ == 0) return;  // history off
  const std::size_t size = s.payload->size();
  if (size > max_bytes_) return;
  const std::uint64_t now = s.log_time_ns;
  auto& q = by_channel_[channel];
  q.push_back(std::move(s));
  bytes_ += size;
  while (bytes_ > max_bytes_ && drop_oldest_locked()) {
  }
  const std::uint64_t age = static_cast<std::uint64_t>(max_age_.count());
  while (!q.empty() && !keeps(channel, q) && now > age && q.front().log_time_ns < now - age) {
    bytes_ -= q.front().payload->size();
    q.pop_front();
  }
}

bool History::drop_oldest_locked() {
  std::deque<HistorySample>* oldest = nullptr;
  for (auto& [c, q] : by_channel_)
    if (!q.empty() && !keeps(c, q) && (!oldest || q.front().log_time_ns < oldest->front().log_time_ns)) oldest = &q;
  if (!oldest) return false;
  bytes_ -= oldest->front().payload->size();
  oldest->pop_front();
  ++evicted_;
  return true;
}

std::vector<HistorySample> History::samples(std::uint32_t channel) const {
  std::lock_guard lock(mu_);
  auto it = by_channel_.find(channel);
  if (it == by_channel_.end()) return {};
  return {it->second.begin(), it->second.end()};
}

void History::prune(std::uint64_t now_ns) {
  std::lock_guard lock(mu_);
  const std::uint64_t age = static_cast<std::uint64_t>(max_age_.count());
  if (now_ns <= age) return;
  for (auto& [c, q] : by_channel_)
    while (!q.empty() && !keeps(c, q) && q.front().log_time_ns < now_ns - age) {
      bytes_ -= q.front().payload->size();
      q.pop_front();
    }
}

void History::set_latched(std::uint32_t channel) {
  std::lock_guard lock(mu_);
  latched_.insert(channel);
}

void History::clear_unlatched() {
  std::lock_guard lock(mu_);
  for (auto& [c, q] : by_channel_)
    while (!q.empty() && !keeps(c, q)) {
      bytes_ -= q.front().payload->size();
      q.pop_front();
    }
}

std::size_t History::count(std::uint32_t channel) const {
  std::lock_guard lock(mu_);
  auto it = by_channel_.find(channel);
  return it == by_channel_.end() ? 0 : it->second.size();
}

std::size_t History::bytes() const {
  std::lock_guard lock(mu_);
  return bytes_;
}

std::uint64_t History::evicted() const {
  std::lock_guard lock(mu_);
  return evicted_;
}

}  // namespace despin::console
