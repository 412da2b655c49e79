#include "mission/cores/beam_steering.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace despin::mission {
namespace {

void check(bool ok, const std::string& field, double v, const std::string& range) {
  if (!ok)
    throw std::invalid_argument("BeamSteeringConfig." + field + " = " + std::to_string(v) +
                                ": allowed range " + range);
}

double quantise(double a, double step) { return step > 0.0 ? step * std::round(a / step) : a; }

}  // namespace

void validate(const BeamSteeringConfig& c) {
  const double n = c.boresight_N.norm();
  check(std::isfinite(n) && std::abs(n - 1.0) <= 1e-9, "boresight_N (norm)", n, "1 ± 1e-9");
  check(std::isfinite(c.bias_1_rad), "bias_1_rad", c.bias_1_rad, "finite");
  check(std::isfinite(c.bias_2_rad), "bias_2_rad", c.bias_2_rad, "finite");
  check(c.resolution_rad >= 0.0 && std::isfinite(c.resolution_rad), "resolution_rad",
        c.resolution_rad, "[0, inf)");
  check(c.max_slew_rad >= 0.0 && std::isfinite(c.max_slew_rad), "max_slew_rad", c.max_slew_rad,
        "[0, inf)");
  check(c.field_of_regard_rad >= 0.0 && c.field_of_regard_rad < 0.5 * units::kPi,
        "field_of_regard_rad", c.field_of_regard_rad, "[0, pi/2)");
}

BeamSteering::BeamSteering(Config cfg) : cfg_(std::move(cfg)) {
  validate(cfg_);
  frame_N_ = physics::beam_frame_N(cfg_.boresight_N);
  ideal_ = cfg_.bias_1_rad == 0.0 && cfg_.bias_2_rad == 0.0 && cfg_.resolution_rad == 0.0 &&
           cfg_.max_slew_rad == 0.0 && cfg_.field_of_regard_rad == 0.0;
  reset();
}

void BeamSteering::reset() { mirror_ = SteeringAngles{}; }

SteeringAngles BeamSteering::angles_of(const Vec3& dir_N) const {
  const Vec3 c = frame_N_.transpose() * dir_N.normalized();
  return {std::atan2(-c.y(), c.z()), std::asin(std::clamp(c.x(), -1.0, 1.0))};
}

Vec3 BeamSteering::direction_of(const SteeringAngles& a) const {
  const Eigen::AngleAxisd r1(a.alpha_1_rad, frame_N_.col(0));
  const Eigen::AngleAxisd r2(a.alpha_2_rad, frame_N_.col(1));
  return (r1 * (r2 * frame_N_.col(2))).normalized();
}

double BeamSteering::off_boresight_rad(const Vec3& dir_N) const {
  const Vec3 c = frame_N_.transpose() * dir_N.normalized();
  return std::atan2(std::hypot(c.x(), c.y()), c.z());
}

SteeringOutput BeamSteering::step(const optimise::AimDecision& commanded) {
  SteeringOutput out;
  out.fired = commanded;
  out.mirror = mirror_;
  if (ideal_ || commanded.hold_fire) return out;  // 1. (and the ideal mirror: unchanged)

  if (cfg_.field_of_regard_rad > 0.0 &&                                     // 2.
      off_boresight_rad(commanded.aim_dir_N) > cfg_.field_of_regard_rad) {
    out.fired.hold_fire = true;
    out.held_by_field_of_regard = true;
    return out;
  }
  const SteeringAngles cmd = angles_of(commanded.aim_dir_N);
  const SteeringAngles set{quantise(cmd.alpha_1_rad, cfg_.resolution_rad),  // 3.
                           quantise(cmd.alpha_2_rad, cfg_.resolution_rad)};
  const double d1 = set.alpha_1_rad - mirror_.alpha_1_rad;                  // 4.
  const double d2 = set.alpha_2_rad - mirror_.alpha_2_rad;
  const double d = std::hypot(d1, d2);
  if (cfg_.max_slew_rad > 0.0 && d > cfg_.max_slew_rad) {
    const double f = cfg_.max_slew_rad / d;
    mirror_.alpha_1_rad += f * d1;
    mirror_.alpha_2_rad += f * d2;
    out.slew_remaining_rad = d - cfg_.max_slew_rad;
  } else {
    mirror_ = set;
  }
  out.mirror = mirror_;
  out.fired.aim_dir_N = direction_of({mirror_.alpha_1_rad + cfg_.bias_1_rad,  // 5.
                                      mirror_.alpha_2_rad + cfg_.bias_2_rad});
  return out;
}

physics::BeamConfig fired_beam(const physics::BeamConfig& nominal, double range_error_m) {
  physics::BeamConfig b = nominal;
  b.focus_distance_m = nominal.focus_distance_m + range_error_m;
  if (!(b.focus_distance_m > 0.0) || !std::isfinite(b.focus_distance_m))
    throw std::invalid_argument("range error " + std::to_string(range_error_m) +
                                " m puts the focus at " + std::to_string(b.focus_distance_m) +
                                " m: focus_distance_m + range_error_m must be > 0");
  return b;
}

}  // namespace despin::mission
