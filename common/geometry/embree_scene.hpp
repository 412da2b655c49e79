// Embree 3 device + scene for one TargetMesh. The device is created once with an error
// callback; the scene is built and committed once in the constructor; both are released by
// this object's destructor. Queries are thread-safe.
#pragma once

#include <embree3/rtcore.h>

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
  RayHit intersect(const Vec3& origin_B_m, const Vec3& dir_B) const;
  RTCScene handle() const { return scene_; }
  const TargetMesh& mesh() const { return mesh_; }
  double bounding_radius_m() const { return bounding_radius_m_; }  // about the origin

 private:
  const TargetMesh& mesh_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  double bounding_radius_m_ = 0.0;
};

}  // namespace despin::geometry
