#include "mission/runs/inproc_run.hpp"

#include <algorithm>

#include "mission/cores/firing_chain.hpp"
#include "mission/estimation/estimator_config.hpp"
#include "mission/runs/closed_loop_run.hpp"
#include "mission/runs/pulse_join.hpp"

namespace despin::mission {

SummaryInputs initial_summary_inputs(const scenario::LoadedScenario& scn, const StopRule& stop,
                                     const TwinState& initial) {
  SummaryInputs in;
  in.initial_omega_BN_B_rad_s = initial.omega_BN_B_rad_s;
  in.initial_L_N_kgm2_s = initial.L_N_kgm2_s;
  in.rep_rate_hz = scn.rep_rate_hz;
  in.efficiency_total = scn.efficiency_total;
  in.capture_rate_rad_s = stop.capture_rate_rad_s;
  return in;
}

RunResult run_inproc(const scenario::LoadedScenario& scn, const TargetModel& model,
                        const StopRule& stop, uint64_t seed, const ProgressFn& progress,
                        const MapPictureRequest* pictures) {
  if (resync_policy(scn) != ResyncPolicy::kNone) return run_closed_loop(scn, model, stop, seed, progress);
  TwinCore twin(twin_config(scn, model));
  JitterCore jitter(jitter_config(scn, seed));
  optimise::AimOptimiser optimiser(model.scene(), scn.materials, model.tracer(),
                                   optimiser_config(scn));
  const Vec3 laser_N = scn.laser_position_N_m;
  FiringChain firing(scn, model);  // commanded aim -> steered, fired beam
  PulseJoiner join({.lockstep = true, .max_seq = stop.max_pulses});
  std::vector<Vec3> earlier_aims_B_m;  // for the map pictures

  RunResult out;
  out.summary_inputs = initial_summary_inputs(scn, stop, twin.state());
  uint64_t k = 0;
  for (; k < stop.max_pulses; ++k) {
    const TwinState state = twin.state();                           // 1. twin state k
    if (stop.until_capture && state.omega_BN_B_rad_s.norm() < stop.capture_rate_rad_s) break;
    join.add_state(state, k, false);
    const trace::Disturbance dist = jitter.at(state.seq);           // 2. disturbance k
    const optimise::AimDecision aim = optimiser.step(               // 3. aim k (commanded)
        {state.seq, state.q_BN, state.omega_BN_B_rad_s, laser_N});
    join.add_aim(state.seq, aim);
    if (pictures != nullptr &&
        std::find(pictures->seqs.begin(), pictures->seqs.end(), state.seq) != pictures->seqs.end()) {
      write_map_pictures(optimiser.maps(), optimiser_config(scn).robust, state.seq, earlier_aims_B_m, aim,
                         pictures->dir);
    }
    const auto result = firing.fire(state, aim, dist);              // 4. pulse k (or held)
    if (pictures != nullptr && result && !aim.hold_fire) earlier_aims_B_m.push_back(aim.aim_point_B_m);
    join.add_result(state.seq, result ? *result : trace::PulseOutput{}, !result);
    twin.step(result ? result->delta_L_N_kgm2_s : Vec3::Zero());   // 5. apply, propagate
    if (progress) progress(k + 1, stop.max_pulses);
  }
  join.add_state(twin.state(), k, true);  // the state after the last pulse ends the run
  out.records = join.join().records;
  out.summary_inputs.final_omega_BN_B_rad_s = twin.state().omega_BN_B_rad_s;
  out.summary_inputs.final_L_N_kgm2_s = twin.state().L_N_kgm2_s;
  return out;
}

}  // namespace despin::mission
