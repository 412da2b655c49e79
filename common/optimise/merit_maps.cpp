#include "optimise/merit_maps.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "trace/ray_query.hpp"

namespace despin::optimise {

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
}  // namespace

Vec3 MeritMaps::direction_N(double u, double v) const {
  const double s1 = (u + 0.5 - 0.5 * n) * pixel_pitch_rad;
  const double s2 = (v + 0.5 - 0.5 * n) * pixel_pitch_rad;
  return (view_frame_N.col(2) + s1 * view_frame_N.col(0) + s2 * view_frame_N.col(1))
      .normalized();
}

bool MeritMaps::project_B(const Vec3& r_B_m, double& u, double& v) const {
  const Vec3 rel = q_BN * r_B_m - laser_position_N_m;
  const double along = rel.dot(view_frame_N.col(2));
  if (!(along > 0.0)) return false;
  u = rel.dot(view_frame_N.col(0)) / along / pixel_pitch_rad + 0.5 * n - 0.5;
  v = rel.dot(view_frame_N.col(1)) / along / pixel_pitch_rad + 0.5 * n - 0.5;
  return true;
}

SpotImpulse spot_at_hit(const geometry::TargetMesh& mesh,
                        const physics::MaterialLibrary& materials,
                        const physics::BeamCaustic& caustic, const Vec3& origin_B_m,
                        const Vec3& dir_B, double energy_J, int face, double t_m) {
  SpotImpulse s;
  if (face < 0) return s;
  s.hit = true;
  const Vec3 n_B = mesh.face_normal(face);
  s.cos_i = -dir_B.dot(n_B);
  if (!(s.cos_i > 0.0)) return s;
  s.front = true;
  const physics::Material& mat = materials.by_index(mesh.face_material[static_cast<size_t>(face)]);
  s.irradiable = mat.irradiable;
  s.r_B_m = origin_B_m + t_m * dir_B;
  const double w = caustic.radius_at_m(t_m);
  s.phi_S_J_cm2 = units::J_m2_to_J_cm2(energy_J / (units::kPi * w * w)) * s.cos_i;
  const physics::PulseSpec pulse{caustic.config().wavelength_m,
                                 caustic.config().pulse_length_s};
  s.cm_Ns_J = mat.coupling->cm_Ns_J(s.phi_S_J_cm2, pulse);
  s.delta_p_B_Ns = -n_B * (s.cm_Ns_J * energy_J);
  s.delta_L_B_kgm2_s = s.r_B_m.cross(s.delta_p_B_Ns);
  return s;
}

SpotImpulse trace_spot(const geometry::EmbreeScene& scene,
                       const physics::MaterialLibrary& materials,
                       const physics::BeamCaustic& caustic, const Vec3& origin_B_m,
                       const Vec3& dir_B, double energy_J) {
  const geometry::RayHit hit = scene.intersect(origin_B_m, dir_B);
  return spot_at_hit(scene.mesh(), materials, caustic, origin_B_m, dir_B, energy_J,
                     hit.hit ? hit.face : -1, hit.t_m);
}

double view_half_angle_rad(double bounding_radius_m, const Vec3& laser_position_N_m) {
  const double d = laser_position_N_m.norm();
  if (!(d > bounding_radius_m)) {
    throw std::invalid_argument(
        "merit maps: laser at distance " + std::to_string(d) +
        " m is inside the target's bounding sphere (radius " +
        std::to_string(bounding_radius_m) + " m); the view needs distance > radius");
  }
  const double half = std::asin(bounding_radius_m / d) * 1.05;
  if (!(half < 0.5 * units::kPi)) {
    throw std::invalid_argument("merit maps: view half-angle " + std::to_string(half) +
                                " rad reaches 90°: laser too close to the target");
  }
  return half;
}

void render_merit_maps(const geometry::EmbreeScene& scene,
                       const physics::MaterialLibrary& materials,
                       const physics::BeamCaustic& caustic, const MeritExpression& merit,
                       const MapRenderInput& in, MeritMaps& out) {
  if (in.n < 2) {
    throw std::invalid_argument("merit maps: n = " + std::to_string(in.n) + ", need n >= 2");
  }
  const int n = in.n;
  const size_t count = static_cast<size_t>(n) * static_cast<size_t>(n);
  const double half = view_half_angle_rad(scene.bounding_radius_m(), in.laser_position_N_m);

  out.n = n;
  out.tan_half_fov = std::tan(half);
  out.pixel_pitch_rad = 2.0 * out.tan_half_fov / n;
  out.view_frame_N = physics::beam_frame_N((-in.laser_position_N_m).normalized());
  out.q_BN = in.q_BN;
  out.laser_position_N_m = in.laser_position_N_m;
  for (auto* m : {&out.Lx, &out.Ly, &out.Lz, &out.E, &out.cos_i, &out.phi, &out.merit}) {
    m->assign(count, kNaN);
  }
  out.valid.assign(count, 0);
  out.hit_B_m.assign(count, Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));

  const Quat q_NB = in.q_BN.conjugate();
  const Vec3 origin_B = q_NB * in.laser_position_N_m;
  const double E = in.energy_J;
  // Scratch reused across calls (1.3 MB at 128²: a fresh allocation per map is page faults);
  // only entries of valid pixels, written below, are read. A plain reference: the TBB
  // workers must write the calling thread's buffer, not their own thread_local one.
  thread_local std::vector<MeritVariables> scratch_vars;
  std::vector<MeritVariables>& vars = scratch_vars;
  vars.resize(count);

  tbb::parallel_for(tbb::blocked_range<int>(0, n), [&](const tbb::blocked_range<int>& rows) {
    std::vector<Vec3> org(static_cast<size_t>(n), origin_B), dir(static_cast<size_t>(n));
    std::vector<int> face(static_cast<size_t>(n));
    std::vector<double> t(static_cast<size_t>(n));
    for (int v = rows.begin(); v != rows.end(); ++v) {
      if (in.packets) {
        for (int u = 0; u < n; ++u) dir[static_cast<size_t>(u)] = q_NB * out.direction_N(u, v);
        trace::first_hits(scene.handle(), scene.mesh(), scene.bounding_radius_m(),
                          trace::RayQuery::kPacket16, org, dir, face, t);
      }
      for (int u = 0; u < n; ++u) {
        const size_t k = static_cast<size_t>(out.index(u, v));
        const size_t j = static_cast<size_t>(u);
        const Vec3 d_B = in.packets ? dir[j] : Vec3(q_NB * out.direction_N(u, v));
        const SpotImpulse s =
            in.packets ? spot_at_hit(scene.mesh(), materials, caustic, origin_B, d_B, E, face[j], t[j])
                       : trace_spot(scene, materials, caustic, origin_B, d_B, E);
        if (!s.front) continue;  // missed, or a back face: never aimed at
        const Vec3& dL_B = s.delta_L_B_kgm2_s;
        out.Lx[k] = static_cast<float>(dL_B.x());
        out.Ly[k] = static_cast<float>(dL_B.y());
        out.Lz[k] = static_cast<float>(dL_B.z());
        out.E[k] = static_cast<float>(E);
        out.cos_i[k] = static_cast<float>(s.cos_i);
        out.phi[k] = static_cast<float>(s.phi_S_J_cm2);
        out.hit_B_m[k] = s.r_B_m;
        out.valid[k] = s.irradiable ? 1 : 0;
        vars[k] = MeritVariables{dL_B.x(), dL_B.y(), dL_B.z(), dL_B.norm(), E, s.cos_i,
                                 s.phi_S_J_cm2,
                                 in.omega_BN_B_rad_s.x(), in.omega_BN_B_rad_s.y(),
                                 in.omega_BN_B_rad_s.z()};
      }
    }
  });

  // Merit of the valid pixels in index order on this thread (muParser is not re-entrant).
  thread_local std::vector<size_t> idx;
  idx.clear();
  idx.reserve(count);
  for (size_t k = 0; k < count; ++k) {
    if (out.valid[k]) {
      vars[idx.size()] = vars[k];  // compact in place: idx.size() <= k
      idx.push_back(k);
    }
  }
  thread_local std::vector<double> m;
  m.assign(idx.size(), 0.0);
  merit.evaluate_many(vars.data(), m.data(), idx.size());
  for (size_t j = 0; j < idx.size(); ++j) {
    // A merit that is not a number cannot be compared: masking the pixel would aim by another
    // rule than the user's, so it stops the run (the first such pixel, in index order).
    if (!std::isfinite(m[j])) {
      const size_t k = idx[j], un = static_cast<size_t>(n);
      merit.require_finite(m[j], vars[j],
                           "a pulse aimed at pixel (" + std::to_string(k % un) + ", " +
                               std::to_string(k / un) + ") of the " + std::to_string(n) + "x" +
                               std::to_string(n) + " merit map");
    }
    out.merit[idx[j]] = static_cast<float>(m[j]);
  }
  out.merit_filtered = out.merit;
  out.valid_eroded = out.valid;
}

}  // namespace despin::optimise
