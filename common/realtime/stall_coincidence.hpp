// Which deadline misses of a real-time run the machine caused (docs/hil.md, "100 Hz real
// time"): a miss whose slot overlaps a stall of the latency probe (latency_probe.hpp) happened
// while nothing of the services' priority could run on that CPU; no process design removes it.
// A miss whose slot overlaps no stall is the software's own. Pure: no clock, no threads.
//
// The slot grid is the twin's: pulse k's slot is [t0 + k·P, t0 + (k+1)·P], t0 the moment it
// published TwinState 0 (the twin's slot ends advance by exactly P from there). t0 is taken
// from the arrival times of the states at an observer: state k goes out at t0 + k·P or later,
// so min over k of (arrival_k − k·P) is t0 plus the fastest delivery (tens of µs on one host);
// the margin absorbs that.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "latency_probe.hpp"

namespace despin::realtime {

// t0 from the states' arrival times (CLOCK_MONOTONIC ns, index = seq, < 0 = not seen).
std::optional<int64_t> slot_grid_start(const std::vector<int64_t>& state_arrival_ns, int64_t period_ns);

struct MissCoincidence {
  uint64_t misses = 0;
  uint64_t coincident = 0;                 // the slot overlaps a probe stall (the machine's)
  std::vector<uint64_t> own_seqs;          // overlap none: the software's own misses
  std::vector<uint64_t> coincident_seqs;
  // Of all `slots` slots, how many overlap a stall: a miss of the software's own would be put
  // down to the machine by chance with probability slots_with_stall / slots.
  uint64_t slots = 0, slots_with_stall = 0;
};

// Per slot k < slots: whether [t0 + k·P − margin, t0 + (k+1)·P + margin] overlaps a stall of
// any CPU (a stall covers [due, due + late]). The slots left false are those in which every
// thread of the probe's priority could run within the stall threshold: the software's own
// latency is what it shows there.
std::vector<bool> slots_overlapping_stalls(uint64_t slots, int64_t t0_ns, int64_t period_ns,
                                           const std::vector<Stall>& stalls, int64_t margin_ns);

// missed_seqs: the pulses the twin did not apply, of `slots` slots; stalls of every CPU;
// margin_ns widens each slot on both sides (the error of t0).
MissCoincidence classify_misses(const std::vector<uint64_t>& missed_seqs, uint64_t slots, int64_t t0_ns,
                                int64_t period_ns, const std::vector<Stall>& stalls, int64_t margin_ns);

}  // namespace despin::realtime
