// The whole de-spin's pulse (docs/forecast.md): a pulse from the response model (RollModel
// lookup at the attitude, the twin's propagation) against a pulse of the exact fast cycle
// (optimiser + tracer + propagation), both measured in the same iteration on DMSP. Reports
// both rates, their ratio, and the wall time the 228 M pulses of DMSP's de-spin would take at
// the model's rate.
#include <benchmark/benchmark.h>

#include <chrono>

#include "forecast/response_builder.hpp"
#include "mission/runs/pulse_sources.hpp"

using namespace despin;

namespace {

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";

template <class Source>
double seconds_for(Source& source, const scenario::LoadedScenario& scn, const mission::TargetModel& model, int n) {
  mission::TwinCore twin(mission::twin_config(scn, model));
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    const mission::PulseRecord r = source.pulse(twin.state());
    twin.step(r.delta_L_N_kgm2_s);
  }
  benchmark::DoNotOptimize(twin.state());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_ModelVsExact(benchmark::State& state) {
  const auto scn = scenario::load_scenario(kDmsp, {{"optimiser.map_packets", "true"},
                                                   {"optimiser.candidate_rays", "1000"},
                                                   {"laser.ray_sampling", "RAY_SAMPLING_EQUAL_ENERGY"},
                                                   {"laser.rays_per_pulse", "8000"}});
  const mission::TargetModel model(scn);
  // One real cell (its size does not change the lookup's cost), used for every roll and elevation.
  optimise::AimOptimiser opt(model.scene(), scn.materials, model.tracer(), mission::optimiser_config(scn));
  const forecast::ResponseGrid slice = forecast::build_response_grid(
      opt, {&model.tracer(), scn.laser_position_N_m, scn.initial_state.omega_BN_B, 0.0, {}}, {128, 1, 0.0, 0.0});
  forecast::RollModel roll(0.5 * M_PI / 180.0, 0.25 * M_PI / 180.0, scn.laser_position_N_m,
                          [&](int, int, double, double) { return slice; });
  mission::ModelPulseSource model_source(roll, scn);
  mission::ExactPulseSource exact_source(scn, model, 1);
  const int n_exact = 380, n_model = 380 * 1000;
  double t_exact = 0.0, t_model = 0.0;
  for (auto _ : state) {
    exact_source.reset();
    t_exact += seconds_for(exact_source, scn, model, n_exact);
    t_model += seconds_for(model_source, scn, model, n_model);
  }
  const double it = static_cast<double>(state.iterations());
  const double exact_rate = n_exact * it / t_exact, model_rate = n_model * it / t_model;
  state.counters["exact_pulses_per_s"] = exact_rate;
  state.counters["model_pulses_per_s"] = model_rate;
  state.counters["model_over_exact"] = model_rate / exact_rate;
  state.counters["dmsp_despin_wall_s"] = 228e6 / model_rate;  // ≈ 52.8 days at 50 Hz
}

}  // namespace

BENCHMARK(BM_ModelVsExact)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK_MAIN();
