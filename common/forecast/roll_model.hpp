// The response model over the whole attitude (docs/forecast.md): cells on a lattice of the
// target's roll about the line of sight (k · roll_step) and of the view's elevation in B
// (j · elevation_step), each a ResponseGrid over the view's azimuth at that roll and
// elevation, built when a pulse first needs it, bilinear in roll and elevation between the
// four cells around the attitude. The roll matters although the laser sees the same body
// from the same direction: the optimiser's merit map has its pixel grid fixed in N (the beam
// frame), and on DMSP a 3° roll doubles the exact ΔL_z per revolution. The elevation matters
// as soon as L tilts toward the laser: 0.36° moves DMSP's ΔL_z by 5 % (docs/forecast.md).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <utility>

#include "forecast/response_grid.hpp"

namespace despin::forecast {

class RollModel {
 public:
  // make_cell(k, j, roll_rad, elevation_rad) returns the grid at roll k · roll_step_rad
  // (k in (−n/2, n/2], n = round(2π / roll_step_rad)) and view elevation j · elevation_step_rad;
  // called once per cell, in the order pulses need them.
  using CellMaker = std::function<ResponseGrid(int k, int j, double roll_rad, double elevation_rad)>;
  // interpolate: bilinear between the four cells around the attitude; else the nearest cell.
  RollModel(double roll_step_rad, double elevation_step_rad, Vec3 laser_position_N_m, CellMaker make_cell,
            bool interpolate = true);
  // One grid for every roll and elevation (a model that ignores both, e.g. in tests).
  static RollModel uniform(ResponseGrid grid, Vec3 laser_position_N_m);

  PulseResponse at(const Quat& q_BN);  // may build cells
  double roll_step_rad() const { return step_; }
  double elevation_step_rad() const { return el_step_; }
  size_t cells() const { return cells_.size(); }
  double roll_min_rad() const { return roll_min_; }  // over every at() so far
  double roll_max_rad() const { return roll_max_; }
  double view_elevation_min_rad() const { return el_min_; }
  double view_elevation_max_rad() const { return el_max_; }
  const ResponseGrid& cell(int k, int j);

 private:
  int wrap(int k) const;
  double step_, el_step_;
  int n_;
  Vec3 laser_N_;
  CellMaker make_;
  std::map<std::pair<int, int>, ResponseGrid> cells_;
  bool uniform_ = false;
  bool interpolate_ = true;
  double roll_min_ = 0.0, roll_max_ = 0.0, el_min_ = 0.0, el_max_ = 0.0;
  bool seen_ = false;
};

}  // namespace despin::forecast
