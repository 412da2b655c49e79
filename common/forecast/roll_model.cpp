#include "forecast/roll_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "forecast/response_builder.hpp"

namespace despin::forecast {
namespace {

// x on the lattice of integers: the cell below and the fraction to the next (0 on a node).
std::pair<int, double> lattice(double x) {
  const double nearest = std::round(x);
  if (std::abs(x - nearest) < 1e-6) return {static_cast<int>(nearest), 0.0};
  const double k0 = std::floor(x);
  return {static_cast<int>(k0), x - k0};
}

}  // namespace

RollModel::RollModel(double roll_step_rad, double elevation_step_rad, Vec3 laser_position_N_m, CellMaker make_cell,
                     bool interpolate)
    : step_(roll_step_rad), el_step_(elevation_step_rad), laser_N_(std::move(laser_position_N_m)),
      make_(std::move(make_cell)), interpolate_(interpolate) {
  if (!(step_ > 0.0) || step_ > units::kPi) throw std::invalid_argument("RollModel: roll step must be in (0, pi]");
  if (!(el_step_ > 0.0) || el_step_ > 0.5 * units::kPi) {
    throw std::invalid_argument("RollModel: elevation step must be in (0, pi/2]");
  }
  if (!make_) throw std::invalid_argument("RollModel: needs a cell maker");
  n_ = std::max(1, static_cast<int>(std::lround(2.0 * units::kPi / step_)));
  step_ = 2.0 * units::kPi / n_;
}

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

const ResponseGrid& RollModel::cell(int k, int j) {
  const std::pair<int, int> key = uniform_ ? std::pair{0, 0} : std::pair{wrap(k), j};
  auto it = cells_.find(key);
  if (it == cells_.end()) {
    it = cells_.emplace(key, make_(key.first, key.second, key.first * step_, key.second * el_step_)).first;
  }
  return it->second;
}

PulseResponse RollModel::at(const Quat& q_BN) {
  const Vec3 view_B = q_BN.conjugate() * laser_N_;
  const double el = std::asin(std::clamp(view_B.normalized().z(), -1.0, 1.0));
  if (uniform_) {
    el_min_ = std::min(el_min_, el);
    el_max_ = std::max(el_max_, el);
    return cell(0, 0).at(view_B);
  }
  const double roll = roll_about_line_of_sight(q_BN, laser_N_);
  if (!seen_) {
    roll_min_ = roll_max_ = roll;
    el_min_ = el_max_ = el;
    seen_ = true;
  }
  roll_min_ = std::min(roll_min_, roll);
  roll_max_ = std::max(roll_max_, roll);
  el_min_ = std::min(el_min_, el);
  el_max_ = std::max(el_max_, el);
  if (!interpolate_) {
    return cell(static_cast<int>(std::lround(roll / step_)), static_cast<int>(std::lround(el / el_step_))).at(view_B);
  }
  const auto [k0, fr] = lattice(roll / step_);
  const auto [j0, fe] = lattice(el / el_step_);
  // Cells at a zero weight are not needed (and not built).
  auto along_roll = [&](int j) {
    const PulseResponse a = cell(k0, j).at(view_B);
    return fr == 0.0 ? a : blend(a, cell(k0 + 1, j).at(view_B), fr);
  };
  const PulseResponse low = along_roll(j0);
  return fe == 0.0 ? low : blend(low, along_roll(j0 + 1), fe);
}

}  // namespace despin::forecast
