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

std::vector<bool> slots_overlapping_stalls(uint64_t slots, int64_t t0_ns, int64_t period_ns,
                                           const std::vector<Stall>& stalls, int64_t margin_ns) {
  std::vector<bool> out(slots, false);
  if (period_ns <= 0) return out;
  for (const Stall& s : stalls) {
    // The slots k with begin_k < s.due + s.late and end_k > s.due, begin_k = t0 + k·P − margin,
    // end_k = t0 + (k+1)·P + margin.
    const int64_t from = s.due_ns - margin_ns - t0_ns;  // end_k > due  <=>  (k+1)·P > from
    const int64_t to = s.due_ns + s.late_ns + margin_ns - t0_ns;  // begin_k < due + late <=> k·P < to
    const int64_t k_first = from >= 0 ? from / period_ns : -((-from + period_ns - 1) / period_ns);  // floor
    for (int64_t k = std::max<int64_t>(k_first, 0); k < static_cast<int64_t>(slots) && k * period_ns < to; ++k)
      out[static_cast<size_t>(k)] = true;
  }
  return out;
}

MissCoincidence classify_misses(const std::vector<uint64_t>& missed_seqs, uint64_t slots, int64_t t0_ns,
                                int64_t period_ns, const std::vector<Stall>& stalls, int64_t margin_ns) {
  const auto overlaps_stall = [&](uint64_t k) {
    const int64_t begin = t0_ns + static_cast<int64_t>(k) * period_ns - margin_ns;
    const int64_t end = t0_ns + static_cast<int64_t>(k + 1) * period_ns + margin_ns;
    return std::any_of(stalls.begin(), stalls.end(),
                       [&](const Stall& s) { return s.due_ns < end && s.due_ns + s.late_ns > begin; });
  };
  const std::vector<bool> stalled = slots_overlapping_stalls(slots, t0_ns, period_ns, stalls, margin_ns);
  MissCoincidence out;
  out.misses = missed_seqs.size();
  out.slots = slots;
  out.slots_with_stall = static_cast<uint64_t>(std::count(stalled.begin(), stalled.end(), true));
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
