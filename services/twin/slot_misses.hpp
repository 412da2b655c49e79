// Why each real-time slot was missed (docs/hil.md, "100 Hz real time"): the twin applies at the
// end of pulse k's slot whatever PulseResult k has arrived; a slot without it is a deadline
// miss. Each miss is put down to the stage that was late:
//   twin late    the twin's own slot check ran more than half a slot late: it was not on a
//                CPU — "preempted" when its thread was switched out involuntarily meanwhile
//                (another task of the same or higher priority), else "not woken" (its wakeup
//                waited: a non-preemptible kernel path, a blocking call); the line of each
//                miss also says how much CPU the twin's thread used since its previous check
//                (busy on its own work, or off the CPU);
//   state late   TwinState k went out more than half a slot after the slot began (the twin
//                catching up after a stall, or its publication itself slow);
//   answer late  the state was on time: jitter, optimiser or tracer did not answer in the slot.
// The twin says the totals and the first misses when it stops.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace despin::services {

class SlotMisses {
 public:
  explicit SlotMisses(double period_s) : half_slot_s_(period_s / 2) {}
  // TwinState seq was published `late_s` after its slot began.
  void state_published(uint64_t seq, double late_s);
  // The slot check of pulse seq ran `late_s` after the slot's end; `missed`: no result.
  void slot_checked(uint64_t seq, double late_s, bool missed);
  uint64_t misses() const { return twin_preempted_ + twin_not_woken_ + state_late_ + answer_late_; }
  std::string summary() const;  // "N deadline misses: ..." ("" without misses)

 private:
  double half_slot_s_;
  uint64_t state_seq_ = 0;
  double state_late_s_ = 0.0;
  long switches_at_check_ = -1;  // the thread's involuntary context switches at the last check
  double cpu_at_check_s_ = 0.0;   // the thread's CPU time at the last check
  std::chrono::steady_clock::time_point at_check_{};
  uint64_t twin_preempted_ = 0, twin_not_woken_ = 0, state_late_ = 0, answer_late_ = 0;
  double worst_check_late_s_ = 0.0;
  uint64_t worst_seq_ = 0;
  std::vector<std::string> first_;  // the first misses, each with its figures
};

}  // namespace despin::services
