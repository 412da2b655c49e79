// Beam-steering core (docs/targets.md): turns the optimiser's commanded aim into the aim that fires,
// with the limits of a real steering mirror. Part of the disturbance chain beside the OU
// jitter (jitter_core.hpp), applied before it.
//
// Steering angles (α1, α2) are rotations about e1 and e2 of beam_frame_N(boresight), the
// boresight pointing from the nominal laser position to the target's centre of mass:
//   aim(α1, α2) = AngleAxis(α1, e1) · AngleAxis(α2, e2) · boresight   (the jitter convention),
// inverted exactly by α2 = asin(c_1), α1 = atan2(−c_2, c_3), c = frameᵀ · aim.
// Per pulse, in this order:
//   1. a commanded hold is passed through; the mirror stays where it is;
//   2. field of regard: a command more than field_of_regard_rad from the boresight is held
//      (no pulse) and the mirror stays;
//   3. resolution: the set point is the command with each angle rounded to a multiple of
//      resolution_rad (error ≤ half a step per angle);
//   4. slew: the mirror moves toward the set point by at most max_slew_rad (Euclidean in
//      (α1, α2)) per pulse interval; the pulse fires where the mirror is, so a far command is
//      reached over several pulses;
//   5. bias: the constant offset (bias_1_rad, bias_2_rad) is added to the mirror angles.
// The mirror starts at the boresight (reset()). A zero in any limit switches it off; with all
// of them off step() returns the command unchanged, bit for bit.
// Range error (defocus) is not a steering angle: fired_beam() shifts the beam's focus.
#pragma once

#include "optimise/aim_optimiser.hpp"
#include "physics/beam.hpp"

namespace despin::mission {

struct SteeringAngles {
  double alpha_1_rad = 0.0;  // about e1 of the boresight frame
  double alpha_2_rad = 0.0;  // about e2
};

struct BeamSteeringConfig {
  Vec3 boresight_N = Vec3::UnitX();  // unit, laser → target centre of mass
  double bias_1_rad = 0.0;
  double bias_2_rad = 0.0;
  double resolution_rad = 0.0;       // ≥ 0, 0 = continuous
  double max_slew_rad = 0.0;         // per pulse interval, ≥ 0, 0 = unlimited
  double field_of_regard_rad = 0.0;  // half-angle, [0, π/2), 0 = unlimited
};

// Throws std::invalid_argument naming the field and its allowed range.
void validate(const BeamSteeringConfig& cfg);

struct SteeringOutput {
  optimise::AimDecision fired;            // what the tracer fires (hold_fire when held)
  bool held_by_field_of_regard = false;
  SteeringAngles mirror;                  // mirror angles after this pulse's slew (no bias)
  double slew_remaining_rad = 0.0;        // distance from the mirror to the set point
};

class BeamSteering {
 public:
  using Config = BeamSteeringConfig;
  explicit BeamSteering(Config cfg);

  void reset();                                              // mirror at the boresight
  SteeringOutput step(const optimise::AimDecision& commanded);

  SteeringAngles angles_of(const Vec3& dir_N) const;         // exact inverse of direction_of
  Vec3 direction_of(const SteeringAngles& a) const;          // unit
  double off_boresight_rad(const Vec3& dir_N) const;
  bool ideal() const { return ideal_; }
  const Config& config() const { return cfg_; }
  const SteeringAngles& mirror() const { return mirror_; }

 private:
  Config cfg_;
  Mat3 frame_N_;        // columns e1, e2, boresight
  bool ideal_ = true;
  SteeringAngles mirror_;
};

// The beam the laser actually fires for a range error e = assumed − true range [m]: the focus
// lands e beyond the nominal one (focus_distance_m + e). Throws if that is not > 0.
physics::BeamConfig fired_beam(const physics::BeamConfig& nominal, double range_error_m);

}  // namespace despin::mission
