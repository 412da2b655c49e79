#include "trace/ray_query.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace despin::trace {
namespace {

// Distance along the ray at which the float origin is placed: just before the bounding
// sphere (radius R about the mesh origin), or 0 when the origin is already inside it.
double start_shift_m(const Vec3& o, const Vec3& d, double R) {
  const double margin = 1e-3 * R + 1e-6;
  return std::max(0.0, -o.dot(d) - R - margin);
}

void init_ray(RTCRay& r, const Vec3& o, const Vec3& d) {
  r.org_x = static_cast<float>(o.x());
  r.org_y = static_cast<float>(o.y());
  r.org_z = static_cast<float>(o.z());
  r.tnear = 0.0f;
  r.dir_x = static_cast<float>(d.x());
  r.dir_y = static_cast<float>(d.y());
  r.dir_z = static_cast<float>(d.z());
  r.time = 0.0f;
  r.tfar = std::numeric_limits<float>::infinity();
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
}

// Double-precision distance from o along d to the plane of face f; falls back to the Embree
// distance at grazing incidence or if the two disagree (which only a degenerate face can do).
double refine_t_m(const geometry::TargetMesh& mesh, int f, const Vec3& o, const Vec3& d,
                  double t_embree_m) {
  const Eigen::Vector3i& tri = mesh.triangles[static_cast<size_t>(f)];
  const Vec3& v0 = mesh.vertices_m[static_cast<size_t>(tri[0])];
  const Vec3 n = (mesh.vertices_m[static_cast<size_t>(tri[1])] - v0)
                     .cross(mesh.vertices_m[static_cast<size_t>(tri[2])] - v0);
  const double nd = n.dot(d);
  const double nn = n.norm();
  if (!(std::abs(nd) > 1e-9 * nn)) return t_embree_m;
  const double t = n.dot(v0 - o) / nd;
  if (!std::isfinite(t) || std::abs(t - t_embree_m) > 1e-3 + 1e-5 * t_embree_m) return t_embree_m;
  return t;
}

template <int W, typename RayHitW, typename Fn>
void packets(RTCScene scene, RTCIntersectContext& ctx, Fn intersect, std::span<const Vec3> org,
             std::span<const Vec3> dir, std::span<const double> shift, std::span<int> face,
             std::span<double> t) {
  const size_t n = org.size();
  for (size_t base = 0; base < n; base += W) {
    alignas(64) int valid[W];
    alignas(64) RayHitW rh;
    for (int k = 0; k < W; ++k) {
      const size_t i = base + static_cast<size_t>(k);
      if (i < n) {
        valid[k] = -1;
        const Vec3 o = org[i] + shift[i] * dir[i];
        rh.ray.org_x[k] = static_cast<float>(o.x());
        rh.ray.org_y[k] = static_cast<float>(o.y());
        rh.ray.org_z[k] = static_cast<float>(o.z());
        rh.ray.dir_x[k] = static_cast<float>(dir[i].x());
        rh.ray.dir_y[k] = static_cast<float>(dir[i].y());
        rh.ray.dir_z[k] = static_cast<float>(dir[i].z());
      } else {
        valid[k] = 0;
        rh.ray.org_x[k] = rh.ray.org_y[k] = rh.ray.org_z[k] = 0.0f;
        rh.ray.dir_x[k] = 1.0f;
        rh.ray.dir_y[k] = rh.ray.dir_z[k] = 0.0f;
      }
      rh.ray.tnear[k] = 0.0f;
      rh.ray.time[k] = 0.0f;
      rh.ray.tfar[k] = std::numeric_limits<float>::infinity();
      rh.ray.mask[k] = 0xFFFFFFFFu;
      rh.ray.id[k] = static_cast<unsigned>(k);
      rh.ray.flags[k] = 0;
      rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    intersect(valid, scene, &ctx, &rh);
    for (int k = 0; k < W && base + static_cast<size_t>(k) < n; ++k) {
      const size_t i = base + static_cast<size_t>(k);
      if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
        face[i] = -1;
        t[i] = 0.0;
      } else {
        face[i] = static_cast<int>(rh.hit.primID[k]);
        t[i] = shift[i] + static_cast<double>(rh.ray.tfar[k]);
      }
    }
  }
}

}  // namespace

const char* to_string(RayQuery q) {
  switch (q) {
    case RayQuery::kSingle: return "single";
    case RayQuery::kPacket4: return "packet4";
    case RayQuery::kPacket8: return "packet8";
    case RayQuery::kPacket16: return "packet16";
    case RayQuery::kStream: return "stream";
  }
  return "unknown";
}

void first_hits(RTCScene scene, const geometry::TargetMesh& mesh, double bounding_radius_m,
                RayQuery query, std::span<const Vec3> org, std::span<const Vec3> dir,
                std::span<int> face, std::span<double> t) {
  const size_t n = org.size();
  if (dir.size() != n || face.size() != n || t.size() != n) {
    throw std::invalid_argument("first_hits: origins, directions, face_out and t_out must have "
                                "the same length");
  }
  std::vector<double> shift(n);
  for (size_t i = 0; i < n; ++i) shift[i] = start_shift_m(org[i], dir[i], bounding_radius_m);

  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = query == RayQuery::kSingle ? RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT
                                         : RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  switch (query) {
    case RayQuery::kSingle:
      for (size_t i = 0; i < n; ++i) {
        RTCRayHit rh;
        init_ray(rh.ray, org[i] + shift[i] * dir[i], dir[i]);
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &ctx, &rh);
        const bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        face[i] = hit ? static_cast<int>(rh.hit.primID) : -1;
        t[i] = hit ? shift[i] + static_cast<double>(rh.ray.tfar) : 0.0;
      }
      break;
    case RayQuery::kPacket4:
      packets<4, RTCRayHit4>(scene, ctx, rtcIntersect4, org, dir, shift, face, t);
      break;
    case RayQuery::kPacket8:
      packets<8, RTCRayHit8>(scene, ctx, rtcIntersect8, org, dir, shift, face, t);
      break;
    case RayQuery::kPacket16:
      packets<16, RTCRayHit16>(scene, ctx, rtcIntersect16, org, dir, shift, face, t);
      break;
    case RayQuery::kStream: {
      std::vector<RTCRayHit> rh(n);
      for (size_t i = 0; i < n; ++i) {
        init_ray(rh[i].ray, org[i] + shift[i] * dir[i], dir[i]);
        rh[i].hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh[i].hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      }
      if (n > 0) rtcIntersect1M(scene, &ctx, rh.data(), static_cast<unsigned>(n), sizeof(RTCRayHit));
      for (size_t i = 0; i < n; ++i) {
        const bool hit = rh[i].hit.geomID != RTC_INVALID_GEOMETRY_ID;
        face[i] = hit ? static_cast<int>(rh[i].hit.primID) : -1;
        t[i] = hit ? shift[i] + static_cast<double>(rh[i].ray.tfar) : 0.0;
      }
      break;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    if (face[i] >= 0) t[i] = refine_t_m(mesh, face[i], org[i], dir[i], t[i]);
  }
}

}  // namespace despin::trace
