#include "jitter_service.hpp"

#include "mission/core_configs.hpp"
#include "wire_convert.hpp"

namespace despin::services {

JitterService::JitterService(dds::Participant& participant, ServiceShell& shell,
                             const scenario::LoadedScenario& scn)
    : state_in_(participant), disturbance_out_(participant), shell_(shell),
      core_(mission::jitter_config(scn, scn.proto.run().seed())) {
  state_in_.on_data([this] { shell_.wakeup().notify(); });
}

void JitterService::on_state(const despin::TwinState& s) {
  if (s.target_id() != shell_.target_id() || s.end_of_run()) return;
  ++counters_.samples_in;
  if (!last_ || last_->seq() != s.seq()) {
    // Pure function of (seed, seq): the same numbers as the in-process run.
    last_ = to_wire(core_.at(s.seq()), s.seq(), s.t_s(), shell_.target_id());
  }
  disturbance_out_.write(*last_);
  ++counters_.samples_out;
  counters_.last_seq = s.seq();
  counters_.t_s = s.t_s();
}

int JitterService::run() {
  if (!shell_.wait_until_ready([&] {
        std::string m = missing_peers("TwinState writer (despin-twin)", state_in_.status().matched_writers, 1);
        if (m.empty()) m = missing_peers("PointingDisturbance readers (tracer, observers)",
                                         disturbance_out_.status().matched_readers,
                                         1 + shell_.options().observers);
        return m;
      })) {
    return 0;
  }
  if (!shell_.wait_for_start(counters_)) return 0;
  last_readers_ = disturbance_out_.status().matched_readers;
  while (!shell_.stopping()) {
    const uint64_t gen = shell_.wakeup().generation();
    shell_.poll_control();
    const int readers = disturbance_out_.status().matched_readers;
    if (readers > last_readers_ && last_) disturbance_out_.write(*last_);  // a late reader
    last_readers_ = readers;
    bool any = false;
    while (auto s = state_in_.take()) {
      on_state(*s);
      any = true;
    }
    shell_.beat(shell_.paused() ? despin::SERVICE_PAUSED : despin::SERVICE_RUNNING, counters_);
    if (!any) shell_.wakeup().wait(gen, std::chrono::steady_clock::now() + std::chrono::milliseconds(50));
  }
  shell_.beat(despin::SERVICE_STOPPING, counters_, {}, true);
  return 0;
}

}  // namespace despin::services
