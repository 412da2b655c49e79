#include "slot_misses.hpp"

#include <sys/resource.h>

#include <ctime>
#include <cstdio>

namespace despin::services {

namespace {
long involuntary_switches() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return u.ru_nivcsw;
}
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

void SlotMisses::state_published(uint64_t seq, double late_s) {
  state_seq_ = seq;
  state_late_s_ = late_s;
}

void SlotMisses::slot_checked(uint64_t seq, double late_s, bool missed) {
  const long switches = involuntary_switches();
  const bool preempted = switches_at_check_ >= 0 && switches > switches_at_check_;
  const double cpu_s = thread_cpu_s();
  const auto now = std::chrono::steady_clock::now();
  const double cpu_used_ms = (cpu_s - cpu_at_check_s_) * 1e3;
  const double since_ms = std::chrono::duration<double, std::milli>(now - at_check_).count();
  switches_at_check_ = switches;
  cpu_at_check_s_ = cpu_s;
  at_check_ = now;
  if (!missed) return;
  const char* why;
  if (late_s > half_slot_s_) {
    why = preempted ? "twin late (preempted)" : "twin late (not woken)";
    ++(preempted ? twin_preempted_ : twin_not_woken_);
  } else if (state_seq_ == seq && state_late_s_ > half_slot_s_) {
    why = "state late";
    ++state_late_;
  } else {
    why = "answer late";
    ++answer_late_;
  }
  if (late_s > worst_check_late_s_) {
    worst_check_late_s_ = late_s;
    worst_seq_ = seq;
  }
  if (first_.size() < 10) {
    char b[224];
    std::snprintf(b, sizeof b,
                  "seq %llu %s: slot checked %.2f ms late, state out %.2f ms into its slot, twin on CPU %.2f ms "
                  "of the %.2f ms since its previous check",
                  static_cast<unsigned long long>(seq), why, late_s * 1e3,
                  state_seq_ == seq ? state_late_s_ * 1e3 : -1.0, cpu_used_ms, since_ms);
    first_.push_back(b);
  }
}

std::string SlotMisses::summary() const {
  if (misses() == 0) return {};
  char b[320];
  std::snprintf(b, sizeof b,
                "%llu deadline misses: twin late %llu (preempted %llu, not woken %llu), state late %llu, answer late "
                "%llu; worst slot check %.1f ms late at seq %llu",
                static_cast<unsigned long long>(misses()),
                static_cast<unsigned long long>(twin_preempted_ + twin_not_woken_),
                static_cast<unsigned long long>(twin_preempted_), static_cast<unsigned long long>(twin_not_woken_),
                static_cast<unsigned long long>(state_late_), static_cast<unsigned long long>(answer_late_),
                worst_check_late_s_ * 1e3, static_cast<unsigned long long>(worst_seq_));
  std::string s = b;
  for (const auto& f : first_) s += "\n  " + f;
  return s;
}

}  // namespace despin::services
