// Pose of the disturbed beam for one pulse, in the target-centred inertial frame N.
//
// The target's centre of mass is the origin of N. A target displaced by d is equivalent to a
// laser displaced by −d, so the true laser origin is
//   o_N = laser_position_N_m + servicer_offset_N_m − target_offset_N_m.
// The jittered axis is the nominal aim rotated by jitter_angle_1 about e1 and jitter_angle_2
// about e2 of beam_frame_N(aim): a_N = AngleAxis(θ1, e1) · AngleAxis(θ2, e2) · aim.
// For small angles the axis tilts by θ2 towards +e1 and by θ1 towards −e2.
#pragma once

#include "physics/units.hpp"

namespace despin::trace {

// Pointing and position disturbances of one pulse.
struct Disturbance {
  double jitter_angle_1_rad = 0.0;  // rotation of the beam axis about beam-frame e1
  double jitter_angle_2_rad = 0.0;  // about e2
  Vec3 servicer_offset_N_m = Vec3::Zero();  // true laser position = nominal + offset
  Vec3 target_offset_N_m = Vec3::Zero();    // true target CoM = origin + offset
};

struct BeamPose {
  Vec3 origin_N_m = Vec3::Zero();        // true laser exit aperture, target-centred
  Vec3 axis_N = Vec3::UnitX();           // disturbed beam axis (unit)
  Mat3 frame_N = Mat3::Identity();       // beam_frame_N(axis_N): columns e1, e2, axis
};

// Throws std::invalid_argument if aim_dir_N is not unit (|‖aim‖ − 1| > 1e-6) or any input
// is not finite.
BeamPose disturbed_beam_pose(const Vec3& laser_position_N_m, const Vec3& aim_dir_N,
                             const Disturbance& disturbance);

}  // namespace despin::trace
