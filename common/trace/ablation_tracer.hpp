// Ablation tracer core: what one laser pulse does to the target (DESIGN §3).
// No DDS; deterministic for any thread count (fixed blocks, fixed-order reduction).
#pragma once

#include <vector>

#include "geometry/embree_scene.hpp"
#include "physics/beam.hpp"
#include "physics/material.hpp"

namespace despin::trace {

// Pointing and position disturbances of one pulse.
struct Disturbance {
  double jitter_angle_1_rad = 0.0;  // rotation of the beam axis about beam-frame e1
  double jitter_angle_2_rad = 0.0;  // about e2
  Vec3 servicer_offset_N_m = Vec3::Zero();  // true laser position = nominal + offset
  Vec3 target_offset_N_m = Vec3::Zero();    // true target CoM = origin + offset
};

struct PulseInput {
  Quat q_BN = Quat::Identity();             // target attitude at the pulse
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
  std::vector<HitRecord> hit_points;   // when record_hits
};

struct TracerConfig {
  int block_size = 1024;  // rays per reduction block (fixed: results do not depend on threads)
  int max_threads = 0;    // 0 = all cores (TBB default)
};

class AblationTracer {
 public:
  AblationTracer(const geometry::EmbreeScene& scene, const physics::MaterialLibrary& materials,
                 const physics::BeamConfig& beam, TracerConfig cfg = {});
  PulseOutput fire(const PulseInput& in) const;
  const physics::RayBundle& bundle() const { return bundle_; }

 private:
  const geometry::EmbreeScene& scene_;
  const physics::MaterialLibrary& materials_;
  physics::RayBundle bundle_;
  physics::PulseSpec pulse_;
  TracerConfig cfg_;
};

}  // namespace despin::trace
