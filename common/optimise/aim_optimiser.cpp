#include "optimise/aim_optimiser.hpp"

#include <tbb/parallel_for.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "optimise/map_filters.hpp"

namespace despin::optimise {

namespace {

void require(bool ok, const std::string& field, double value, const std::string& range) {
  if (!ok) {
    throw std::invalid_argument("OptimiserConfig." + field + " = " + std::to_string(value) +
                                ", allowed " + range);
  }
}

OptimiserConfig checked(OptimiserConfig c) {
  validate(c);
  return c;
}

}  // namespace

void validate(const OptimiserConfig& c) {
  require(c.map_resolution >= 4 && c.map_resolution <= 4096, "map_resolution",
          c.map_resolution, "[4, 4096]");
  require(c.candidates >= 1 && c.candidates <= 1000, "candidates", c.candidates, "[1, 1000]");
  require(c.candidate_separation_px >= 1 && c.candidate_separation_px <= c.map_resolution,
          "candidate_separation_px", c.candidate_separation_px, "[1, map_resolution]");
  require(std::isfinite(c.erosion_jitter_multiple) && c.erosion_jitter_multiple >= 0.0,
          "erosion_jitter_multiple", c.erosion_jitter_multiple, ">= 0");
  require(std::isfinite(c.lowpass_jitter_multiple) && c.lowpass_jitter_multiple >= 0.0,
          "lowpass_jitter_multiple", c.lowpass_jitter_multiple, ">= 0");
  require(std::isfinite(c.jitter_rms_rad) && c.jitter_rms_rad >= 0.0 && c.jitter_rms_rad < 0.1,
          "jitter_rms_rad", c.jitter_rms_rad, "[0, 0.1)");
  require(c.candidate_rays == 0 || (c.candidate_rays >= 100 && c.candidate_rays <= 10000000),
          "candidate_rays", c.candidate_rays, "0 (the pulse's bundle) or [100, 10000000]");
}

AimOptimiser::AimOptimiser(const geometry::EmbreeScene& scene,
                           const physics::MaterialLibrary& materials,
                           const trace::AblationTracer& tracer, OptimiserConfig cfg)
    : scene_(scene),
      materials_(materials),
      tracer_(tracer),
      cfg_(checked(std::move(cfg))),
      merit_(cfg_.merit_expression) {
  if (cfg_.candidate_rays > 0) {
    physics::BeamConfig b = tracer_.bundle().caustic().config();
    b.rays_per_pulse = cfg_.candidate_rays;
    b.sampling = physics::RaySampling::kEqualEnergy;
    screening_ = std::make_shared<const trace::AblationTracer>(scene_, materials_, b,
                                                               tracer_.config());
  }
}

void AimOptimiser::reset() { maps_ = MeritMaps{}; }

MeritVariables AimOptimiser::full_beam_variables(const trace::PulseOutput& out, double cos_i,
                                                 const Vec3& omega) {
  const Vec3& L = out.delta_L_B_kgm2_s;
  return MeritVariables{L.x(), L.y(), L.z(), L.norm(), out.energy_on_target_J, cos_i,
                        out.mean_fluence_J_cm2, omega.x(), omega.y(), omega.z()};
}

AimDecision AimOptimiser::step(const OptimiserInput& in) {
  const physics::RayBundle& bundle = tracer_.bundle();
  MapRenderInput r;
  r.q_BN = in.q_BN;
  r.omega_BN_B_rad_s = in.omega_BN_B_rad_s;
  r.laser_position_N_m = in.laser_position_N_m;
  r.energy_J = bundle.energy_fired_J() - bundle.energy_clipped_J();
  r.n = cfg_.map_resolution;
  r.packets = cfg_.map_packets;
  render_merit_maps(scene_, materials_, bundle.caustic(), merit_, r, maps_);

  const int n = maps_.n;
  if (cfg_.robust && cfg_.jitter_rms_rad > 0.0) {
    const int radius = radius_in_pixels(cfg_.erosion_jitter_multiple * cfg_.jitter_rms_rad,
                                        maps_.pixel_pitch_rad);
    maps_.valid_eroded = erode_mask(maps_.valid, n, radius);
    const double sigma_px =
        cfg_.lowpass_jitter_multiple * cfg_.jitter_rms_rad / maps_.pixel_pitch_rad;
    // The low-pass averages over every valid pixel (the jitter can land anywhere valid);
    // the erosion then decides where the beam may be aimed.
    maps_.merit_filtered = lowpass_merit(maps_.merit, maps_.valid, n, sigma_px);
    for (size_t k = 0; k < maps_.merit_filtered.size(); ++k) {
      if (!maps_.valid_eroded[k]) maps_.merit_filtered[k] = std::nanf("");
    }
  }

  AimDecision d;
  d.seq = in.seq;
  const std::vector<int> cand = select_candidates(maps_.merit_filtered, maps_.valid_eroded, n,
                                                  cfg_.candidates,
                                                  cfg_.candidate_separation_px);
  if (cand.empty()) return d;  // hold fire: nothing aimable in view

  // Trace the candidates concurrently (a 1 000-ray screening beam is a single tracer block,
  // so one fire uses one core); each result depends only on its input, and the merits are
  // then taken in candidate order, so the decision does not depend on the thread count.
  const trace::AblationTracer& candidate_tracer = screening_ ? *screening_ : tracer_;
  std::vector<trace::PulseInput> inputs(cand.size());
  std::vector<trace::PulseOutput> outputs(cand.size());
  for (size_t c = 0; c < cand.size(); ++c) {
    inputs[c].q_BN = in.q_BN;
    inputs[c].laser_position_N_m = in.laser_position_N_m;
    inputs[c].aim_dir_N = maps_.direction_N(cand[c] % n, cand[c] / n);
  }
  tbb::parallel_for(size_t{0}, cand.size(),
                    [&](size_t c) { outputs[c] = candidate_tracer.fire(inputs[c]); });
  bool have = false;
  for (size_t c = 0; c < cand.size(); ++c) {
    const int k = cand[c];
    const int u = k % n, v = k / n;
    const trace::PulseInput& p = inputs[c];
    trace::PulseOutput& out = outputs[c];
    const double cos_i = maps_.cos_i[static_cast<size_t>(k)];
    const double m = merit_.evaluate(full_beam_variables(out, cos_i, in.omega_BN_B_rad_s));
    ++d.candidates_evaluated;
    merit_.require_finite(m, full_beam_variables(out, cos_i, in.omega_BN_B_rad_s),
                          "the full beam aimed at candidate pixel (" + std::to_string(u) + ", " +
                              std::to_string(v) + ")");
    if (!have || m < d.merit) {
      have = true;
      d.merit = m;
      d.pixel_u = u;
      d.pixel_v = v;
      d.aim_dir_N = p.aim_dir_N;
      d.aim_point_B_m = maps_.hit_B_m[static_cast<size_t>(k)];
      d.predicted = std::move(out);
    }
  }
  d.hold_fire = !have;
  if (have && cfg_.hold_without_gain) {
    const Vec3& w = in.omega_BN_B_rad_s;
    const MeritVariables none{0, 0, 0, 0, 0, 0, 0, w.x(), w.y(), w.z()};
    const double idle = merit_.evaluate(none);
    merit_.require_finite(idle, none, "no pulse, compared by hold_without_gain");
    d.hold_fire = !(d.merit < idle);
  }
  return d;
}

}  // namespace despin::optimise
