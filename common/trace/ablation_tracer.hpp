// Ablation tracer core: what one laser pulse does to the target (docs/physics.md).
// No DDS; deterministic for any thread count (fixed blocks, fixed-order reduction).
//
// Per pulse: the disturbed beam pose (beam_pose.hpp) places the ray bundle in N; each ray is
// rotated into the body frame B (v_B = q_BN⁻¹ v_N) and traced against the mesh; only the
// first hit counts. At a hit with outward normal n̂_B, depth z = (hit − o)·a along the beam
// axis and incidence cos i = −dir·n̂:
//   Φ_L = bundle.fluence_at(ray, z),  Φ_S = Φ_L cos i,  c_m = material.coupling(Φ_S, pulse),
//   Δp_B = −n̂_B c_m E_ray,  ΔL_B = r_B × Δp_B   (r_B the hit point, about the centre of mass).
// A back-facing hit (cos i ≤ 0) takes the ray's energy but ablates nothing (c_m = 0).
// Faces whose material is irradiable: false count as restricted energy; their impulse counts.
#pragma once

#include <memory>
#include <vector>

#include "geometry/embree_scene.hpp"
#include "physics/beam.hpp"
#include "physics/material.hpp"
#include "trace/beam_pose.hpp"
#include "trace/ray_query.hpp"

namespace despin::trace {

struct PulseInput {
  Quat q_BN = Quat::Identity();             // target attitude at the pulse (v_N = q_BN · v_B)
  Vec3 laser_position_N_m{-80.0, 0.0, 0.0}; // nominal
  Vec3 aim_dir_N{1.0, 0.0, 0.0};            // nominal beam axis (unit)
  Disturbance disturbance;
  bool record_hits = false;
};

struct HitRecord {
  Vec3 r_B_m;
  double phi_S_J_cm2;
  double energy_J;
  int material;
};

struct PulseOutput {
  Vec3 delta_p_N_Ns = Vec3::Zero();
  Vec3 delta_p_B_Ns = Vec3::Zero();
  Vec3 delta_L_N_kgm2_s = Vec3::Zero();
  Vec3 delta_L_B_kgm2_s = Vec3::Zero();
  // energy_fired = clipped + on_target + restricted + missed
  double energy_fired_J = 0.0;
  double energy_clipped_J = 0.0;
  double energy_on_target_J = 0.0;     // on irradiable faces
  double energy_restricted_J = 0.0;    // on irradiable: false faces (their impulse counts too)
  double energy_missed_J = 0.0;
  int hits = 0;
  double peak_fluence_J_cm2 = 0.0;     // max Φ_S over hit rays
  double mean_cm_Ns_J = 0.0;           // energy-weighted over all hit rays
  double mean_fluence_J_cm2 = 0.0;     // energy-weighted Φ_S over all hit rays (0 on back faces)
  std::vector<HitRecord> hit_points;   // when record_hits, in bundle ray order
};

struct TracerConfig {
  int block_size = 1024;  // rays per reduction block (fixed: results do not depend on threads)
  int max_threads = 0;    // 0 = all cores (TBB default)
  RayQuery query = RayQuery::kPacket16;  // Embree call style (bench/trace measures them)
};

// Throws std::invalid_argument naming the field and its allowed range.
void validate(const TracerConfig& cfg);

namespace detail {
struct ThreadArena;  // wraps a tbb::task_arena (defined in ablation_tracer.cpp)
}

class AblationTracer {
 public:
  // Keeps references to scene (and its mesh) and materials: they must outlive the tracer.
  // Throws std::invalid_argument for a bad config or a face material outside the library.
  AblationTracer(const geometry::EmbreeScene& scene, const physics::MaterialLibrary& materials,
                 const physics::BeamConfig& beam, TracerConfig cfg = {});
  // Thread-safe; bit-identical results for any max_threads at fixed block_size and query.
  PulseOutput fire(const PulseInput& in) const;
  const physics::RayBundle& bundle() const { return bundle_; }
  const TracerConfig& config() const { return cfg_; }

  // The bundle's rays (bundle().rays() order) in the body frame for this pulse: origins at
  // the laser aperture, unit directions. For baselines and diagnostics.
  void rays_B(const PulseInput& in, std::vector<Vec3>& origins_B_m,
              std::vector<Vec3>& dirs_B) const;

  struct FaceData {
    Vec3 normal_B = Vec3::UnitX();  // outward unit normal
    const physics::CouplingModel* coupling = nullptr;
    bool irradiable = true;
    int material = 0;
  };

 private:
  const geometry::EmbreeScene& scene_;
  const physics::MaterialLibrary& materials_;
  physics::RayBundle bundle_;
  physics::PulseSpec pulse_;
  TracerConfig cfg_;
  std::vector<Vec3> ray_origin_beam_m_;  // per bundle ray, beam frame, at the aperture
  std::vector<Vec3> ray_dir_beam_;
  std::vector<FaceData> faces_;
  std::shared_ptr<detail::ThreadArena> arena_;  // null when max_threads == 0
};

}  // namespace despin::trace
