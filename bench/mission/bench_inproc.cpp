// In-process DMSP pulse cycle: pulses/s at the reference settings (128² map, 20k-ray beam,
// 8 candidates) and where the time goes (map + candidates in the optimiser, the pulse's
// trace, the twin's propagation). Ratios are against baselines measured in the same run:
// real time at 50 Hz, and raw Embree rtcIntersect1 over as many rays as one cycle traces.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <embree3/rtcore.h>

#include <chrono>
#include <cmath>

#include "mission/cores/firing_chain.hpp"
#include "mission/runs/inproc_run.hpp"

using namespace despin;

namespace {

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";

struct Fixture {
  scenario::LoadedScenario scn = scenario::load_scenario(kDmsp);
  mission::TargetModel model{scn};
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// The attitudes of one revolution, so every benchmark sees the same mix of views.
std::vector<mission::TwinState> revolution_states(Fixture& f, int n) {
  mission::TwinCore twin(mission::twin_config(f.scn, f.model));
  std::vector<mission::TwinState> out;
  const int stride = std::max(1, 380 / n);
  for (int k = 0; k < 380 && static_cast<int>(out.size()) < n; ++k) {
    if (k % stride == 0) out.push_back(twin.state());
    twin.step(Vec3::Zero());
  }
  return out;
}

void BM_InprocCycle(benchmark::State& state) {
  Fixture& f = fixture();
  const mission::StopRule stop{static_cast<uint64_t>(state.range(0)), false, 0.0};
  uint64_t pulses = 0;
  for (auto _ : state) {
    const auto r = mission::run_inproc(f.scn, f.model, stop, 1);
    pulses += r.records.size();
    benchmark::DoNotOptimize(r.records.back().delta_L_N_kgm2_s);
  }
  state.counters["pulses_per_s"] = benchmark::Counter(static_cast<double>(pulses), benchmark::Counter::kIsRate);
  state.counters["x_realtime_50Hz"] =
      benchmark::Counter(static_cast<double>(pulses) / 50.0, benchmark::Counter::kIsRate);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  state.counters["peak_rss_MB"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
}

void BM_OptimiserStep(benchmark::State& state) {
  Fixture& f = fixture();
  optimise::AimOptimiser opt(f.model.scene(), f.scn.materials, f.model.tracer(), mission::optimiser_config(f.scn));
  const auto states = revolution_states(f, 38);
  size_t i = 0;
  for (auto _ : state) {
    const auto& s = states[i++ % states.size()];
    benchmark::DoNotOptimize(opt.step({s.seq, s.q_BN, s.omega_BN_B_rad_s, f.scn.laser_position_N_m}));
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_TracerFire(benchmark::State& state) {
  Fixture& f = fixture();
  optimise::AimOptimiser opt(f.model.scene(), f.scn.materials, f.model.tracer(), mission::optimiser_config(f.scn));
  const auto states = revolution_states(f, 38);
  std::vector<trace::PulseInput> inputs;
  for (const auto& s : states) {
    const auto aim = opt.step({s.seq, s.q_BN, s.omega_BN_B_rad_s, f.scn.laser_position_N_m});
    inputs.push_back(mission::pulse_input(s, aim, {}, f.scn.laser_position_N_m));
  }
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f.model.tracer().fire(inputs[i++ % inputs.size()]));
  state.counters["rays_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * f.model.tracer().bundle().rays().size(), benchmark::Counter::kIsRate);
}

void BM_TwinStep(benchmark::State& state) {
  Fixture& f = fixture();
  mission::TwinCore twin(mission::twin_config(f.scn, f.model));
  for (auto _ : state) {
    twin.step(Vec3(0, 0, -1e-6));
    benchmark::DoNotOptimize(twin.state());
  }
}

// Baseline: raw single-ray Embree over the rays one cycle traces (map n² + (candidates + 1)
// full beams), aimed at the target centre with the tracer's own bundle geometry.
void BM_RawEmbreeCycleRays(benchmark::State& state) {
  Fixture& f = fixture();
  const auto cfg = mission::optimiser_config(f.scn);
  const size_t beam = f.model.tracer().bundle().rays().size();
  const size_t n_rays = static_cast<size_t>(cfg.map_resolution) * cfg.map_resolution +
                        (static_cast<size_t>(cfg.candidates) + 1) * beam;
  trace::PulseInput in;
  in.aim_dir_N = (Vec3(0, 0, 1.0) - f.scn.laser_position_N_m).normalized();
  std::vector<Vec3> o, d;
  f.model.tracer().rays_B(in, o, d);
  RTCIntersectContext ctx;
  for (auto _ : state) {
    int hits = 0;
    for (size_t i = 0; i < n_rays; ++i) {
      const size_t j = i % o.size();
      RTCRayHit rh{};
      rh.ray.org_x = static_cast<float>(o[j].x());
      rh.ray.org_y = static_cast<float>(o[j].y());
      rh.ray.org_z = static_cast<float>(o[j].z());
      rh.ray.dir_x = static_cast<float>(d[j].x());
      rh.ray.dir_y = static_cast<float>(d[j].y());
      rh.ray.dir_z = static_cast<float>(d[j].z());
      rh.ray.tnear = 0.0f;
      rh.ray.tfar = INFINITY;
      rh.ray.mask = 0xFFFFFFFFu;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcInitIntersectContext(&ctx);
      rtcIntersect1(f.model.scene().handle(), &ctx, &rh);
      hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    }
    benchmark::DoNotOptimize(hits);
  }
  state.counters["cycles_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rays_per_cycle"] = static_cast<double>(n_rays);
}

}  // namespace

BENCHMARK(BM_InprocCycle)->Arg(380)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_OptimiserStep)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TracerFire)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TwinStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RawEmbreeCycleRays)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
