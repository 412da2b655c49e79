// The one pulse join: the streams of the pulse cycle (TwinState k, AimCommand k, PulseResult k,
// in any order, repeats allowed) into one PulseRecord per pulse. The in-process run, the
// supervisor of the distributed run and `despin report` (from a recording) all build their
// pulses.csv through it, so the three cannot disagree (docs/architecture.md, "pulse join").
//
// Rule for every pulse k < end (end = seq of the state flagged end_of_run):
//   - TwinState k and k+1 must be there; pulse k was applied iff the twin's pulses_applied
//     grew from state k to state k+1;
//   - an applied pulse needs its AimCommand k and its PulseResult k: a missing one is an error
//     naming the sample and the seq;
//   - a pulse the twin did not apply is a deadline miss (real time: a held record with the aim
//     if one arrived); in lockstep it is an error ("lockstep twin skipped pulse k").
// The first sample of each (topic, seq) counts; later repeats (a service re-sending its last
// sample to a late reader) are ignored. Pure: no DDS, no I/O.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mission/cores/twin_core.hpp"
#include "mission/runs/pulse_record.hpp"
#include "optimise/aim_optimiser.hpp"
#include "trace/ablation_tracer.hpp"

namespace despin::mission {

// A gap in the streams: names the topic and the seq (e.g. "PulseResult 73 missing").
class PulseJoinError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Fills a record from the state before the pulse, the aim and the pulse's result
// (nullptr: no pulse, a held record).
PulseRecord make_record(const TwinState& state, const optimise::AimDecision& aim,
                        const trace::PulseOutput* result);

struct PulseJoinOptions {
  bool lockstep = true;        // a pulse the twin skipped is an error (else a deadline miss)
  uint64_t max_seq = UINT64_MAX;  // a sample beyond this is an error (the run's bound)
  // A stream without an end_of_run state (a recording cut short) ends at its last state
  // instead of being an error; Joined::truncated says so.
  bool allow_truncated = false;
};

class PulseJoiner {
 public:
  explicit PulseJoiner(PulseJoinOptions options = {});
  // Room for seqs 0 .. n-1 up front: a real-time observer then never reallocates (and copies
  // the whole run so far) inside a slot. Address space only until a slot is filled.
  void reserve(uint64_t n) { slots_.reserve(n); }
  // From now on a stream without an end_of_run state ends at its last state (a failed run).
  void allow_truncated() { options_.allow_truncated = true; }

  // pulses_applied: the twin's count of applied PulseResults when it published the state.
  // false: a repeat of an already joined (topic, seq), ignored.
  bool add_state(const TwinState& state, uint64_t pulses_applied, bool end_of_run);
  bool add_aim(uint64_t seq, const optimise::AimDecision& aim);
  // held: the tracer did not fire (hold fire); the result's values are ignored then.
  bool add_result(uint64_t seq, const trace::PulseOutput& result, bool held);

  std::optional<uint64_t> end_seq() const { return end_seq_; }
  uint64_t last_state_seq() const { return last_state_seq_; }
  // True when every sample the rule needs up to the end is there.
  bool complete() const;
  // The first missing sample ("AimCommand 73 missing"), or "" when complete.
  std::string first_gap() const;
  // The states of the applied pulses that have a fired PulseResult but no AimCommand: the aim
  // reached the tracer and nobody else (its writer died between its sends; docs/faults.md).
  // A held result is not among them: its aim may have been the operator's HOLD FIRE.
  std::vector<TwinState> states_of_aims_lost_after_firing() const;

  struct Joined {
    std::vector<PulseRecord> records;  // seq 0 .. end-1
    TwinState first, last;             // state 0 and the end state
    uint64_t deadline_misses = 0;      // pulses the twin did not apply (real time only)
    std::vector<uint64_t> missed_seqs;  // their seqs
    bool truncated = false;            // no end_of_run state: ends at the last state
  };
  // Throws PulseJoinError naming the first gap.
  Joined join() const;

 private:
  struct Aim {  // what a record keeps of an AimDecision
    bool hold_fire = true;
    Vec3 aim_dir_N = Vec3::Zero(), aim_point_B_m = Vec3::Zero();
  };
  struct Slot {
    std::optional<TwinState> state;
    uint64_t pulses_applied = 0;
    std::optional<Aim> aim;
    std::optional<trace::PulseOutput> result;  // without hit points
    bool held = false;
  };
  Slot& slot(uint64_t seq, const char* what);
  std::string gap(uint64_t k, uint64_t end) const;  // "" when pulse k has what the rule needs
  std::optional<uint64_t> end() const;  // end_of_run, or the last state when truncation is allowed

  PulseJoinOptions options_;
  std::vector<Slot> slots_;
  std::optional<uint64_t> end_seq_;
  uint64_t last_state_seq_ = 0;
};

}  // namespace despin::mission
