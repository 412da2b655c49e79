// Tracer throughput against raw Embree over the same rays, in the same run (docs/architecture.md).
//
// BM_TracePulse/<rays>/<threads>/<query>: one full pulse per iteration (ray generation,
// Embree, shading, reduction) on the DMSP 5D-2 model, the target spinning 0.95° per pulse
// about body z as in the reference scenario (7.6 s period, 50 Hz). Interleaved with every
// pulse, the same B-frame rays go through a plain single-threaded rtcIntersect1 loop.
// Counters:
//   rays_per_s       tracer rays per second (per pulse: bundle rays / latency)
//   raw_rays_per_s   rtcIntersect1 loop over the same rays
//   ratio_vs_raw     rays_per_s / raw_rays_per_s   (> 1: faster than the single-ray loop)
//   p50_ms, p99_ms   per-pulse tracer latency percentiles over all iterations
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/embree_scene.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/mesh_loader.hpp"
#include "physics/coupling.hpp"
#include "scenario/material_library_loader.hpp"
#include "trace/ablation_tracer.hpp"

namespace {

using despin::Quat;
using despin::Vec3;
namespace geometry = despin::geometry;
namespace physics = despin::physics;
namespace trace = despin::trace;

const char* const kMeshPath = DESPIN_SOURCE_DIR "/meshes/dmsp-5d2/dmsp-5d2.obj";
const char* const kMaterialsPath = DESPIN_SOURCE_DIR "/deploy/materials.pbtxt";

physics::MaterialLibrary fallback_library() {
  physics::PaperFitParams p;
  p.a_J_cm2 = physics::PaperFitCoupling::a_for_peak(6.5, 1.54, 0.56);
  p.b = 1.0;
  p.b = physics::PaperFitCoupling::b_for_peak_value(p, 6.5, 23e-6, {1064e-9, 8e-9});
  physics::MaterialLibrary lib;
  lib.add({"aluminium", true, std::make_shared<physics::PaperFitCoupling>(p), "bench fallback"});
  return lib;
}

geometry::TargetMesh fallback_box() {
  geometry::TargetMesh m;
  m.source_path = "<bench box 1.2 x 1.4 x 3.6 m>";
  m.material_names = {"aluminium"};
  const Vec3 lo(-0.6, -0.7, -1.8), hi(0.6, 0.7, 1.8);
  for (int i = 0; i < 8; ++i)
    m.vertices_m.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                              (i & 4) ? hi.z() : lo.z());
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  m.face_material.assign(m.triangles.size(), 0);
  return m;
}

// The target shared by every benchmark: built once.
struct Target {
  physics::MaterialLibrary library;
  geometry::TargetMesh mesh;
  std::unique_ptr<geometry::EmbreeScene> scene;
  std::string label;

  Target() {
    try {
      if (!std::filesystem::exists(kMeshPath)) throw std::runtime_error("no mesh file");
      library = despin::scenario::load_material_library(kMaterialsPath);
      mesh = geometry::load_target_mesh(kMeshPath, library);
      try {
        const geometry::MassProperties mp = geometry::compute_mass_properties(mesh, 800.0);
        geometry::move_to_principal_frame(mesh, mp);
      } catch (const std::exception&) {
        // an open mesh: keep the file's frame
      }
      label = "dmsp-5d2 (" + std::to_string(mesh.triangles.size()) + " faces)";
    } catch (const std::exception& e) {
      std::cerr << "bench_trace: DMSP model unavailable (" << e.what() << "); using a box\n";
      library = fallback_library();
      mesh = fallback_box();
      label = "box fallback";
    }
    scene = std::make_unique<geometry::EmbreeScene>(mesh);
  }
};

Target& target() {
  static Target t;
  return t;
}

trace::PulseInput pulse(int k) {
  trace::PulseInput in;
  const double angle = 2.0 * 3.14159265358979323846 / (7.6 * 50.0) * k;  // 0.95° per pulse
  in.q_BN = Quat(Eigen::AngleAxisd(angle, Vec3::UnitZ()));
  in.aim_dir_N = (Vec3(0.0, 0.05, 0.3) - in.laser_position_N_m).normalized();
  return in;
}

// rtcIntersect1 over the given rays, single-threaded; returns the hit count.
int raw_embree(RTCScene scene, const std::vector<Vec3>& org, const std::vector<Vec3>& dir) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  int hits = 0;
  for (size_t i = 0; i < org.size(); ++i) {
    RTCRayHit rh;
    rh.ray.org_x = static_cast<float>(org[i].x());
    rh.ray.org_y = static_cast<float>(org[i].y());
    rh.ray.org_z = static_cast<float>(org[i].z());
    rh.ray.tnear = 0.0f;
    rh.ray.dir_x = static_cast<float>(dir[i].x());
    rh.ray.dir_y = static_cast<float>(dir[i].y());
    rh.ray.dir_z = static_cast<float>(dir[i].z());
    rh.ray.time = 0.0f;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &ctx, &rh);
    hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
  }
  return hits;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const size_t i = static_cast<size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}

void BM_TracePulse(benchmark::State& state) {
  Target& t = target();
  physics::BeamConfig beam;  // reference beam (docs/physics.md): 420 mJ, w0 1.43 mm at 80 m
  beam.rays_per_pulse = static_cast<int>(state.range(0));
  beam.focus_distance_m = 70.0;  // w ≈ 2.8 mm at the target: footprints cross several faces
  trace::TracerConfig cfg;
  cfg.max_threads = static_cast<int>(state.range(1));
  cfg.query = static_cast<trace::RayQuery>(state.range(2));
  const trace::AblationTracer tracer(*t.scene, t.library, beam, cfg);
  const double n_rays = static_cast<double>(tracer.bundle().rays().size());

  std::vector<Vec3> org, dir;
  std::vector<double> latency_s;
  double tracer_s = 0.0, raw_s = 0.0;
  int k = 0, hits = 0;
  for (auto _ : state) {
    const trace::PulseInput in = pulse(k++);
    const auto t0 = std::chrono::steady_clock::now();
    const trace::PulseOutput out = tracer.fire(in);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(out.delta_L_B_kgm2_s);
    tracer.rays_B(in, org, dir);
    const auto t2 = std::chrono::steady_clock::now();
    const int raw_hits = raw_embree(t.scene->handle(), org, dir);
    const auto t3 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(raw_hits);
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(dt);
    latency_s.push_back(dt);
    tracer_s += dt;
    raw_s += std::chrono::duration<double>(t3 - t2).count();
    hits += out.hits;
  }
  const double pulses = static_cast<double>(latency_s.size());
  state.counters["rays_per_s"] = n_rays * pulses / tracer_s;
  state.counters["raw_rays_per_s"] = n_rays * pulses / raw_s;
  state.counters["ratio_vs_raw"] = raw_s / tracer_s;
  state.counters["p50_ms"] = 1e3 * percentile(latency_s, 0.50);
  state.counters["p99_ms"] = 1e3 * percentile(latency_s, 0.99);
  state.counters["hit_fraction"] = hits / (n_rays * pulses);
  state.SetLabel(t.label + ", " + trace::to_string(cfg.query) + ", threads " +
                 (cfg.max_threads == 0 ? std::string("all") : std::to_string(cfg.max_threads)));
}

void query_styles(benchmark::internal::Benchmark* b) {
  for (int rays : {20000, 100000}) {
    for (int q = static_cast<int>(trace::RayQuery::kSingle);
         q <= static_cast<int>(trace::RayQuery::kStream); ++q) {
      b->Args({rays, 1, q});
    }
    b->Args({rays, 0, static_cast<int>(trace::RayQuery::kPacket16)});
    b->Args({rays, 0, static_cast<int>(trace::RayQuery::kSingle)});
  }
}

BENCHMARK(BM_TracePulse)
    ->Apply(query_styles)
    ->ArgNames({"rays", "threads", "query"})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
