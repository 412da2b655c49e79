// Torque-free rigid body with impulsive angular-momentum kicks (docs/physics.md).
//
// State: q_BN maps body-frame vectors to N (v_N = q_BN * v_B); omega_BN_B [rad/s].
// Integrator: 2-stage Gauss–Legendre (order 4) on (ω, q) with fixed-point iteration to
// round-off. Gauss collocation conserves every quadratic invariant exactly, so |L|², the
// rotational energy and |q| are conserved to round-off; substeps keep |ω|·h ≤ max_step_angle.
#pragma once

#include "physics/units.hpp"

namespace despin::physics {

struct RigidBodyState {
  Quat q_BN = Quat::Identity();
  Vec3 omega_BN_B = Vec3::Zero();
};

struct RigidBodyConfig {
  Mat3 inertia_B_kgm2 = Mat3::Identity();  // symmetric positive definite, about the CoM
  double max_step_angle_rad = 0.01;        // substep bound |ω|·h
};

class RigidBody {
 public:
  explicit RigidBody(RigidBodyConfig cfg);  // validates (SPD, triangle inequality)
  void reset(const RigidBodyState& s) { state_ = s; }
  const RigidBodyState& state() const { return state_; }

  // Torque-free propagation over dt_s ≥ 0.
  void propagate(double dt_s);
  // Impulsive angular momentum: ω_B += I⁻¹ ΔL_B.
  void apply_delta_L_B(const Vec3& delta_L_B_kgm2_s);
  void apply_delta_L_N(const Vec3& delta_L_N_kgm2_s);

  Vec3 L_B() const;                // I ω [kg m²/s]
  Vec3 L_N() const;
  double rotational_energy_J() const;  // ½ ωᵀ I ω
  const Mat3& inertia_B() const { return cfg_.inertia_B_kgm2; }
  const Mat3& inertia_inv_B() const { return inertia_inv_; }

 private:
  RigidBodyConfig cfg_;
  Mat3 inertia_inv_;
  RigidBodyState state_;
};

}  // namespace despin::physics
