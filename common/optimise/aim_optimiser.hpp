// Aim optimiser core (paper §4.2, §5.2, §5.3; docs/physics.md "Optimiser"). No DDS.
//
// step(): render the merit maps from the laser toward the target CoM (one ray per pixel, see
// merit_maps.hpp); in robust mode erode the valid mask by erosion_jitter_multiple·σ_jitter and
// low-pass the merit with a Gaussian of σ = lowpass_jitter_multiple·σ_jitter (normalised
// convolution over valid pixels); take the `candidates` best pixels at least
// candidate_separation_px apart; fire the full beam (AblationTracer, no disturbance) at each;
// aim at the candidate with the lowest full-beam merit. No valid pixel: hold fire.
// map_packets / candidate_rays select the fast cycle's map queries and screening beam.
// Deterministic: no dependence on thread count or timing.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "geometry/embree_scene.hpp"
#include "optimise/merit_expression.hpp"
#include "optimise/merit_maps.hpp"
#include "physics/material.hpp"
#include "trace/ablation_tracer.hpp"

namespace despin::optimise {

struct OptimiserConfig {
  std::string merit_expression = kFom2;
  int map_resolution = 128;            // n, pixels per side [4, 4096]
  int candidates = 8;                  // full-beam evaluations per step [1, 1000]
  int candidate_separation_px = 2;     // Chebyshev distance between candidates [1, n]
  bool robust = false;                 // erosion + low-pass by the jitter RMS
  double erosion_jitter_multiple = 2.0;  // erosion radius = multiple · jitter RMS  (≥ 0)
  double lowpass_jitter_multiple = 1.0;  // Gaussian σ = multiple · jitter RMS     (≥ 0)
  double jitter_rms_rad = 0.0;           // beam pointing jitter RMS per axis        (≥ 0)
  // Hold fire when the best full-beam merit is not below the merit of not firing (the
  // expression at zero impulse and energy): never fire a pulse that makes things worse.
  bool hold_without_gain = false;
  // The fast cycle (docs/performance.md); both off = the reference algorithm, bit for bit.
  // Render the map in rtcIntersect16 packets, row by row (MapRenderInput::packets).
  bool map_packets = false;
  // 0: candidates are fired with the pulse's own bundle (the reference). Otherwise they are
  // ranked with an equal-energy bundle of this many rays [100, 10 000 000]: the candidate
  // merits then carry that bundle's sampling error (tests/unit/cycle), and `predicted` is the
  // screening bundle's result; the pulse that fires is traced by the scenario's tracer.
  int candidate_rays = 0;
};

// Throws std::invalid_argument naming the field, its value and the allowed range (the
// merit expression's syntax is checked by MeritExpression).
void validate(const OptimiserConfig& cfg);

struct OptimiserInput {
  uint64_t seq = 0;
  Quat q_BN = Quat::Identity();                // target attitude, v_N = q_BN v_B
  Vec3 omega_BN_B_rad_s = Vec3::Zero();
  Vec3 laser_position_N_m{-80.0, 0.0, 0.0};    // target CoM at the N origin
};

struct AimDecision {
  uint64_t seq = 0;
  bool hold_fire = true;
  Vec3 aim_dir_N = Vec3::UnitX();        // unit beam axis (the chosen pixel's direction)
  Vec3 aim_point_B_m = Vec3::Zero();     // where the pixel's ray hits the target
  int pixel_u = -1, pixel_v = -1;
  double merit = 0.0;                    // full-beam merit of the chosen aim
  trace::PulseOutput predicted;          // full-beam prediction for the chosen aim (hits recorded)
  int candidates_evaluated = 0;
};

class AimOptimiser {
 public:
  // Keeps references: scene, materials and tracer must outlive the optimiser.
  AimOptimiser(const geometry::EmbreeScene& scene, const physics::MaterialLibrary& materials,
               const trace::AblationTracer& tracer, OptimiserConfig cfg);
  void reset();                               // forgets the last maps
  AimDecision step(const OptimiserInput& in);  // throws if the laser is inside the target
  const MeritMaps& maps() const { return maps_; }
  const OptimiserConfig& config() const { return cfg_; }
  // Full-beam merit variables of a tracer result (cos_i is the nominal ray's, supplied).
  static MeritVariables full_beam_variables(const trace::PulseOutput& out, double cos_i,
                                            const Vec3& omega_BN_B_rad_s);

 private:
  const geometry::EmbreeScene& scene_;
  const physics::MaterialLibrary& materials_;
  const trace::AblationTracer& tracer_;
  OptimiserConfig cfg_;
  std::shared_ptr<const trace::AblationTracer> screening_;  // null: candidates use tracer_
  MeritExpression merit_;
  MeritMaps maps_;
};

}  // namespace despin::optimise
