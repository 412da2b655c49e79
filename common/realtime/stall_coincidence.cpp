#include "stall_coincidence.hpp"

#include <algorithm>

namespace despin::realtime {

std::optional<int64_t> slot_grid_start(const std::vector<int64_t>& state_arrival_ns, int64_t period_ns) {
  std::optional<int64_t> t0;
  for (size_t k = 0; k < state_arrival_ns.size(); ++k) {
    if (state_arrival_ns[k] < 0) continue;
    const int64_t t = state_arrival_ns[k] - static_cast<int64_t>(k) * period_ns;
    if (!t0 || t < *t0) t0 = t;
  }
  return t0;
}

MissCoincidence classify_misses(const std::vector<uint64_t>& missed_seqs, uint64_t slots, int64_t t0_ns,
                                int64_t period_ns, const std::vector<Stall>& stalls, int64_t margin_ns) {
  const auto overlaps_stall = [&](uint64_t k) {
    const int64_t begin = t0_ns + static_cast<int64_t>(k) * period_ns - margin_ns;
    const int64_t end = t0_ns + static_cast<int64_t>(k + 1) * period_ns + margin_ns;
    return std::any_of(stalls.begin(), stalls.end(),
                       [&](const Stall& s) { return s.due_ns < end && s.due_ns + s.late_ns > begin; });
  };
  MissCoincidence out;
  out.misses = missed_seqs.size();
  out.slots = slots;
  for (uint64_t k = 0; k < slots; ++k) out.slots_with_stall += overlaps_stall(k) ? 1 : 0;
  for (uint64_t k : missed_seqs) {
    if (overlaps_stall(k)) {
      ++out.coincident;
      out.coincident_seqs.push_back(k);
    } else {
      out.own_seqs.push_back(k);
    }
  }
  return out;
}

}  // namespace despin::realtime
