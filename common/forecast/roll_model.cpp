#include "forecast/roll_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "forecast/response_builder.hpp"

namespace despin::forecast {
namespace {

// x on the lattice of integers: the cell below and the fraction to the next (0 on a node).
std::pair<int, double> lattice_point(double x) {
  const double nearest = std::round(x);
  if (std::abs(x - nearest) < 1e-6) return {static_cast<int>(nearest), 0.0};
  const double k0 = std::floor(x);
  return {static_cast<int>(k0), x - k0};
}

}  // namespace

RollModel::RollModel(double roll_unit_rad, double elevation_unit_rad, Vec3 laser_position_N_m, CellMaker make_cell,
                     std::vector<Lattice> lattices)
    : step_(roll_unit_rad), el_step_(elevation_unit_rad), laser_N_(std::move(laser_position_N_m)),
      make_(std::move(make_cell)), lattices_(std::move(lattices)) {
  if (!(step_ > 0.0) || step_ > units::kPi) throw std::invalid_argument("RollModel: roll step must be in (0, pi]");
  if (!(el_step_ > 0.0) || el_step_ > 0.5 * units::kPi) {
    throw std::invalid_argument("RollModel: elevation step must be in (0, pi/2]");
  }
  if (!make_) throw std::invalid_argument("RollModel: needs a cell maker");
  if (lattices_.empty()) throw std::invalid_argument("RollModel: needs at least one lookup lattice");
  for (const Lattice& l : lattices_) {
    if (l.azimuth_nodes < 0) throw std::invalid_argument("RollModel: a lattice's azimuth nodes must be >= 0");
  }
  n_ = std::max(1, static_cast<int>(std::lround(2.0 * units::kPi / step_)));
  step_ = 2.0 * units::kPi / n_;
  for (const Lattice& l : lattices_) {
    if (l.roll_units < 1 || l.elevation_units < 1 || n_ % l.roll_units != 0) {
      throw std::invalid_argument("RollModel: a lookup lattice's roll units (" + std::to_string(l.roll_units) +
                                  ") must divide the " + std::to_string(n_) +
                                  " roll cells of a turn, its elevation units (" +
                                  std::to_string(l.elevation_units) + ") must be >= 1");
    }
  }
  for (const Lattice& l : lattices_) {
    if (!(l.keep_above_fraction > 0.0 && l.keep_above_fraction <= 1.0)) {
      throw std::invalid_argument("RollModel: a lookup lattice's keep_above_fraction (" +
                                  std::to_string(l.keep_above_fraction) + ") must be in (0, 1]");
    }
  }
  for (size_t i = 1; i < lattices_.size(); ++i) {
    if (!(lattices_[i].min_sweep_rad >= lattices_[i - 1].min_sweep_rad)) {
      throw std::invalid_argument("RollModel: lookup lattices must be in ascending min_sweep_rad");
    }
  }
  lookups_.assign(lattices_.size(), 0);
}

size_t RollModel::for_sweep(double sweep_rad) const {
  size_t best = 0;
  for (size_t i = 0; i < lattices_.size(); ++i) {
    if (lattices_[i].min_sweep_rad <= sweep_rad) best = i;
  }
  return best;
}

size_t RollModel::for_sweep(double sweep_rad, size_t in_use) const {
  const size_t fresh = for_sweep(sweep_rad);
  if (in_use >= lattices_.size() || fresh >= in_use) return fresh;
  const Lattice& l = lattices_[in_use];
  return sweep_rad >= l.keep_above_fraction * l.min_sweep_rad ? in_use : fresh;
}

RollModel::RollModel(double roll_step_rad, double elevation_step_rad, Vec3 laser_position_N_m, CellMaker make_cell,
                     bool interpolate)
    : RollModel(roll_step_rad, elevation_step_rad, std::move(laser_position_N_m), std::move(make_cell),
                std::vector<Lattice>{{1, 1, interpolate, 0.0}}) {}

RollModel RollModel::uniform(ResponseGrid grid, Vec3 laser_position_N_m) {
  RollModel m(units::kPi, 0.5 * units::kPi, std::move(laser_position_N_m),
              [g = std::move(grid)](int, int, double, double) { return g; });
  m.uniform_ = true;
  return m;
}

int RollModel::wrap(int k) const {
  int w = ((k % n_) + n_) % n_;  // [0, n)
  if (w > n_ / 2) w -= n_;        // (−n/2, n/2]
  return w;
}

const ResponseGrid& RollModel::cell(int k, int j) { return cell(k, j, 0); }

const ResponseGrid& RollModel::cell(int k, int j, int nodes) {
  const std::tuple<int, int, int> key = uniform_ ? std::tuple{0, 0, 0} : std::tuple{wrap(k), j, nodes};
  auto it = cells_.find(key);
  if (it == cells_.end()) {
    const int kk = std::get<0>(key), jj = std::get<1>(key), nn = std::get<2>(key);
    if (nn > 0 && !make_sized_) {
      throw std::logic_error("RollModel: a lattice of " + std::to_string(nn) + " azimuth nodes needs a sized cell maker");
    }
    it = cells_.emplace(key, nn > 0 ? make_sized_(kk, jj, nn, cell_roll_rad(kk), cell_elevation_rad(jj))
                                    : make_(kk, jj, cell_roll_rad(kk), cell_elevation_rad(jj)))
             .first;
  }
  return it->second;
}

void RollModel::set_sized_cell_maker(SizedCellMaker make) { make_sized_ = std::move(make); }

void RollModel::set_spin_frame(const SpinFrame& frame) {
  if (!cells_.empty() || !tie_cells_.empty()) {
    throw std::logic_error("RollModel: the spin frame must be set before a cell is built");
  }
  frame_ = frame;
}

void RollModel::set_tie_sectors(const TieSectors& tie, TieCellMaker make_tie_cell) {
  if (!cells_.empty() || !tie_cells_.empty()) {
    throw std::logic_error("RollModel: tie sectors must be set before a cell is built");
  }
  if (tie.sectors != 0) {
    if (tie.sectors < 4 || tie.sectors > 1024 || tie.sectors % 4 != 0) {
      throw std::invalid_argument("RollModel: tie sectors = " + std::to_string(tie.sectors) +
                                  ": must be 0 (off) or a multiple of 4 in [4, 1024]");
    }
    if (!(tie.read_radius_rad > 0.0) || !(tie.pose_radius_rad > 0.0) || tie.pose_radius_rad > tie.read_radius_rad) {
      throw std::invalid_argument("RollModel: tie sectors need 0 < pose radius <= read radius");
    }
    if (!make_tie_cell) throw std::invalid_argument("RollModel: tie sectors need a cell maker");
    if (tie.ring_ratio != 0.0 && (!(tie.ring_ratio > 1.0) || !(tie.outer_radius_rad > tie.read_radius_rad))) {
      throw std::invalid_argument("RollModel: tie rings need a ratio > 1 and an outer radius beyond the read radius");
    }
  }
  tie_ = tie;
  make_tie_ = std::move(make_tie_cell);
}

bool RollModel::near_tie(const ViewAngles& a) const {
  return tie_.sectors > 0 && !uniform_ && std::hypot(a.roll_rad, a.elevation_rad) <= tie_.read_radius_rad;
}

bool RollModel::in_rings(const ViewAngles& a) const {
  return tie_.sectors > 0 && !uniform_ && tie_.ring_ratio > 1.0 &&
         std::hypot(a.roll_rad, a.elevation_rad) < tie_.outer_radius_rad;
}

int RollModel::tie_ring(const ViewAngles& a) const {
  const double r = std::hypot(a.roll_rad, a.elevation_rad);
  if (!(tie_.ring_ratio > 1.0) || r <= tie_.read_radius_rad) return 0;
  return 1 + static_cast<int>(std::floor(std::log(r / tie_.read_radius_rad) / std::log(tie_.ring_ratio)));
}

int RollModel::tie_sector(const ViewAngles& a) const {
  const double width = 2.0 * units::kPi / tie_.sectors;
  double theta = std::atan2(a.elevation_rad, a.roll_rad);  // (−π, π]
  if (theta < 0.0) theta += 2.0 * units::kPi;
  return std::min(tie_.sectors - 1, static_cast<int>(std::floor(theta / width)));
}

std::pair<double, double> RollModel::tie_pose_rad(int m, int ring) const {
  const double theta = (m + 0.5) * 2.0 * units::kPi / tie_.sectors;
  const double r = ring == 0 ? tie_.pose_radius_rad : tie_.read_radius_rad * std::pow(tie_.ring_ratio, ring - 0.5);
  return {r * std::cos(theta), r * std::sin(theta)};
}

PulseResponse RollModel::at_tie(const ViewAngles& a, size_t which) {
  note(a);
  ++lookups_.at(which);
  ++tie_lookups_;
  const int ring = tie_ring(a);
  if (ring == 0 || !tie_.interpolate_rings) return tie_cell(tie_sector(a), ring).at(a.view_S);
  // Nodes: sector m's middle direction (m + ½) · width, ring i's pose radius R g^(i − ½).
  const double width = 2.0 * units::kPi / tie_.sectors;
  double theta = std::atan2(a.elevation_rad, a.roll_rad);
  if (theta < 0.0) theta += 2.0 * units::kPi;
  const double u = theta / width - 0.5;
  const int m0 = static_cast<int>(std::floor(u));
  const double fu = u - m0;
  const auto sector = [&](int m) { return ((m % tie_.sectors) + tie_.sectors) % tie_.sectors; };
  const double r = std::hypot(a.roll_rad, a.elevation_rad);
  const int last = tie_ring({a.view_S, std::nextafter(tie_.outer_radius_rad, 0.0), 0.0});
  const double v = std::clamp(std::log(r / tie_.read_radius_rad) / std::log(tie_.ring_ratio) + 0.5, 1.0,
                              static_cast<double>(last));
  const int i0 = std::min(static_cast<int>(std::floor(v)), last);
  const double fv = v - i0;
  auto along_sector = [&](int i) {
    const PulseResponse lo = tie_cell(sector(m0), i).at(a.view_S);
    return fu == 0.0 ? lo : blend(lo, tie_cell(sector(m0 + 1), i).at(a.view_S), fu);
  };
  const PulseResponse in = along_sector(i0);
  return fv == 0.0 ? in : blend(in, along_sector(i0 + 1), fv);
}

const ResponseGrid& RollModel::tie_cell(int m, int ring) {
  const std::pair<int, int> key{m, ring};
  auto it = tie_cells_.find(key);
  if (it == tie_cells_.end()) {
    const auto [roll, el] = tie_pose_rad(m, ring);
    it = tie_cells_.emplace(key, make_tie_(m, ring, tie_.sectors, roll, el)).first;
  }
  return it->second;
}

ViewAngles RollModel::angles(const Quat& q_BN) const {
  ViewAngles a;
  const Quat q_SN = frame_.attitude_SN(q_BN);
  a.view_S = q_SN.conjugate() * laser_N_;
  a.elevation_rad = std::asin(std::clamp(a.view_S.normalized().z(), -1.0, 1.0));
  a.roll_rad = uniform_ ? 0.0 : roll_about_line_of_sight(q_SN, laser_N_);
  return a;
}

void RollModel::note(const ViewAngles& a) {
  const double roll = a.roll_rad, el = a.elevation_rad;
  if (!seen_) {
    roll_min_ = roll_max_ = roll;
    el_min_ = el_max_ = el;
    seen_ = true;
  }
  roll_min_ = std::min(roll_min_, roll);
  roll_max_ = std::max(roll_max_, roll);
  el_min_ = std::min(el_min_, el);
  el_max_ = std::max(el_max_, el);
}

std::pair<int, int> RollModel::nearest_cell(double roll_rad, double elevation_rad, size_t which) const {
  const Lattice& l = lattices_.at(which);
  // Node i of the lattice is centred at (i · units + ½) units; floor(· + ½) so that a point
  // halfway (e.g. the aligned attitude on the unit lattice) takes the node above.
  const auto node = [](double x_units, int units) {
    return static_cast<int>(std::floor((x_units - 0.5) / units + 0.5)) * units;
  };
  return {node(roll_rad / step_, l.roll_units), node(elevation_rad / el_step_, l.elevation_units)};
}

PulseResponse RollModel::at_cell(const ViewAngles& a, int k, int j, size_t which) {
  note(a);
  ++lookups_.at(which);
  return cell(k, j, lattices_.at(which).azimuth_nodes).at(a.view_S);
}

PulseResponse RollModel::at(const ViewAngles& a, size_t which) {
  const Lattice& l = lattices_.at(which);
  ++lookups_[which];
  note(a);
  const double roll = a.roll_rad, el = a.elevation_rad;
  if (uniform_) return cell(0, 0).at(a.view_S);
  if (!l.interpolate) {
    const auto [k, j] = nearest_cell(roll, el, which);
    return cell(k, j, l.azimuth_nodes).at(a.view_S);
  }
  // Node i of the lattice is centred at (i · units + ½) units.
  const double x = (roll / step_ - 0.5) / l.roll_units, y = (el / el_step_ - 0.5) / l.elevation_units;
  const auto [k0, fr] = lattice_point(x);
  const auto [j0, fe] = lattice_point(y);
  // Cells at a zero weight are not needed (and not built).
  auto along_roll = [&](int j) {
    const PulseResponse lo = cell(k0 * l.roll_units, j * l.elevation_units, l.azimuth_nodes).at(a.view_S);
    return fr == 0.0 ? lo
                     : blend(lo, cell((k0 + 1) * l.roll_units, j * l.elevation_units, l.azimuth_nodes).at(a.view_S), fr);
  };
  const PulseResponse low = along_roll(j0);
  return fe == 0.0 ? low : blend(low, along_roll(j0 + 1), fe);
}

}  // namespace despin::forecast
