#include "forecast/spin_frame.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace despin::forecast {
namespace {

constexpr double kSnapRad = 1e-9;        // an axis this close to a body axis is that axis
constexpr double kDegenerate = 1e-9;     // eigenvalues this close (of the largest) are one space

// u (unit) as the body axis it is within kSnapRad of, else u.
Vec3 snapped(const Vec3& u) {
  for (int i = 0; i < 3; ++i) {
    const Vec3 b = Vec3::Unit(i);
    if (u.cross(b).norm() < kSnapRad) return u.dot(b) > 0.0 ? b : Vec3(-b);
  }
  return u;
}

}  // namespace

Mat3 SpinFrame::axes_B() const { return identity ? Mat3::Identity() : q_BS.toRotationMatrix(); }

Quat SpinFrame::attitude_SN(const Quat& q_BN) const { return identity ? q_BN : Quat((q_BN * q_BS).normalized()); }

Quat SpinFrame::attitude_BN(const Quat& q_SN) const {
  return identity ? q_SN : Quat((q_SN * q_BS.conjugate()).normalized());
}

std::string SpinFrame::key_text() const {
  if (identity) return "";
  char b[160];
  std::snprintf(b, sizeof b, "spin_frame q_BS %.17g %.17g %.17g %.17g", q_BS.w(), q_BS.x(), q_BS.y(), q_BS.z());
  return b;
}

SpinFrame spin_frame_for(const Mat3& inertia, const Vec3& omega) {
  if (!inertia.allFinite() || !omega.allFinite()) {
    throw std::invalid_argument("spin frame: the inertia tensor and the body rates must be finite");
  }
  const Mat3 I = 0.5 * (inertia + inertia.transpose());
  const Eigen::SelfAdjointEigenSolver<Mat3> es(I);
  if (es.info() != Eigen::Success || !(es.eigenvalues().minCoeff() > 0.0)) {
    throw std::invalid_argument("spin frame: the inertia tensor must be symmetric positive definite");
  }
  const Vec3 L = I * omega;
  if (!(L.norm() > 0.0)) return {};
  // Eigenspaces (eigenvalues ascending): the one L lies nearest, and L's direction in it.
  const Vec3 lambda = es.eigenvalues();
  const double tol = kDegenerate * lambda.maxCoeff();
  Vec3 z = Vec3::Zero();
  double best = -1.0;
  for (int i = 0; i < 3;) {
    int end = i + 1;
    while (end < 3 && lambda(end) - lambda(i) <= tol) ++end;
    Vec3 proj = Vec3::Zero();
    for (int k = i; k < end; ++k) proj += es.eigenvectors().col(k).dot(L) * es.eigenvectors().col(k);
    if (proj.norm() > best + 1e-12 * L.norm()) {
      best = proj.norm();
      z = proj;
    }
    i = end;
  }
  z = snapped(z.normalized());
  if (z.dot(L) < 0.0) z = -z;
  // x_S: the body axis most nearly across z_S, made orthogonal to it.
  int across = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(z(i)) < std::abs(z(across)) - 1e-12) across = i;
  }
  const Vec3 b = Vec3::Unit(across);
  const Vec3 x = (b - b.dot(z) * z).normalized();  // exact when z_S is a body axis
  const Vec3 y = z.cross(x);
  Mat3 R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  SpinFrame f;
  if (R == Mat3::Identity()) return f;
  f.identity = false;
  f.q_BS = Quat(R).normalized();
  return f;
}

}  // namespace despin::forecast
