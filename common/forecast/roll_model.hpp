// The response model over the whole attitude (docs/forecast.md): cells on a lattice of the
// target's roll about the line of sight ((k + ½) · roll_unit) and of the view's elevation
// ((j + ½) · elevation_unit), both measured in the spin frame S (spin_frame.hpp; S = B for a
// spin about z_B), each a ResponseGrid over the view's azimuth about z_S at that roll and
// elevation, built when a pulse first needs it. Cells sit half a unit off the lattice's lines
// so that none is posed at the aligned attitude (roll 0, elevation 0), where mirror-image aims
// tie and rounding picks one (docs/forecast.md, "The model's honesty"). The roll matters although the laser sees the
// same body from the same direction: the optimiser's merit map has its pixel grid fixed in N
// (the beam frame), and on DMSP a 3° roll doubles the exact ΔL_z per revolution. The
// elevation matters as soon as L tilts toward the laser: 0.36° moves DMSP's ΔL_z by 5 %.
//
// A lookup reads the cells of one of several lattices on that unit lattice (Lattice: every
// roll_units-th and elevation_units-th cell, the nearest one or bilinear between the four
// around), chosen by the caller: ModelPulseSource picks the lattice by how far the attitude
// swept over the last revolution (the "hold" lattice while it holds still, a coarse bilinear
// one while it nutates). Lattices share the cells where they meet.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "forecast/response_grid.hpp"
#include "forecast/spin_frame.hpp"

namespace despin::forecast {

// A lookup lattice: cells every roll_units × elevation_units of the model's unit lattice.
struct Lattice {
  int roll_units = 1, elevation_units = 1;  // ≥ 1
  bool interpolate = false;                 // bilinear between the four cells around; else the nearest
  // for_sweep() picks the last lattice (ascending) whose min_sweep_rad the sweep reaches.
  double min_sweep_rad = 0.0;
  // Hysteresis: once in use, the lattice is kept while the sweep stays at or above this fraction
  // of its min_sweep_rad (in (0, 1]; 1: none). A sweep that wavers about a threshold otherwise
  // switches between two lattices, and each builds its own cells where the other had answered.
  double keep_above_fraction = 1.0;
  // > 0: this lattice's cells are grids of this many azimuth nodes (made by the model's sized
  // cell maker, kept apart from the cells of the model's own node count); 0: the model's own.
  int azimuth_nodes = 0;
};

// Near the aligned attitude (roll 0, elevation 0) mirror-image aims tie, and a hair off it the
// optimiser's choice at each azimuth follows the DIRECTION of the attitude's offset from
// alignment, not its size: the response is constant on sectors around it, with boundaries that
// differ from one azimuth to the next (docs/forecast.md, "Near alignment"). So within read_radius_rad
// of alignment a pulse reads the tie cell of its own offset's sector: sector m of `sectors`
// covers the directions atan2(elevation, roll) in [m, m + 1) · 2π / sectors, and its cell is
// posed at pose_radius_rad along the sector's middle direction.
//
// Rings (ring_ratio > 1): beyond read_radius_rad the same sectors continue outward in rings of
// geometric width: ring i ≥ 1 covers offsets [R g^(i−1), R g^i) (R = read_radius_rad, g =
// ring_ratio) and its cell of sector m is posed at R g^(i−½) along the sector's middle, out to
// outer_radius_rad. Ring 0 is the tie disk itself. Who reads the rings is the caller's choice
// (ModelPulseSource: the revolutions whose attitude circles around alignment).
struct TieSectors {
  int sectors = 0;                // 0: off; else [4, 1024], a multiple of 4
  double pose_radius_rad = 0.0;   // (0, read_radius_rad]
  double read_radius_rad = 0.0;   // > 0
  double ring_ratio = 0.0;        // 0: no rings; else > 1
  double outer_radius_rad = 0.0;  // with rings: > read_radius_rad
  // Beyond the tie disk: bilinear in (sector direction, log radius) between the four ring cells
  // around the offset; else the cell of the offset's own sector and ring.
  bool interpolate_rings = false;
};

// Where a pulse's attitude is on the model's axes, measured in the spin frame S (spin_frame.hpp).
struct ViewAngles {
  Vec3 view_S = Vec3::UnitX();  // laser direction seen from the target, in S (not normalised)
  double roll_rad = 0.0;        // of S about the line of sight (response_builder.hpp)
  double elevation_rad = 0.0;   // of view_S over x_S-y_S
};

class RollModel {
 public:
  // make_cell(k, j, roll_rad, elevation_rad) returns the grid at roll (k + ½) · roll_unit_rad
  // (k in (−n/2, n/2], n = round(2π / roll_unit_rad)) and view elevation (j + ½) ·
  // elevation_unit_rad; called once per cell, in the order pulses need them.
  using CellMaker = std::function<ResponseGrid(int k, int j, double roll_rad, double elevation_rad)>;
  // The same for a lattice of its own azimuth node count (Lattice::azimuth_nodes > 0).
  using SizedCellMaker =
      std::function<ResponseGrid(int k, int j, int azimuth_nodes, double roll_rad, double elevation_rad)>;
  // make_tie_cell(m, ring, sectors, roll_rad, elevation_rad) returns the cell of tie sector m in
  // ring `ring` (0: the tie disk), posed there.
  using TieCellMaker = std::function<ResponseGrid(int m, int ring, int sectors, double roll_rad, double elevation_rad)>;
  // lattices[i] is lookup lattice i (at least one, min_sweep_rad ascending; at(q) uses lattice 0).
  // Throws std::invalid_argument for a unit out of range, an empty list or a lattice under 1 unit.
  RollModel(double roll_unit_rad, double elevation_unit_rad, Vec3 laser_position_N_m, CellMaker make_cell,
            std::vector<Lattice> lattices);
  // One lattice of these steps (bilinear, or the nearest cell).
  RollModel(double roll_step_rad, double elevation_step_rad, Vec3 laser_position_N_m, CellMaker make_cell,
            bool interpolate = true);
  // One grid for every roll and elevation (a model that ignores both, e.g. in tests).
  static RollModel uniform(ResponseGrid grid, Vec3 laser_position_N_m);

  // The frame the angles are measured in (S = B unless set); set it before the first cell is
  // built (throws std::logic_error after). The cells' maker must build them in the same frame.
  void set_spin_frame(const SpinFrame& frame);
  const SpinFrame& spin_frame() const { return frame_; }
  ViewAngles angles(const Quat& q_BN) const;
  // Needed (std::logic_error at the first lookup otherwise) when a lattice has azimuth_nodes > 0.
  void set_sized_cell_maker(SizedCellMaker make);
  // Tie sectors (above); set before the first cell is built (std::logic_error after).
  // Throws std::invalid_argument for sectors or radii out of range or a missing maker.
  void set_tie_sectors(const TieSectors& tie, TieCellMaker make_tie_cell);
  const TieSectors& tie_sectors() const { return tie_; }
  bool near_tie(const ViewAngles& a) const;  // within the read radius (false when off)
  bool in_rings(const ViewAngles& a) const;  // within the outer radius of the rings (false without)
  int tie_sector(const ViewAngles& a) const;  // the sector of a's offset direction
  int tie_ring(const ViewAngles& a) const;    // the ring of a's offset size (0: the tie disk)
  // The pose of the cell of tie sector m in ring `ring`: (roll, elevation) in rad.
  std::pair<double, double> tie_pose_rad(int m, int ring = 0) const;
  // The tie cell of a's own sector within the disk, beyond it its ring cells (bilinear, or its
  // own with interpolate_rings off), counted as a lookup of `lattice` (call where near_tie(a) or
  // in_rings(a)).
  PulseResponse at_tie(const ViewAngles& a, size_t lattice);
  size_t tie_cells() const { return tie_cells_.size(); }  // built so far
  uint64_t tie_lookups() const { return tie_lookups_; }
  PulseResponse at(const ViewAngles& a, size_t lattice);  // may build cells
  PulseResponse at(const Quat& q_BN) { return at(angles(q_BN), 0); }
  // Cell (k, j) alone (units), whatever a's roll and elevation (they still count in the ranges
  // below), counted as a lookup of `lattice`: the caller pins the cell, e.g. to the attitude's
  // mean over a revolution.
  PulseResponse at_cell(const ViewAngles& a, int k, int j, size_t lattice);
  size_t lattices() const { return lattices_.size(); }
  // Centre of cell k (roll) and j (elevation), in rad.
  double cell_roll_rad(int k) const { return (k + 0.5) * step_; }
  double cell_elevation_rad(int j) const { return (j + 0.5) * el_step_; }
  // The cell of `lattice` whose centre is nearest (roll, elevation), in units (k, j).
  std::pair<int, int> nearest_cell(double roll_rad, double elevation_rad, size_t lattice) const;
  // The lattice for an attitude that swept `sweep_rad` of roll or elevation (the larger) over the
  // last revolution: the last one whose min_sweep_rad ≤ sweep_rad (0 if none).
  size_t for_sweep(double sweep_rad) const;
  // The same for a source reading lattice `in_use` so far: a coarser in_use is kept while
  // sweep_rad ≥ its keep_above_fraction · min_sweep_rad (hysteresis); else for_sweep(sweep_rad).
  size_t for_sweep(double sweep_rad, size_t in_use) const;
  const Lattice& lattice(size_t i) const { return lattices_.at(i); }
  double roll_unit_rad() const { return step_; }
  double elevation_unit_rad() const { return el_step_; }
  size_t cells() const { return cells_.size(); }
  double roll_min_rad() const { return roll_min_; }  // over every at() so far
  double roll_max_rad() const { return roll_max_; }
  double view_elevation_min_rad() const { return el_min_; }
  double view_elevation_max_rad() const { return el_max_; }
  uint64_t lookups(size_t lattice) const { return lookups_.at(lattice); }
  const ResponseGrid& cell(int k, int j);  // in units, of the model's own azimuth nodes

 private:
  const ResponseGrid& cell(int k, int j, int azimuth_nodes);  // 0: the model's own
  int wrap(int k) const;
  const ResponseGrid& tie_cell(int m, int ring);  // built when first needed
  void note(const ViewAngles& a);  // the ranges met
  double step_, el_step_;
  int n_;
  Vec3 laser_N_;
  CellMaker make_;
  SizedCellMaker make_sized_;
  std::vector<Lattice> lattices_;
  std::vector<uint64_t> lookups_;
  std::map<std::tuple<int, int, int>, ResponseGrid> cells_;  // by (k, j, azimuth nodes or 0)
  TieSectors tie_;
  TieCellMaker make_tie_;
  std::map<std::pair<int, int>, ResponseGrid> tie_cells_;  // by (sector, ring)
  uint64_t tie_lookups_ = 0;
  bool uniform_ = false;
  SpinFrame frame_;
  double roll_min_ = 0.0, roll_max_ = 0.0, el_min_ = 0.0, el_max_ = 0.0;
  bool seen_ = false;
};

}  // namespace despin::forecast
