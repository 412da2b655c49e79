#include "mission/inproc_run.hpp"

#include "mission/firing_chain.hpp"
#include "mission/measurement_csv.hpp"

#include <memory>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "optimise/map_pictures.hpp"

namespace despin::mission {

namespace {
// What the summary needs from the start of a run: the true initial state and the scenario's
// rate, efficiency and capture rate.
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
}  // namespace

trace::PulseInput pulse_input(const TwinState& state, const optimise::AimDecision& aim,
                              const trace::Disturbance& dist, const Vec3& laser_position_N_m) {
  trace::PulseInput in;
  in.q_BN = state.q_BN;
  in.laser_position_N_m = laser_position_N_m;
  in.aim_dir_N = aim.aim_dir_N;
  in.disturbance = dist;
  return in;
}

PulseRecord make_record(const TwinState& state, const optimise::AimDecision& aim,
                        const trace::PulseOutput* result) {
  PulseRecord r;
  r.seq = state.seq;
  r.t_s = state.t_s;
  r.omega_BN_B_rad_s = state.omega_BN_B_rad_s;
  r.L_N_kgm2_s = state.L_N_kgm2_s;
  r.held = aim.hold_fire || result == nullptr;
  r.aim_dir_N = aim.aim_dir_N;
  r.aim_point_B_m = aim.aim_point_B_m;
  if (result != nullptr) {
    r.delta_L_N_kgm2_s = result->delta_L_N_kgm2_s;
    r.delta_L_B_kgm2_s = result->delta_L_B_kgm2_s;
    r.delta_p_N_Ns = result->delta_p_N_Ns;
    r.energy_fired_J = result->energy_fired_J;
    r.energy_clipped_J = result->energy_clipped_J;
    r.energy_on_target_J = result->energy_on_target_J;
    r.energy_restricted_J = result->energy_restricted_J;
    r.energy_missed_J = result->energy_missed_J;
    r.hits = result->hits;
    r.peak_fluence_J_cm2 = result->peak_fluence_J_cm2;
    r.mean_cm_Ns_J = result->mean_cm_Ns_J;
  }
  return r;
}

void write_map_pictures(const optimise::MeritMaps& maps, bool robust, uint64_t seq,
                        const std::vector<Vec3>& earlier_aims_B_m,
                        const optimise::AimDecision& aim, const std::string& dir) {
  std::filesystem::create_directories(dir);
  optimise::MapPictureOptions opt;
  opt.overlay_points_B_m = earlier_aims_B_m;
  if (!aim.hold_fire) opt.aim_point_B_m = aim.aim_point_B_m;
  std::vector<optimise::MapKind> kinds{optimise::MapKind::kMerit, optimise::MapKind::kLx,
                                       optimise::MapKind::kLy, optimise::MapKind::kLz};
  if (robust) kinds.push_back(optimise::MapKind::kMeritFiltered);
  for (const auto kind : kinds) {
    optimise::write_map_png(maps, kind,
                            dir + "/" + std::to_string(seq) + "_" + optimise::map_name(kind) + ".png", opt);
  }
}

namespace {

// The closed loop of issue 7: the optimiser aims with the twin's estimate; the twin predicts
// the pulse's ΔL on its own state (its tracer); the plant fires the same steered aim and
// disturbance on the true state with ΔL × true k; the plant's sensors measure the truth and
// the estimator corrects the twin with what has arrived by each pulse instant.
InprocResult run_closed_loop(const scenario::LoadedScenario& scn, const TargetModel& model,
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

  InprocResult out;
  out.summary_inputs = initial_summary_inputs(scn, stop, plant.state());
  out.resync_stats.true_coupling_scale = k_true;

  for (uint64_t k = 0; k < stop.max_pulses; ++k) {
    const TwinState truth = plant.state();
    if (stop.until_capture && truth.omega_BN_B_rad_s.norm() < stop.capture_rate_rad_s) break;
    plant.sample();                                                  // sensors see the truth
    auto arrived = plant.deliver(truth.t_s);
    while (next_file < file.size() && file[next_file].arrival_s <= truth.t_s + 1e-9)
      arrived.push_back(file[next_file++].m);
    if (!arrived.empty()) twin.add(arrived);                         // resynchronise
    const TwinState state = twin.twin_state();                       // 1. twin estimate k
    const Estimate est = twin.estimate();
    ResyncRecord rr;
    rr.seq = state.seq;
    rr.t_s = state.t_s;
    rr.omega_true_B_rad_s = truth.omega_BN_B_rad_s;
    rr.omega_twin_B_rad_s = state.omega_BN_B_rad_s;
    rr.rate_error_rel = (state.omega_BN_B_rad_s - truth.omega_BN_B_rad_s).norm() /
                        truth.omega_BN_B_rad_s.norm();
    rr.attitude_error_rad = state.q_BN.angularDistance(truth.q_BN);
    rr.coupling_scale = est.coupling_scale;
    rr.coupling_scale_sigma = std::sqrt(std::max(0.0, est.P(6, 6)));
    rr.omega_sigma_rad_s = std::sqrt(std::max(0.0, est.P.block<3, 3>(3, 3).trace() / 3.0));
    rr.measurements = static_cast<uint32_t>(arrived.size());
    out.resync.push_back(rr);

    const trace::Disturbance dist = jitter.at(state.seq);            // 2. disturbance k
    const optimise::AimDecision aim = optimiser.step(                // 3. aim k
        {state.seq, state.q_BN, state.omega_BN_B_rad_s, laser_N});
    const auto predicted = twin_chain.fire(state, aim, dist);        // 4. predicted pulse
    const auto real = plant_chain.fire(truth, aim, dist);            //    and the real one
    PulseRecord rec = make_record(truth, aim, real ? &*real : nullptr);
    rec.delta_L_N_kgm2_s *= k_true;
    rec.delta_L_B_kgm2_s *= k_true;
    rec.delta_p_N_Ns *= k_true;
    rec.mean_cm_Ns_J *= k_true;
    out.records.push_back(rec);
    twin.step(predicted ? predicted->delta_L_N_kgm2_s : Vec3::Zero());  // 5. twin prediction
    plant.step(real ? real->delta_L_N_kgm2_s : Vec3::Zero());           //    truth (× k_true)
    if (progress) progress(k + 1, stop.max_pulses);
  }
  out.summary_inputs.final_omega_BN_B_rad_s = plant.state().omega_BN_B_rad_s;
  out.summary_inputs.final_L_N_kgm2_s = plant.state().L_N_kgm2_s;
  out.resync_stats.estimator = twin.counters();
  out.resync_stats.plant = plant.counters();
  out.resync_stats.file_delivered = next_file;
  return out;
}

}  // namespace

InprocResult run_inproc(const scenario::LoadedScenario& scn, const TargetModel& model,
                        const StopRule& stop, uint64_t seed, const ProgressFn& progress,
                        const MapPictureRequest* pictures) {
  if (resync_policy(scn) != ResyncPolicy::kNone) return run_closed_loop(scn, model, stop, seed, progress);
  TwinCore twin(twin_config(scn, model));
  JitterCore jitter(jitter_config(scn, seed));
  optimise::AimOptimiser optimiser(model.scene(), scn.materials, model.tracer(),
                                   optimiser_config(scn));
  const Vec3 laser_N = scn.laser_position_N_m;
  FiringChain firing(scn, model);  // commanded aim -> steered, fired beam

  InprocResult out;
  out.summary_inputs = initial_summary_inputs(scn, stop, twin.state());
  out.records.reserve(static_cast<size_t>(std::min<uint64_t>(stop.max_pulses, 1u << 22)));

  for (uint64_t k = 0; k < stop.max_pulses; ++k) {
    const TwinState state = twin.state();                           // 1. twin state k
    if (stop.until_capture && state.omega_BN_B_rad_s.norm() < stop.capture_rate_rad_s) break;
    const trace::Disturbance dist = jitter.at(state.seq);           // 2. disturbance k
    const optimise::AimDecision aim = optimiser.step(               // 3. aim k (commanded)
        {state.seq, state.q_BN, state.omega_BN_B_rad_s, laser_N});
    if (pictures != nullptr &&
        std::find(pictures->seqs.begin(), pictures->seqs.end(), state.seq) != pictures->seqs.end()) {
      std::vector<Vec3> earlier;
      for (const auto& r : out.records) {
        if (!r.held) earlier.push_back(r.aim_point_B_m);
      }
      write_map_pictures(optimiser.maps(), optimiser_config(scn).robust, state.seq, earlier, aim,
                         pictures->dir);
    }
    const auto result = firing.fire(state, aim, dist);              // 4. pulse k (or held)
    out.records.push_back(make_record(state, aim, result ? &*result : nullptr));
    twin.step(result ? result->delta_L_N_kgm2_s : Vec3::Zero());   // 5. apply, propagate
    if (progress) progress(k + 1, stop.max_pulses);
  }
  out.summary_inputs.final_omega_BN_B_rad_s = twin.state().omega_BN_B_rad_s;
  out.summary_inputs.final_L_N_kgm2_s = twin.state().L_N_kgm2_s;
  return out;
}

}  // namespace despin::mission
