#include "trace/ablation_tracer.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace despin::trace {

namespace detail {
struct ThreadArena {
  explicit ThreadArena(int max_threads) : arena(max_threads) {}
  tbb::task_arena arena;
};
}  // namespace detail

namespace {

// One reduction slot: the sums of one block of consecutive rays, accumulated in ray order.
struct BlockSums {
  Vec3 dp_B = Vec3::Zero();
  Vec3 dL_B = Vec3::Zero();
  double on_target_J = 0.0;
  double restricted_J = 0.0;
  double missed_J = 0.0;
  double hit_J = 0.0;
  double cm_E = 0.0;  // Σ c_m E over hit rays
  double phi_E = 0.0;  // Σ Φ_S E over hit rays [J/cm² · J]
  int hits = 0;
  double peak_J_cm2 = 0.0;
  std::vector<HitRecord> records;
};

}  // namespace

void validate(const TracerConfig& cfg) {
  if (cfg.block_size < 1 || cfg.block_size > (1 << 20)) {
    throw std::invalid_argument("TracerConfig.block_size = " + std::to_string(cfg.block_size) +
                                " out of range [1, 1048576]");
  }
  if (cfg.max_threads < 0 || cfg.max_threads > 4096) {
    throw std::invalid_argument("TracerConfig.max_threads = " + std::to_string(cfg.max_threads) +
                                " out of range [0 (all cores), 4096]");
  }
}

AblationTracer::AblationTracer(const geometry::EmbreeScene& scene,
                               const physics::MaterialLibrary& materials,
                               const physics::BeamConfig& beam, TracerConfig cfg)
    : scene_(scene), materials_(materials), bundle_(beam), cfg_(cfg) {
  validate(cfg_);
  pulse_.wavelength_m = beam.wavelength_m;
  pulse_.pulse_length_s = beam.pulse_length_s;

  const auto& rays = bundle_.rays();
  ray_origin_beam_m_.resize(rays.size());
  ray_dir_beam_.resize(rays.size());
  for (size_t i = 0; i < rays.size(); ++i) {
    bundle_.origin_and_direction(rays[i], ray_origin_beam_m_[i], ray_dir_beam_[i]);
  }

  const geometry::TargetMesh& mesh = scene_.mesh();
  if (mesh.face_material.size() != mesh.triangles.size()) {
    throw std::invalid_argument("AblationTracer: mesh '" + mesh.source_path + "' has " +
                                std::to_string(mesh.triangles.size()) + " triangles but " +
                                std::to_string(mesh.face_material.size()) + " face materials");
  }
  faces_.resize(mesh.triangles.size());
  for (size_t f = 0; f < faces_.size(); ++f) {
    const int m = mesh.face_material[f];
    if (m < 0 || m >= materials_.size()) {
      throw std::invalid_argument("AblationTracer: mesh '" + mesh.source_path + "' face " +
                                  std::to_string(f) + " has material index " + std::to_string(m) +
                                  " outside the library [0, " +
                                  std::to_string(materials_.size()) + ")");
    }
    const physics::Material& mat = materials_.by_index(m);
    faces_[f].normal_B = mesh.face_normal(static_cast<int>(f));
    faces_[f].coupling = mat.coupling.get();
    faces_[f].irradiable = mat.irradiable;
    faces_[f].material = m;
  }
  if (cfg_.max_threads > 0) arena_ = std::make_shared<detail::ThreadArena>(cfg_.max_threads);
}

namespace {

struct PoseB {
  Mat3 beam_to_B;   // beam-frame vector → B
  Vec3 origin_B_m;  // laser aperture in B
  Vec3 axis_B;
};

PoseB pose_in_B(const PulseInput& in) {
  const double qn = in.q_BN.norm();
  if (!(std::abs(qn - 1.0) <= 1e-6)) {
    throw std::invalid_argument("PulseInput.q_BN has norm " + std::to_string(qn) +
                                "; it must be a unit quaternion (|norm - 1| <= 1e-6)");
  }
  const BeamPose pose =
      disturbed_beam_pose(in.laser_position_N_m, in.aim_dir_N, in.disturbance);
  const Mat3 R_NtoB = in.q_BN.normalized().conjugate().toRotationMatrix();
  return {R_NtoB * pose.frame_N, R_NtoB * pose.origin_N_m, R_NtoB * pose.axis_N};
}

}  // namespace

void AblationTracer::rays_B(const PulseInput& in, std::vector<Vec3>& origins_B_m,
                            std::vector<Vec3>& dirs_B) const {
  const PoseB p = pose_in_B(in);
  const size_t n = ray_origin_beam_m_.size();
  origins_B_m.resize(n);
  dirs_B.resize(n);
  for (size_t i = 0; i < n; ++i) {
    origins_B_m[i] = p.origin_B_m + p.beam_to_B * ray_origin_beam_m_[i];
    dirs_B[i] = p.beam_to_B * ray_dir_beam_[i];
  }
}

PulseOutput AblationTracer::fire(const PulseInput& in) const {
  const PoseB p = pose_in_B(in);
  const auto& rays = bundle_.rays();
  const size_t n = rays.size();
  const size_t bs = static_cast<size_t>(cfg_.block_size);
  const size_t n_blocks = (n + bs - 1) / bs;
  std::vector<BlockSums> slots(n_blocks);

  auto trace_block = [&](size_t b) {
    const size_t begin = b * bs;
    const size_t count = std::min(bs, n - begin);
    std::vector<Vec3> org(count), dir(count);
    std::vector<int> face(count);
    std::vector<double> t(count);
    for (size_t k = 0; k < count; ++k) {
      org[k] = p.origin_B_m + p.beam_to_B * ray_origin_beam_m_[begin + k];
      dir[k] = p.beam_to_B * ray_dir_beam_[begin + k];
    }
    first_hits(scene_.handle(), scene_.mesh(), scene_.bounding_radius_m(), cfg_.query, org, dir,
               face, t);

    BlockSums& s = slots[b];
    for (size_t k = 0; k < count; ++k) {
      const physics::BeamRay& ray = rays[begin + k];
      const double E = ray.energy_J;
      if (face[k] < 0) {
        s.missed_J += E;
        continue;
      }
      if (static_cast<size_t>(face[k]) >= faces_.size()) {
        throw std::logic_error("AblationTracer: Embree returned face " + std::to_string(face[k]) +
                               " but the mesh has " + std::to_string(faces_.size()) + " faces");
      }
      const FaceData& fd = faces_[static_cast<size_t>(face[k])];
      const Vec3 r_B = org[k] + t[k] * dir[k];
      const double z_m = (r_B - p.origin_B_m).dot(p.axis_B);
      const double cos_i = -dir[k].dot(fd.normal_B);
      (fd.irradiable ? s.on_target_J : s.restricted_J) += E;
      s.hit_J += E;
      ++s.hits;
      double phi_S_J_cm2 = 0.0;
      if (cos_i > 0.0) {
        phi_S_J_cm2 = units::J_m2_to_J_cm2(bundle_.fluence_at_J_m2(ray, z_m) * cos_i);
        const double cm = fd.coupling->cm_Ns_J(phi_S_J_cm2, pulse_);
        const Vec3 dp_B = -(cm * E) * fd.normal_B;
        s.dp_B += dp_B;
        s.dL_B += r_B.cross(dp_B);
        s.cm_E += cm * E;
        s.peak_J_cm2 = std::max(s.peak_J_cm2, phi_S_J_cm2);
        s.phi_E += phi_S_J_cm2 * E;
      }
      if (in.record_hits) s.records.push_back({r_B, phi_S_J_cm2, E, fd.material});
    }
  };

  auto run_all = [&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n_blocks, 1),
                      [&](const tbb::blocked_range<size_t>& range) {
                        for (size_t b = range.begin(); b != range.end(); ++b) trace_block(b);
                      });
  };
  if (arena_) {
    arena_->arena.execute(run_all);
  } else {
    run_all();
  }

  // Fixed-order reduction: block 0, 1, 2, ... whatever thread computed them.
  PulseOutput out;
  double hit_J = 0.0, cm_E = 0.0, phi_E = 0.0;
  for (const BlockSums& s : slots) {
    out.delta_p_B_Ns += s.dp_B;
    out.delta_L_B_kgm2_s += s.dL_B;
    out.energy_on_target_J += s.on_target_J;
    out.energy_restricted_J += s.restricted_J;
    out.energy_missed_J += s.missed_J;
    out.hits += s.hits;
    out.peak_fluence_J_cm2 = std::max(out.peak_fluence_J_cm2, s.peak_J_cm2);
    hit_J += s.hit_J;
    cm_E += s.cm_E;
    phi_E += s.phi_E;
  }
  if (in.record_hits) {
    out.hit_points.reserve(static_cast<size_t>(out.hits));
    for (const BlockSums& s : slots) {
      out.hit_points.insert(out.hit_points.end(), s.records.begin(), s.records.end());
    }
  }
  out.energy_fired_J = bundle_.energy_fired_J();
  out.energy_clipped_J = bundle_.energy_clipped_J();
  out.mean_cm_Ns_J = hit_J > 0.0 ? cm_E / hit_J : 0.0;
  out.mean_fluence_J_cm2 = hit_J > 0.0 ? phi_E / hit_J : 0.0;
  const Mat3 R_BtoN = in.q_BN.normalized().toRotationMatrix();
  out.delta_p_N_Ns = R_BtoN * out.delta_p_B_Ns;
  out.delta_L_N_kgm2_s = R_BtoN * out.delta_L_B_kgm2_s;
  return out;
}

}  // namespace despin::trace
