// Embree 3 device + scene for one TargetMesh. The device is created once with an error
// callback; the scene is built and committed once in the constructor; both are released by
// this object's destructor. Queries are thread-safe.
//
// Device: one process-wide RTCDevice (created on first use with the error callback), shared
// through Embree's own reference count: each EmbreeScene retains it and releases it in its
// destructor; a static holder keeps one reference until process exit. Embree errors reported
// through the callback are turned into std::runtime_error by the call that caused them.
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "geometry/target_mesh.hpp"

namespace despin::geometry {

struct RayHit {
  bool hit = false;
  double t_m = 0.0;   // distance along the (unit) direction
  int face = -1;
};

class EmbreeScene {
 public:
  explicit EmbreeScene(const TargetMesh& mesh);  // keeps a reference: mesh must outlive it
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // First hit along origin + t·dir (dir unit), t in (0, ∞), in the mesh (B) frame.
  // Embree finds the face in single precision; t is then recomputed in double precision
  // as the ray's intersection with that face's plane.
  RayHit intersect(const Vec3& origin_B_m, const Vec3& dir_B) const;
  RTCScene handle() const { return scene_; }
  const TargetMesh& mesh() const { return mesh_; }
  double bounding_radius_m() const { return bounding_radius_m_; }  // about the origin

 private:
  const TargetMesh& mesh_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  double bounding_radius_m_ = 0.0;
  // Shared with Embree (RTC_FORMAT_FLOAT3 / RTC_FORMAT_UINT3): must outlive scene_.
  std::vector<float> vertex_buffer_;
  std::vector<unsigned> index_buffer_;
};

}  // namespace despin::geometry
