// A measured rotation state of the target (the in-process form of the DDS type
// despin::RotationMeasurement, idl/despin.idl): angular velocity and/or attitude and/or a spin
// period, each with its covariance, stamped with the mission time at which it was true.
#pragma once

#include <cstdint>
#include <string>

#include "physics/units.hpp"

namespace despin::mission {

struct RotationMeasurement {
  uint64_t seq = 0;        // counter of its source
  double t_s = 0.0;        // mission time the measurement refers to (not its arrival) [s]
  std::string source;      // "plant", "csv:<file>", ...
  bool has_omega = false;
  Vec3 omega_BN_B_rad_s = Vec3::Zero();
  Mat3 omega_cov_rad2_s2 = Mat3::Zero();
  bool has_attitude = false;
  Quat q_BN = Quat::Identity();
  Mat3 attitude_cov_rad2 = Mat3::Zero();  // of the rotation-vector error in B
  bool has_period = false;
  double spin_period_s = 0.0;             // 2π / |ω|
  double period_sigma_s = 0.0;            // 1σ
};

}  // namespace despin::mission
