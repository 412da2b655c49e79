// Torque-free rigid body: 2-stage Gauss–Legendre collocation on (ω, q) (see rigid_body.hpp).
#include "physics/rigid_body.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace despin::physics {
namespace {

using Vec4 = Eigen::Vector4d;  // quaternion as (w, x, y, z)

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("physics/rigid_body: " + what);
}

void validate(const RigidBodyConfig& cfg) {
  const Mat3& I = cfg.inertia_B_kgm2;
  if (!I.allFinite()) fail("RigidBodyConfig.inertia_B_kgm2 has a non-finite entry");
  const double scale = I.cwiseAbs().maxCoeff();
  const double asym = (I - I.transpose()).cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) fail("RigidBodyConfig.inertia_B_kgm2 is zero");
  if (asym > 1e-12 * scale)
    fail("RigidBodyConfig.inertia_B_kgm2 is not symmetric (max |I - I^T| = " + num(asym) +
         " kg m^2)");
  Eigen::SelfAdjointEigenSolver<Mat3> es(I);
  const Vec3 p = es.eigenvalues();  // ascending
  if (!(p(0) > 0.0))
    fail("RigidBodyConfig.inertia_B_kgm2 is not positive definite (smallest principal moment " +
         num(p(0)) + " kg m^2, must be > 0)");
  // Triangle inequality of a physical body: the largest moment ≤ the sum of the other two.
  if (p(2) > (p(0) + p(1)) * (1.0 + 1e-12))
    fail("RigidBodyConfig.inertia_B_kgm2 violates the triangle inequality: largest principal "
         "moment " + num(p(2)) + " kg m^2 > sum of the others " + num(p(0) + p(1)) + " kg m^2");
  if (!std::isfinite(cfg.max_step_angle_rad) || cfg.max_step_angle_rad <= 0.0 ||
      cfg.max_step_angle_rad > 0.5)
    fail("RigidBodyConfig.max_step_angle_rad = " + num(cfg.max_step_angle_rad) +
         " rad, allowed (0, 0.5] rad");
}

struct Deriv {
  Vec3 domega;
  Vec4 dq;
};

// Euler's equations I ω̇ = (I ω) × ω and q̇ = ½ q ⊗ (0, ω).
inline Deriv rhs(const Mat3& I, const Mat3& Iinv, const Vec3& w, const Vec4& q) {
  Deriv d;
  d.domega = Iinv * (I * w).cross(w);
  const Vec3 v(q(1), q(2), q(3));
  const Vec3 vq = q(0) * w + v.cross(w);
  d.dq = 0.5 * Vec4(-v.dot(w), vq(0), vq(1), vq(2));
  return d;
}

}  // namespace

RigidBody::RigidBody(RigidBodyConfig cfg) : cfg_(std::move(cfg)) {
  validate(cfg_);
  // Exact symmetry keeps ω·Iω a true quadratic invariant of the discrete map.
  cfg_.inertia_B_kgm2 = 0.5 * (cfg_.inertia_B_kgm2 + cfg_.inertia_B_kgm2.transpose()).eval();
  inertia_inv_ = cfg_.inertia_B_kgm2.inverse();
}

void RigidBody::propagate(double dt_s) {
  if (!std::isfinite(dt_s) || dt_s < 0.0)
    fail("propagate: dt_s = " + num(dt_s) + " s, must be finite and >= 0");
  if (dt_s == 0.0) return;

  const Mat3& I = cfg_.inertia_B_kgm2;
  const Mat3& Iinv = inertia_inv_;
  Vec3 w = state_.omega_BN_B;
  Vec4 q(state_.q_BN.w(), state_.q_BN.x(), state_.q_BN.y(), state_.q_BN.z());

  const double rate = w.norm();
  const int n_sub = std::max(1, static_cast<int>(std::ceil(rate * dt_s / cfg_.max_step_angle_rad)));
  const double h = dt_s / n_sub;

  // Gauss–Legendre, 2 stages: c = ½ ∓ √3/6, A = [[¼, ¼ − √3/6], [¼ + √3/6, ¼]], b = (½, ½).
  const double r3 = std::sqrt(3.0) / 6.0;
  const double a11 = 0.25, a12 = 0.25 - r3, a21 = 0.25 + r3, a22 = 0.25;

  for (int s = 0; s < n_sub; ++s) {
    Deriv k1 = rhs(I, Iinv, w, q);
    Deriv k2 = k1;
    const double w_scale = std::max(w.norm(), 1e-300);
    for (int it = 0; it < 50; ++it) {
      const Deriv n1 = rhs(I, Iinv, w + h * (a11 * k1.domega + a12 * k2.domega),
                           q + h * (a11 * k1.dq + a12 * k2.dq));
      const Deriv n2 = rhs(I, Iinv, w + h * (a21 * k1.domega + a22 * k2.domega),
                           q + h * (a21 * k1.dq + a22 * k2.dq));
      // Change of the stage values the iteration produces, relative to the state.
      const double dw = h * std::max((n1.domega - k1.domega).norm(), (n2.domega - k2.domega).norm());
      const double dq = h * std::max((n1.dq - k1.dq).norm(), (n2.dq - k2.dq).norm());
      k1 = n1;
      k2 = n2;
      if (dw <= 1e-15 * w_scale && dq <= 1e-15) break;
    }
    w += h * 0.5 * (k1.domega + k2.domega);
    q += h * 0.5 * (k1.dq + k2.dq);
  }
  // Gauss collocation keeps |q| to round-off; renormalising removes the round-off walk.
  q.normalize();
  state_.omega_BN_B = w;
  state_.q_BN = Quat(q(0), q(1), q(2), q(3));
}

void RigidBody::apply_delta_L_B(const Vec3& delta_L_B_kgm2_s) {
  if (!delta_L_B_kgm2_s.allFinite()) fail("apply_delta_L_B: delta_L_B has a non-finite entry");
  state_.omega_BN_B += inertia_inv_ * delta_L_B_kgm2_s;
}

void RigidBody::apply_delta_L_N(const Vec3& delta_L_N_kgm2_s) {
  if (!delta_L_N_kgm2_s.allFinite()) fail("apply_delta_L_N: delta_L_N has a non-finite entry");
  apply_delta_L_B(state_.q_BN.normalized().conjugate() * delta_L_N_kgm2_s);
}

Vec3 RigidBody::L_B() const { return cfg_.inertia_B_kgm2 * state_.omega_BN_B; }

Vec3 RigidBody::L_N() const { return state_.q_BN.normalized() * L_B(); }

double RigidBody::rotational_energy_J() const {
  return 0.5 * state_.omega_BN_B.dot(cfg_.inertia_B_kgm2 * state_.omega_BN_B);
}

}  // namespace despin::physics
