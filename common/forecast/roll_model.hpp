// The response model over the whole attitude (docs/forecast.md): ResponseGrids over the view
// direction in B, one per roll of the target about the line of sight, on a lattice of rolls
// k · roll_step, built when a pulse first needs them, linear between the two slices around
// the attitude's roll. The roll matters although the laser sees the same body from the same
// direction: the optimiser's merit map has its pixel grid fixed in N (the beam frame), and on
// DMSP a 3° roll doubles the exact ΔL_z per revolution (docs/forecast.md, "Measured").
#pragma once

#include <cstdint>
#include <functional>
#include <map>

#include "forecast/response_grid.hpp"

namespace despin::forecast {

class RollModel {
 public:
  // make_slice(k, roll_rad) returns the grid at roll k · roll_step_rad (k in (−n/2, n/2],
  // n = round(2π / roll_step_rad)); called once per slice, in the order pulses need them.
  using SliceMaker = std::function<ResponseGrid(int k, double roll_rad)>;
  RollModel(double roll_step_rad, Vec3 laser_position_N_m, SliceMaker make_slice);
  // One grid for every roll (a model that ignores the roll, e.g. in tests).
  static RollModel uniform(ResponseGrid grid, Vec3 laser_position_N_m);

  PulseResponse at(const Quat& q_BN);  // may build a slice
  double roll_step_rad() const { return step_; }
  size_t slices() const { return slices_.size(); }
  double roll_min_rad() const { return roll_min_; }  // over every at() so far
  double roll_max_rad() const { return roll_max_; }
  double view_elevation_max_rad() const { return elevation_max_; }
  const ResponseGrid& slice(int k);

 private:
  int wrap(int k) const;
  double step_;
  int n_;
  Vec3 laser_N_;
  SliceMaker make_;
  std::map<int, ResponseGrid> slices_;
  bool uniform_ = false;
  double roll_min_ = 0.0, roll_max_ = 0.0, elevation_max_ = 0.0;
  bool seen_ = false;
};

}  // namespace despin::forecast
