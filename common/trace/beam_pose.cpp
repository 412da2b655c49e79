#include "trace/beam_pose.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "physics/beam.hpp"

namespace despin::trace {
namespace {

void require_finite(const Vec3& v, const char* field) {
  if (!v.allFinite()) {
    std::ostringstream msg;
    msg << "PulseInput." << field << " = (" << v.transpose() << ") must be finite";
    throw std::invalid_argument(msg.str());
  }
}

void require_finite(double x, const char* field) {
  if (!std::isfinite(x)) {
    throw std::invalid_argument(std::string("PulseInput.disturbance.") + field + " = " +
                                std::to_string(x) + " must be finite");
  }
}

}  // namespace

BeamPose disturbed_beam_pose(const Vec3& laser_position_N_m, const Vec3& aim_dir_N,
                             const Disturbance& d) {
  require_finite(laser_position_N_m, "laser_position_N_m");
  require_finite(aim_dir_N, "aim_dir_N");
  require_finite(d.servicer_offset_N_m, "disturbance.servicer_offset_N_m");
  require_finite(d.target_offset_N_m, "disturbance.target_offset_N_m");
  require_finite(d.jitter_angle_1_rad, "jitter_angle_1_rad");
  require_finite(d.jitter_angle_2_rad, "jitter_angle_2_rad");
  const double norm = aim_dir_N.norm();
  if (std::abs(norm - 1.0) > 1e-6) {
    std::ostringstream msg;
    msg << "PulseInput.aim_dir_N = (" << aim_dir_N.transpose() << ") has norm " << norm
        << "; it must be a unit vector (|norm - 1| <= 1e-6)";
    throw std::invalid_argument(msg.str());
  }
  const Vec3 aim = aim_dir_N / norm;
  const Mat3 nominal = physics::beam_frame_N(aim);
  const Eigen::AngleAxisd rot1(d.jitter_angle_1_rad, nominal.col(0));
  const Eigen::AngleAxisd rot2(d.jitter_angle_2_rad, nominal.col(1));

  BeamPose pose;
  pose.origin_N_m = laser_position_N_m + d.servicer_offset_N_m - d.target_offset_N_m;
  pose.axis_N = (rot1 * rot2 * aim).normalized();
  pose.frame_N = physics::beam_frame_N(pose.axis_N);
  return pose;
}

}  // namespace despin::trace
