// Mass properties against closed-form integrals; closedness and orientation checks.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/mass_properties.hpp"
#include "geometry_test_support.hpp"

namespace despin::geometry {
namespace {

using test::make_box;
using test::make_icosphere;

constexpr double kPi = 3.14159265358979323846;

TEST(MassProperties, BoxMatchesClosedForm) {
  const double a = 1.0, b = 2.0, c = 3.0, m = 12.0;
  const MassProperties mp = compute_mass_properties(make_box(a, b, c), m);
  EXPECT_NEAR(mp.volume_m3, a * b * c, 1e-6 * a * b * c);
  EXPECT_NEAR(mp.center_of_mass_m.norm(), 0.0, 1e-12);
  const Vec3 expected(m / 12 * (b * b + c * c), m / 12 * (a * a + c * c), m / 12 * (a * a + b * b));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mp.inertia_about_com_kgm2(i, i), expected[i], 1e-6 * expected[i]);
    for (int j = 0; j < 3; ++j)
      if (i != j) {
        EXPECT_NEAR(mp.inertia_about_com_kgm2(i, j), 0.0, 1e-9 * expected.maxCoeff());
      }
  }
  // Ascending principal moments: z-axis (a,b smallest) first.
  EXPECT_NEAR(mp.principal_moments_kgm2[0], expected[2], 1e-6 * expected[2]);
  EXPECT_NEAR(mp.principal_moments_kgm2[2], expected[0], 1e-6 * expected[0]);
  EXPECT_NEAR(mp.principal_axes.determinant(), 1.0, 1e-12);
}

TEST(MassProperties, RigidMotionTransformsCentreAndInertia) {
  // A box far from the origin and rotated: CoM moves with it, I_com = R I Rᵀ.
  const double m = 5.0;
  TargetMesh box = make_box(0.3, 0.7, 1.9);
  const MassProperties ref = compute_mass_properties(box, m);
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 offset(120.0, -75.0, 40.0);
  box.rotate(R);
  box.translate(offset);
  const MassProperties mp = compute_mass_properties(box, m);
  EXPECT_NEAR((mp.center_of_mass_m - offset).norm(), 0.0, 1e-9);
  const Mat3 expected = R * ref.inertia_about_com_kgm2 * R.transpose();
  EXPECT_NEAR((mp.inertia_about_com_kgm2 - expected).norm(), 0.0,
              1e-8 * expected.norm());

  // Back to the principal frame: diagonal, smallest on z, x middle, y largest.
  move_to_principal_frame(box, mp);
  const MassProperties back = compute_mass_properties(box, m);
  EXPECT_NEAR(back.center_of_mass_m.norm(), 0.0, 1e-9);
  const Mat3& I = back.inertia_about_com_kgm2;
  const double Imax = I.diagonal().maxCoeff();
  EXPECT_NEAR(I(0, 1), 0.0, 1e-9 * Imax);
  EXPECT_NEAR(I(0, 2), 0.0, 1e-9 * Imax);
  EXPECT_NEAR(I(1, 2), 0.0, 1e-9 * Imax);
  EXPECT_NEAR(I(2, 2), m / 12 * (0.09 + 0.49), 1e-8);   // z: smallest (edges 0.3, 0.7)
  EXPECT_NEAR(I(0, 0), m / 12 * (0.09 + 3.61), 1e-8);   // x: middle
  EXPECT_NEAR(I(1, 1), m / 12 * (0.49 + 3.61), 1e-8);   // y: largest
  // Moving keeps the shape: the mesh is still outward-wound (positive volume, same value).
  EXPECT_NEAR(back.volume_m3, 0.3 * 0.7 * 1.9, 1e-12);
}

TEST(MassProperties, IcosphereIsIsotropicAndMatchesItsEquivalentSphere) {
  const double m = 10.0;
  const MassProperties mp = compute_mass_properties(make_icosphere(4, 1.0), m);
  // The inscribed polyhedron lacks volume: (4/3)π r³ is only an upper bound.
  EXPECT_LT(mp.volume_m3, 4.0 / 3.0 * kPi);
  EXPECT_GT(mp.volume_m3, 0.99 * 4.0 / 3.0 * kPi);
  // Central symmetry: CoM exactly at the centre.
  EXPECT_NEAR(mp.center_of_mass_m.norm(), 0.0, 1e-12);
  // Icosahedral symmetry makes the inertia tensor isotropic (equal moments, no products).
  const double I0 = mp.inertia_about_com_kgm2(0, 0);
  EXPECT_NEAR(mp.principal_moments_kgm2[2] - mp.principal_moments_kgm2[0], 0.0, 1e-10 * I0);
  // A solid sphere of the polyhedron's volume (r_eff = (3V/4π)^(1/3)) has (2/5) m r_eff².
  // The mesh's volume deficit is a thin, nearly uniform skin, which changes m and I alike to
  // first order; what is left is second order in the ~0.2 % deficit, hence 1e-4.
  const double r_eff = std::cbrt(3.0 * mp.volume_m3 / (4.0 * kPi));
  EXPECT_NEAR(I0, 0.4 * m * r_eff * r_eff, 1e-4 * I0);
  // The naive comparison with r = 1 m is off by the deficit itself (> 1e-3).
  EXPECT_GT(std::abs(I0 - 0.4 * m) / (0.4 * m), 1e-3);
}

TEST(MassProperties, OpenMeshIsRefusedNamingAnEdge) {
  TargetMesh box = make_box(1, 2, 3);
  box.triangles.pop_back();  // remove one triangle: its three edges are now open
  box.face_material.pop_back();
  try {
    compute_mass_properties(box, 1.0);
    FAIL() << "an open mesh was accepted";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("not closed"), std::string::npos) << msg;
    EXPECT_NE(msg.find("3 open edges"), std::string::npos) << msg;
    EXPECT_NE(msg.find("edge ("), std::string::npos) << msg;
  }
  EXPECT_EQ(check_closed(box).open_edge_count, 3u);
}

TEST(MassProperties, FlippedFaceCountsAsOpen) {
  TargetMesh box = make_box(1, 1, 1);
  std::swap(box.triangles[0][1], box.triangles[0][2]);  // one face wound inward
  const ClosednessReport r = check_closed(box);
  EXPECT_EQ(r.open_edge_count, 3u);  // its three edges now run the same way twice
  EXPECT_THROW(compute_mass_properties(box, 1.0), std::runtime_error);
}

TEST(MassProperties, InsideOutMeshIsRefused) {
  TargetMesh box = make_box(1, 1, 1);
  for (auto& t : box.triangles) std::swap(t[1], t[2]);
  EXPECT_TRUE(check_closed(box).closed());
  try {
    compute_mass_properties(box, 1.0);
    FAIL() << "an inside-out mesh was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not positive"), std::string::npos) << e.what();
  }
}

TEST(MassProperties, DuplicatedVerticesAtOnePositionStillClose) {
  // Closedness compares positions, not indices: split the box's vertices per face.
  const TargetMesh box = make_box(1, 2, 3);
  TargetMesh split = box;
  split.vertices_m.clear();
  for (auto& t : split.triangles)
    for (int k = 0; k < 3; ++k) {
      split.vertices_m.push_back(box.vertices_m[t[k]]);
      t[k] = static_cast<int>(split.vertices_m.size()) - 1;
    }
  EXPECT_TRUE(check_closed(split).closed());
  EXPECT_NEAR(compute_mass_properties(split, 1.0).volume_m3, 6.0, 1e-12);
}

TEST(MassProperties, NonPositiveMassIsRefused) {
  EXPECT_THROW(compute_mass_properties(make_box(1, 1, 1), 0.0), std::invalid_argument);
  EXPECT_THROW(compute_mass_properties(make_box(1, 1, 1), -2.0), std::invalid_argument);
}

}  // namespace
}  // namespace despin::geometry
