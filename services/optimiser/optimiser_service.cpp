#include "optimiser_service.hpp"

#include "mission/cores/core_configs.hpp"
#include "kit/state_driven_loop.hpp"
#include "wire/wire_convert.hpp"

namespace despin::services {

const char* const OptimiserService::kHelp = R"(despin-optimiser: aim selection of the pulse cycle (docs/architecture.md, paper §4.2, §5.2, §5.3).

On TwinState k renders the merit maps of the target as seen from the laser, applies the
scenario's merit expression (and, in robust mode, erosion and low-pass by the jitter RMS of
the scenario), and publishes AimCommand k: the beam axis in N and the aim point in B, or hold
fire when no pixel is aimable or while the operator's HOLD FIRE is on (RunControl, counted in
the heartbeat's detail). Every --merit-map-every pulses it also publishes a downsampled
MeritMap for consoles. A repeated TwinState k gives the same AimCommand k again.)";

void OptimiserService::add_flags(CLI::App& app, Options& options) {
  app.add_option("--merit-map-every", options.merit_map_every, "publish a MeritMap every N pulses (0: never)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--merit-map-size", options.merit_map_size, "MeritMap downsampled to at most N x N")
      ->check(CLI::Range(1, 4096));
}

OptimiserService::OptimiserService(dds::Participant& participant, ServiceShell& shell,
                                   const scenario::LoadedScenario& scn, OptimiserOptions options)
    : state_in_(participant), aim_out_(participant), map_out_(participant), shell_(shell),
      options_(options), laser_position_N_m_(scn.laser_position_N_m), model_(scn),
      core_(model_.scene(), scn.materials, model_.tracer(), mission::optimiser_config(scn)) {
  state_in_.on_data([this] { shell_.wakeup().notify(); });
}

void OptimiserService::on_state(const despin::TwinState& w) {
  if (w.target_id() != shell_.target_id() || w.end_of_run()) return;
  ++counters_.samples_in;
  if (!last_ || last_->seq() != w.seq()) {
    const mission::TwinState s = from_wire(w);
    optimise::AimDecision aim;  // hold fire by default
    aim.seq = s.seq;
    if (shell_.fire_held()) {
      ++held_by_operator_;  // the operator's HOLD FIRE: no aim, the pulse is held (docs/console.md)
    } else {
      aim = core_.step({s.seq, s.q_BN, s.omega_BN_B_rad_s, laser_position_N_m_});
    }
    last_ = to_wire(aim, s.t_s, shell_.target_id());
    aim_out_.write(*last_);
    if (options_.merit_map_every > 0 && s.seq % static_cast<uint64_t>(options_.merit_map_every) == 0) {
      publish_map(s.seq, s.t_s);
    }
  } else {
    aim_out_.write(*last_);
  }
  ++counters_.samples_out;
  counters_.last_seq = w.seq();
  counters_.t_s = w.t_s();
}

void OptimiserService::publish_map(uint64_t seq, double t_s) {
  const optimise::MeritMaps& m = core_.maps();
  if (m.n <= 0) return;
  const auto& merit = m.merit_filtered.empty() ? m.merit : m.merit_filtered;
  const auto& valid = m.valid_eroded.empty() ? m.valid : m.valid_eroded;
  if (merit.size() != static_cast<size_t>(m.n) * m.n || valid.size() != merit.size()) return;
  const int stride = (m.n + options_.merit_map_size - 1) / options_.merit_map_size;
  const int n = m.n / stride;
  despin::MeritMap out;
  out.seq(seq);
  out.t_s(t_s);
  out.target_id(shell_.target_id());
  out.n(static_cast<uint32_t>(n));
  out.pixel_pitch_rad(m.pixel_pitch_rad * stride);
  out.merit().resize(static_cast<size_t>(n) * n);
  out.valid().resize(static_cast<size_t>(n) * n);
  for (int i = 0; i < n; ++i) {      // row i: image "up" axis (v)
    for (int j = 0; j < n; ++j) {    // column j: u
      const int src = m.index(j * stride, i * stride);
      out.merit()[static_cast<size_t>(i) * n + j] = merit[src];
      out.valid()[static_cast<size_t>(i) * n + j] = valid[src];
    }
  }
  map_out_.write(out);
}

int OptimiserService::run() {
  return run_state_driven(shell_, state_in_, aim_out_, last_, counters_,
                          [this](const despin::TwinState& s) { on_state(s); },
                          [this] { return held_by_operator_ ? "held by operator: " + std::to_string(held_by_operator_) + " pulses"
                                                            : std::string(); });
}

}  // namespace despin::services
