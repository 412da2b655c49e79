// Shared helpers for the geometry tests: a small material library and closed solids.
#pragma once

#include <string>

#include "geometry/target_mesh.hpp"
#include "physics/material.hpp"

namespace despin::geometry::test {

// The deploy/materials.pbtxt names: aluminium and aluminium_tabulated are irradiable;
// solar_cell, thruster, edge and mli_kapton are not (paper §5.1).
physics::MaterialLibrary make_test_library();

// Axis-aligned box centred at the origin with edge lengths a (x), b (y), c (z); 12 triangles,
// outward winding, all faces of material index `material`.
TargetMesh make_box(double a, double b, double c, int material = 0);

// Icosphere: icosahedron subdivided `subdivisions` times, vertices on radius r.
TargetMesh make_icosphere(int subdivisions, double r, int material = 0);

std::string source_path(const std::string& relative);  // DESPIN_SOURCE_DIR / relative

}  // namespace despin::geometry::test
