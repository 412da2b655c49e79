#include "mission/runs/closed_loop_run.hpp"

#include "mission/cores/firing_chain.hpp"
#include "mission/estimation/estimator_config.hpp"
#include "mission/estimation/measurement_csv.hpp"
#include "mission/runs/pulse_join.hpp"

namespace despin::mission {

trace::PulseOutput scaled_by_coupling(trace::PulseOutput traced, double k) {
  traced.delta_L_N_kgm2_s *= k;
  traced.delta_L_B_kgm2_s *= k;
  traced.delta_p_N_Ns *= k;
  traced.delta_p_B_Ns *= k;
  traced.mean_cm_Ns_J *= k;
  return traced;
}

RunResult run_closed_loop(const scenario::LoadedScenario& scn, const TargetModel& model,
                             const StopRule& stop, uint64_t seed, const ProgressFn& progress) {
  TwinEstimator twin(estimator_config(scn, model));
  PlantCore plant(plant_config(scn, model, seed));
  JitterCore jitter(jitter_config(scn, seed));
  optimise::AimOptimiser optimiser(model.scene(), scn.materials, model.tracer(), optimiser_config(scn));
  const Vec3 laser_N = scn.laser_position_N_m;
  FiringChain twin_chain(scn, model);   // the onboard prediction
  FiringChain plant_chain(scn, model);  // the same mirror commands, fired on the truth
  const double k_true = plant.config().coupling_scale;
  std::vector<TimedMeasurement> file;  // real measurements, sorted by arrival
  if (!scn.proto.resync().measurement_csv_path().empty())
    file = read_measurement_csv(scn.proto.resync().measurement_csv_path());
  size_t next_file = 0;
  PulseJoiner truth_join({.lockstep = true, .max_seq = stop.max_pulses});  // the truth's pulses

  RunResult out;
  out.summary_inputs = initial_summary_inputs(scn, stop, plant.state());
  out.resync_stats.true_coupling_scale = k_true;

  uint64_t k = 0;
  for (; k < stop.max_pulses; ++k) {
    const TwinState truth = plant.state();
    if (stop.until_capture && truth.omega_BN_B_rad_s.norm() < stop.capture_rate_rad_s) break;
    truth_join.add_state(truth, k, false);
    plant.sample();                                                  // sensors see the truth
    auto arrived = plant.deliver(truth.t_s);
    while (next_file < file.size() && file[next_file].arrival_s <= truth.t_s + 1e-9)
      arrived.push_back(file[next_file++].m);
    if (!arrived.empty()) twin.add(arrived);                         // resynchronise
    const TwinState state = twin.twin_state();                       // 1. twin estimate k
    out.resync.push_back(resync_row(state, truth, estimate_figures(twin.estimate()),
                                    static_cast<uint32_t>(arrived.size())));

    const trace::Disturbance dist = jitter.at(state.seq);            // 2. disturbance k
    const optimise::AimDecision aim = optimiser.step(                // 3. aim k
        {state.seq, state.q_BN, state.omega_BN_B_rad_s, laser_N});
    truth_join.add_aim(state.seq, aim);
    const auto predicted = twin_chain.fire(state, aim, dist);        // 4. predicted pulse
    const auto real = plant_chain.fire(truth, aim, dist);            //    and the real one
    truth_join.add_result(truth.seq, real ? scaled_by_coupling(*real, k_true) : trace::PulseOutput{}, !real);
    twin.step(predicted ? predicted->delta_L_N_kgm2_s : Vec3::Zero());  // 5. twin prediction
    plant.step(real ? real->delta_L_N_kgm2_s : Vec3::Zero());           //    truth (× k_true)
    if (progress) progress(k + 1, stop.max_pulses);
  }
  truth_join.add_state(plant.state(), k, true);
  out.records = truth_join.join().records;
  out.summary_inputs.final_omega_BN_B_rad_s = plant.state().omega_BN_B_rad_s;
  out.summary_inputs.final_L_N_kgm2_s = plant.state().L_N_kgm2_s;
  out.resync_stats.estimator = twin.counters();
  out.resync_stats.plant = plant.counters();
  out.resync_stats.file_delivered = next_file;
  return out;
}

}  // namespace despin::mission
