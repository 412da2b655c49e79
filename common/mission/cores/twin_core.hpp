// Twin propagator core: the target's rotation state between pulses (docs/architecture.md, step 1 and 5).
// No DDS. The same class runs in `despin run --mode inproc` and inside despin-twin.
#pragma once

#include <cstdint>

#include "physics/rigid_body.hpp"

namespace despin::mission {

struct TwinConfig {
  Mat3 inertia_B_kgm2 = Mat3::Identity();
  physics::RigidBodyState initial;
  double rep_rate_hz = 50.0;
  double max_step_angle_rad = 0.01;
};

// Attitude and rates just before pulse `seq` (t_s = seq / f_rep).
struct TwinState {
  uint64_t seq = 0;
  double t_s = 0.0;
  Quat q_BN = Quat::Identity();
  Vec3 omega_BN_B_rad_s = Vec3::Zero();
  Vec3 L_N_kgm2_s = Vec3::Zero();
};

class TwinCore {
 public:
  explicit TwinCore(TwinConfig cfg);
  void reset();
  TwinState state() const;
  // Applies pulse `seq`'s angular impulse (zero for a held pulse) at the pulse time, then
  // propagates torque-free to the next pulse and advances seq.
  void step(const Vec3& delta_L_N_kgm2_s);
  // Continues from a state this core produced (a checkpoint of a killed twin): attitude,
  // rates and seq; t_s and L_N follow from them. Bit-identical to never having stopped.
  void restore(uint64_t seq, const Quat& q_BN, const Vec3& omega_BN_B_rad_s);
  const TwinConfig& config() const { return cfg_; }
  const physics::RigidBody& body() const { return body_; }

 private:
  TwinConfig cfg_;
  physics::RigidBody body_;
  uint64_t seq_ = 0;
};

}  // namespace despin::mission
