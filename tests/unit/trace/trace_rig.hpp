// A mesh, its Embree scene, the test material library and a tracer, kept together so the
// references the scene and the tracer hold stay valid.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "geometry/embree_scene.hpp"
#include "trace/ablation_tracer.hpp"
#include "trace_test_support.hpp"

namespace despin::trace::test {

struct Rig {
  geometry::TargetMesh mesh;
  physics::MaterialLibrary library = test_library();
  std::unique_ptr<geometry::EmbreeScene> scene;
  std::unique_ptr<AblationTracer> tracer;

  static std::unique_ptr<Rig> make(geometry::TargetMesh mesh, const physics::BeamConfig& beam,
                                   TracerConfig cfg = {}) {
    auto rig = std::make_unique<Rig>();
    rig->mesh = std::move(mesh);
    rig->scene = std::make_unique<geometry::EmbreeScene>(rig->mesh);
    rig->tracer = std::make_unique<AblationTracer>(*rig->scene, rig->library, beam, cfg);
    return rig;
  }
};

// fired = clipped + on_target + restricted + missed, to 1e-12 relative.
inline void expect_energy_conserved(const PulseOutput& out) {
  const double sum = out.energy_clipped_J + out.energy_on_target_J + out.energy_restricted_J +
                     out.energy_missed_J;
  EXPECT_NEAR(sum, out.energy_fired_J, 1e-12 * out.energy_fired_J);
  EXPECT_GE(out.energy_on_target_J, 0.0);
  EXPECT_GE(out.energy_restricted_J, 0.0);
  EXPECT_GE(out.energy_missed_J, 0.0);
}

// Unit aim direction from a laser position towards a point.
inline Vec3 aim_at(const Vec3& laser_N_m, const Vec3& point_N_m) {
  return (point_N_m - laser_N_m).normalized();
}

}  // namespace despin::trace::test
