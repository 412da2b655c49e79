#include "jitter_service.hpp"

#include "mission/cores/core_configs.hpp"
#include "kit/state_driven_loop.hpp"
#include "wire/wire_convert.hpp"

namespace despin::services {

const char* const JitterService::kHelp = R"(despin-jitter: pointing and position disturbances of the pulse cycle (docs/architecture.md).

On TwinState k publishes PointingDisturbance k: the two beam-jitter angles (OU processes) and
the servicer and target position errors of pulse k. Every value is a pure function of the
scenario seed and k (counter-based noise), never of timing, so a repeated or late TwinState
gives the same disturbance; the last one is published again for a reader that matches late.)";

void JitterService::add_flags(CLI::App& app, Options& options) {
  (void)app;
  (void)options;
}

JitterService::JitterService(dds::Participant& participant, ServiceShell& shell,
                             const scenario::LoadedScenario& scn, Options)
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
  return run_state_driven(shell_, state_in_, disturbance_out_, last_, counters_,
                          
                          [this](const despin::TwinState& s) { on_state(s); });
}

}  // namespace despin::services
