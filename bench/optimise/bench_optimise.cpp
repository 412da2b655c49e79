// Aim optimiser throughput: AimOptimiser::step at 128² (pulses/s), split into the map
// (n² one-ray casts + merit) and the full-beam candidates, against the raw Embree
// rtcIntersect1 cost of the same n² rays measured in the same run (docs/architecture.md: figures are
// ratios against a baseline). Target: meshes/dmsp-5d2 in its principal frame, else a box.
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>

#include "geometry/mass_properties.hpp"
#include "geometry/mesh_loader.hpp"
#include "optimise/aim_optimiser.hpp"
#include "physics/coupling.hpp"
#include "scenario/material_library_loader.hpp"

namespace {

using namespace despin;
using Clock = std::chrono::steady_clock;

const char* const kMesh = DESPIN_SOURCE_DIR "/meshes/dmsp-5d2/dmsp-5d2.obj";
const char* const kMaterials = DESPIN_SOURCE_DIR "/deploy/materials.pbtxt";
const Vec3 kLaser(-80.0, 0.0, 0.0);

physics::MaterialLibrary box_library() {
  const physics::PulseSpec pulse{1064e-9, 8e-9};
  physics::PaperFitParams p;
  p.a_J_cm2 = physics::PaperFitCoupling::a_for_peak(6.5, p.threshold_J_cm2, p.c);
  p.b = 1.0;
  p.b = physics::PaperFitCoupling::b_for_peak_value(p, 6.5, 23e-6, pulse);
  physics::MaterialLibrary lib;
  lib.add({"aluminium", true, std::make_shared<physics::PaperFitCoupling>(p), "bench"});
  return lib;
}

geometry::TargetMesh box_mesh() {  // 1.4 × 1.2 × 3 m, all aluminium
  geometry::TargetMesh m;
  m.source_path = "<bench box>";
  m.material_names = {"aluminium"};
  const Vec3 h(0.7, 0.6, 1.5);
  for (int i = 0; i < 8; ++i) {
    m.vertices_m.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                              (i & 4) ? h.z() : -h.z());
  }
  const int q[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : q) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  m.face_material.assign(m.triangles.size(), 0);
  return m;
}

// Everything the benchmarks share, built once (mesh before scene before tracer).
struct Setup {
  physics::MaterialLibrary library;
  geometry::TargetMesh mesh;
  std::unique_ptr<geometry::EmbreeScene> scene;
  std::unique_ptr<trace::AblationTracer> tracer;
  std::string label;

  Setup() {
    try {
      if (!std::filesystem::exists(kMesh)) throw std::runtime_error("no mesh file");
      library = scenario::load_material_library(kMaterials);
      mesh = geometry::load_target_mesh(kMesh, library);
      geometry::move_to_principal_frame(mesh, geometry::compute_mass_properties(mesh, 800.0));
      label = "dmsp-5d2 (" + std::to_string(mesh.triangles.size()) + " faces)";
    } catch (const std::exception& e) {
      std::cerr << "bench_optimise: DMSP model unavailable (" << e.what() << "); using a box\n";
      library = box_library();
      mesh = box_mesh();
      label = "box";
    }
    scene = std::make_unique<geometry::EmbreeScene>(mesh);
    tracer = std::make_unique<trace::AblationTracer>(*scene, library, physics::BeamConfig{});
  }
};

Setup& setup() {
  static Setup s;
  return s;
}

// Pulse k of a +z flat spin at 7.6 s, 50 Hz (0.95° per pulse).
optimise::OptimiserInput input(uint64_t k) {
  const double angle = 2.0 * units::kPi / (7.6 * 50.0) * static_cast<double>(k);
  return {k, Quat(Eigen::AngleAxisd(angle, Vec3::UnitZ())), Vec3(0, 0, 0.8267), kLaser};
}

optimise::OptimiserConfig config(int n) {
  optimise::OptimiserConfig c;
  c.map_resolution = n;
  return c;
}

// The n² map rays through raw rtcIntersect1, parallel over rows like the map. Returns hits.
int raw_intersect(const optimise::MeritMaps& maps, const Quat& q_BN) {
  const RTCScene scene = setup().scene->handle();
  const Quat q_NB = q_BN.conjugate();
  const Vec3 o = q_NB * kLaser;
  std::vector<int> row_hits(static_cast<size_t>(maps.n), 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, maps.n), [&](const tbb::blocked_range<int>& r) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (int v = r.begin(); v != r.end(); ++v) {
      for (int u = 0; u < maps.n; ++u) {
        const Vec3 d = q_NB * maps.direction_N(u, v);
        RTCRayHit rh{};
        rh.ray.org_x = static_cast<float>(o.x());
        rh.ray.org_y = static_cast<float>(o.y());
        rh.ray.org_z = static_cast<float>(o.z());
        rh.ray.dir_x = static_cast<float>(d.x());
        rh.ray.dir_y = static_cast<float>(d.y());
        rh.ray.dir_z = static_cast<float>(d.z());
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = std::numeric_limits<float>::infinity();
        rh.ray.mask = 0xFFFFFFFFu;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &ctx, &rh);
        row_hits[static_cast<size_t>(v)] += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
    }
  });
  int hits = 0;
  for (int h : row_hits) hits += h;
  return hits;
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Whole step: pulses/s.
void BM_OptimiserStep(benchmark::State& state) {
  Setup& s = setup();
  optimise::AimOptimiser opt(*s.scene, s.library, *s.tracer, config(static_cast<int>(state.range(0))));
  uint64_t k = 0;
  for (auto _ : state) {
    const optimise::AimDecision d = opt.step(input(k++));
    benchmark::DoNotOptimize(d.merit);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(s.label);
}

// One iteration = map alone, then the whole step, then the raw Embree baseline, each timed.
void BM_StepBreakdown(benchmark::State& state) {
  Setup& s = setup();
  const int n = static_cast<int>(state.range(0));
  const optimise::OptimiserConfig cfg = config(n);
  optimise::AimOptimiser opt(*s.scene, s.library, *s.tracer, cfg);
  const optimise::MeritExpression merit(cfg.merit_expression);
  optimise::MeritMaps maps;
  double t_map = 0, t_step = 0, t_raw = 0;
  int hits = 0, candidates = 0;
  uint64_t k = 0;
  for (auto _ : state) {
    const optimise::OptimiserInput in = input(k++);
    optimise::MapRenderInput r;
    r.q_BN = in.q_BN;
    r.omega_BN_B_rad_s = in.omega_BN_B_rad_s;
    r.laser_position_N_m = in.laser_position_N_m;
    r.energy_J = s.tracer->bundle().energy_fired_J() - s.tracer->bundle().energy_clipped_J();
    r.n = n;
    auto t0 = Clock::now();
    optimise::render_merit_maps(*s.scene, s.library, s.tracer->bundle().caustic(), merit, r, maps);
    t_map += seconds_since(t0);
    t0 = Clock::now();
    const optimise::AimDecision d = opt.step(in);
    t_step += seconds_since(t0);
    candidates += d.candidates_evaluated;
    t0 = Clock::now();
    hits += raw_intersect(maps, in.q_BN);
    t_raw += seconds_since(t0);
  }
  const double it = static_cast<double>(state.iterations());
  state.counters["map_ms"] = 1e3 * t_map / it;
  state.counters["candidates_ms"] = 1e3 * (t_step - t_map) / it;
  state.counters["step_ms"] = 1e3 * t_step / it;
  state.counters["raw_rtcIntersect1_ms"] = 1e3 * t_raw / it;
  state.counters["map_over_raw"] = t_map / t_raw;
  state.counters["step_over_raw"] = t_step / t_raw;
  state.counters["pulses_per_s"] = it / t_step;
  state.counters["map_hit_fraction"] = hits / (it * n * n);
  state.counters["candidates_per_step"] = candidates / it;
  state.SetLabel(s.label + ", " + std::to_string(s.tracer->bundle().rays().size()) +
                 " rays per candidate");
}

BENCHMARK(BM_OptimiserStep)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StepBreakdown)->Arg(128)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
