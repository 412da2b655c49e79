#include "mission/cores/twin_core.hpp"

#include <stdexcept>

namespace despin::mission {

TwinCore::TwinCore(TwinConfig cfg)
    : cfg_(std::move(cfg)),
      body_(physics::RigidBodyConfig{cfg_.inertia_B_kgm2, cfg_.max_step_angle_rad}) {
  if (!(cfg_.rep_rate_hz > 0.0)) throw std::invalid_argument("twin: rep_rate_hz must be > 0");
  reset();
}

void TwinCore::reset() {
  body_.reset(cfg_.initial);
  seq_ = 0;
}

TwinState TwinCore::state() const {
  TwinState s;
  s.seq = seq_;
  s.t_s = static_cast<double>(seq_) / cfg_.rep_rate_hz;
  s.q_BN = body_.state().q_BN;
  s.omega_BN_B_rad_s = body_.state().omega_BN_B;
  s.L_N_kgm2_s = body_.L_N();
  return s;
}

void TwinCore::restore(uint64_t seq, const Quat& q_BN, const Vec3& omega_BN_B_rad_s) {
  body_.reset(physics::RigidBodyState{q_BN, omega_BN_B_rad_s});
  seq_ = seq;
}

void TwinCore::step(const Vec3& delta_L_N_kgm2_s) {
  body_.apply_delta_L_N(delta_L_N_kgm2_s);
  body_.propagate(1.0 / cfg_.rep_rate_hz);
  ++seq_;
}

}  // namespace despin::mission
