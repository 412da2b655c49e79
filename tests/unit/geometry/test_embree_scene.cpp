// Ray queries against meshes whose hit distances follow from their geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/embree_scene.hpp"
#include "geometry_test_support.hpp"

namespace despin::geometry {
namespace {

TEST(EmbreeScene, HitDistanceToBoxFaceIsExact) {
  const TargetMesh box = test::make_box(1.0, 2.0, 3.0);  // x ∈ [−0.5, 0.5]
  const EmbreeScene scene(box);
  const RayHit h = scene.intersect(Vec3(-5.0, 0.123, -0.456), Vec3(1, 0, 0));
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t_m, 4.5, 1e-5);
  EXPECT_NEAR((box.face_normal(h.face) - Vec3(-1, 0, 0)).norm(), 0.0, 1e-12);
  // An oblique ray to the +z face (z = 1.5) from (0.1, 0.2, 10): t = 8.5 / cos θ.
  const Vec3 dir = Vec3(0.02, -0.03, -1.0).normalized();
  const RayHit o = scene.intersect(Vec3(0.1, 0.2, 10.0), dir);
  ASSERT_TRUE(o.hit);
  EXPECT_NEAR(o.t_m, 8.5 / -dir.z(), 1e-5);
  EXPECT_NEAR((box.face_normal(o.face) - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
}

TEST(EmbreeScene, MissingRayReportsNoHit) {
  const TargetMesh box = test::make_box(1.0, 2.0, 3.0);
  const EmbreeScene scene(box);
  const RayHit h = scene.intersect(Vec3(-5.0, 1.2, 0.0), Vec3(1, 0, 0));  // passes y = 1.2 > 1
  EXPECT_FALSE(h.hit);
  EXPECT_EQ(h.face, -1);
  // Pointing away from the box: nothing behind the origin counts.
  EXPECT_FALSE(scene.intersect(Vec3(-5.0, 0.0, 0.0), Vec3(-1, 0, 0)).hit);
}

TEST(EmbreeScene, RayFromInsideHitsTheFarWall) {
  const TargetMesh box = test::make_box(1.0, 2.0, 3.0);
  const EmbreeScene scene(box);
  const RayHit h = scene.intersect(Vec3(0.0, 0.25, 0.0), Vec3(0, 1, 0));
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t_m, 0.75, 1e-5);
}

TEST(EmbreeScene, BoundingRadiusIsTheFarthestVertex) {
  const TargetMesh box = test::make_box(1.0, 2.0, 3.0);
  const EmbreeScene scene(box);
  EXPECT_NEAR(scene.bounding_radius_m(), std::sqrt(0.25 + 1.0 + 2.25), 1e-12);
  EXPECT_NE(scene.handle(), nullptr);
  EXPECT_EQ(&scene.mesh(), &box);
}

TEST(EmbreeScene, SphereHitsAtItsPolyhedralSurface) {
  // Icosphere radius 1: a central ray hits between the inscribed flat face and the sphere.
  const TargetMesh s = test::make_icosphere(4, 1.0);
  const EmbreeScene scene(s);
  int hits = 0;
  for (int k = 0; k < 50; ++k) {
    const double a = 0.37 * k;
    const Vec3 dir = -Vec3(std::cos(a) * std::sin(1 + a), std::sin(a) * std::sin(1 + a),
                           std::cos(1 + a)).normalized();
    const Vec3 origin = -3.0 * dir;
    const RayHit h = scene.intersect(origin, dir);
    ASSERT_TRUE(h.hit);
    ++hits;
    // Face plane distance from the centre is ≥ cos(max edge angle) ≈ 0.998 for subdiv 4.
    EXPECT_GE(h.t_m, 2.0 - 1e-9);
    EXPECT_LE(h.t_m, 2.0 + 0.003);
  }
  EXPECT_EQ(hits, 50);
}

TEST(EmbreeScene, ManyScenesShareOneDevice) {
  const TargetMesh box = test::make_box(1.0, 1.0, 1.0);
  std::vector<std::unique_ptr<EmbreeScene>> scenes;
  for (int i = 0; i < 8; ++i) scenes.push_back(std::make_unique<EmbreeScene>(box));
  for (const auto& s : scenes) EXPECT_NEAR(s->intersect(Vec3(0, 0, -2), Vec3(0, 0, 1)).t_m, 1.5, 1e-6);
}

TEST(EmbreeScene, EmptyMeshIsRefused) {
  TargetMesh empty;
  empty.source_path = "empty";
  EXPECT_THROW(EmbreeScene{empty}, std::invalid_argument);
}

}  // namespace
}  // namespace despin::geometry
