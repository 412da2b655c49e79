// In-process DMSP pulse cycle: pulses/s at the reference settings (128² map, 20k-ray beam,
// 8 candidates) and where the time goes (map + candidates in the optimiser, the pulse's
// trace, the twin's propagation). Ratios are against baselines measured in the same run:
// real time at 50 Hz, and raw Embree rtcIntersect1 over as many rays as one cycle traces.
// BM_FastVsReference runs one revolution with today's algorithm (the reference) and one with
// the fast cycle (docs/performance.md) in the same iteration and reports both rates, their
// ratio and both runs' ΔL_z per revolution.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <embree3/rtcore.h>

#include <chrono>
#include <utility>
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

// The fast cycle's options over the scenario's (docs/performance.md): packet-query map,
// candidates ranked with a 1 000-ray equal-energy beam; arg 1 also fires the pulse with
// 8 000 equal-energy rays instead of the scenario's 20 000 equal-area ones.
std::vector<scenario::Override> fast_options(bool fast_pulse) {
  std::vector<scenario::Override> o{{"optimiser.map_packets", "true"},
                                    {"optimiser.candidate_rays", "1000"}};
  if (fast_pulse) {
    o.push_back({"laser.ray_sampling", "RAY_SAMPLING_EQUAL_ENERGY"});
    o.push_back({"laser.rays_per_pulse", "8000"});
  }
  return o;
}

double delta_Lz_per_rev(const mission::RunResult& r) {
  double s = 0.0;
  for (const auto& p : r.records) s += p.delta_L_N_kgm2_s.z();
  return s;  // the run is one revolution
}

void BM_FastVsReference(benchmark::State& state) {
  Fixture& ref = fixture();
  const scenario::LoadedScenario fast_scn = scenario::load_scenario(kDmsp, fast_options(state.range(0) != 0));
  const mission::TargetModel fast_model(fast_scn);
  const mission::StopRule stop = mission::stop_rule(ref.scn);  // one revolution, 380 pulses
  double t_ref = 0, t_fast = 0, lz_ref = 0, lz_fast = 0;
  uint64_t pulses = 0;
  // Alternate which cycle runs first, so a change of machine load between the two halves of
  // an iteration does not always favour the same one.
  bool ref_first = true;
  auto timed = [](const auto& run) {
    const auto t0 = std::chrono::steady_clock::now();
    auto r = run();
    return std::make_pair(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                          std::move(r));
  };
  for (auto _ : state) {
    auto run_ref = [&] { return mission::run_inproc(ref.scn, ref.model, stop, 1); };
    auto run_fast = [&] { return mission::run_inproc(fast_scn, fast_model, stop, 1); };
    auto a = ref_first ? timed(run_ref) : timed(run_fast);
    auto b = ref_first ? timed(run_fast) : timed(run_ref);
    if (!ref_first) std::swap(a, b);
    ref_first = !ref_first;
    t_ref += a.first;
    t_fast += b.first;
    lz_ref = delta_Lz_per_rev(a.second);
    lz_fast = delta_Lz_per_rev(b.second);
    pulses += a.second.records.size();
  }
  state.counters["ref_pulses_per_s"] = static_cast<double>(pulses) / t_ref;
  state.counters["fast_pulses_per_s"] = static_cast<double>(pulses) / t_fast;
  state.counters["speedup"] = t_ref / t_fast;
  state.counters["ref_dLz_g_m2_s"] = lz_ref * 1e3;
  state.counters["fast_dLz_g_m2_s"] = lz_fast * 1e3;
  state.counters["dLz_rel_diff"] = (lz_fast - lz_ref) / std::abs(lz_ref);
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
BENCHMARK(BM_FastVsReference)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(4)->UseRealTime();
BENCHMARK(BM_OptimiserStep)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TracerFire)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TwinStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RawEmbreeCycleRays)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
