// Mass properties of a closed triangle mesh at homogeneous density (divergence theorem).
#pragma once

#include <cstddef>

#include "geometry/target_mesh.hpp"

namespace despin::geometry {

struct MassProperties {
  double volume_m3 = 0.0;
  double mass_kg = 0.0;
  Vec3 center_of_mass_m = Vec3::Zero();   // in mesh coordinates
  Mat3 inertia_about_com_kgm2 = Mat3::Zero();
  Vec3 principal_moments_kgm2 = Vec3::Zero();  // ascending
  Mat3 principal_axes = Mat3::Identity();      // columns: principal axes in mesh coordinates, right-handed
};

// Closedness: every undirected edge (vertices compared by exact position) must be used by
// exactly two faces, once in each direction (consistent winding). Open edges are counted.
struct ClosednessReport {
  std::size_t edge_count = 0;
  std::size_t open_edge_count = 0;
  Vec3 example_open_edge_a_m = Vec3::Zero();  // one open edge, for messages
  Vec3 example_open_edge_b_m = Vec3::Zero();
  int example_uses_forward = 0;                // how often that edge runs a→b / b→a
  int example_uses_backward = 0;
  bool closed() const { return open_edge_count == 0; }
};
ClosednessReport check_closed(const TargetMesh& mesh);

// Throws std::runtime_error if the mesh is open (names an open edge and how many there are)
// or has non-positive volume (inside-out).
MassProperties compute_mass_properties(const TargetMesh& mesh, double mass_kg);

// Moves the mesh so its centre of mass is the origin and its principal axes are x, y, z.
// `order_smallest_inertia_on_z`: z = smallest moment (the convention for DMSP, docs/physics.md).
void move_to_principal_frame(TargetMesh& mesh, const MassProperties& mp,
                             bool order_smallest_inertia_on_z = true);

}  // namespace despin::geometry
