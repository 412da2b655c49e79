// Winding checks of a loaded target mesh. The tracer takes a face's normal from its winding
// (counter-clockwise seen from outside), and the impulse is −n̂ · c_m · E: a face wound the
// wrong way pushes the target the wrong way, and an all-inward mesh is hit, takes energy
// and yields an impulse of the wrong sign. So winding problems are refused at load.
#pragma once

#include <cstddef>
#include <string>

#include "geometry/target_mesh.hpp"

namespace despin::geometry {

struct WindingReport {
  // Edges (vertices compared by exact position) shared by exactly two faces that traverse
  // them in the same direction: the two faces disagree about which side is outside.
  std::size_t inconsistent_edge_count = 0;
  Vec3 example_edge_a_m = Vec3::Zero();
  Vec3 example_edge_b_m = Vec3::Zero();
  // Signed volume Σ (v0 · (v1 × v2)) / 6 about the vertex centroid [m^3]: > 0 for an
  // outward-wound closed mesh, < 0 for an inward-wound one (for an open mesh the sign still
  // says which way most of the surface faces).
  double signed_volume_m3 = 0.0;
  double bounding_box_volume_m3 = 0.0;
  bool inward() const { return signed_volume_m3 < -1e-9 * bounding_box_volume_m3; }
};

WindingReport check_winding(const TargetMesh& mesh);

// Throws std::runtime_error "mesh '<path>': inconsistent winding: ..." or "mesh '<path>':
// wound inward: ..." (the message names an example edge, the counts and the fix).
void require_outward_winding(const TargetMesh& mesh);

}  // namespace despin::geometry
