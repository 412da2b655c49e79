#include "forecast/roll_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "forecast/response_builder.hpp"

namespace despin::forecast {
namespace {


}  // namespace

RollModel::RollModel(double roll_step_rad, Vec3 laser_position_N_m, SliceMaker make_slice)
    : step_(roll_step_rad), laser_N_(std::move(laser_position_N_m)), make_(std::move(make_slice)) {
  if (!(step_ > 0.0) || step_ > units::kPi) throw std::invalid_argument("RollModel: roll step must be in (0, pi]");
  if (!make_) throw std::invalid_argument("RollModel: needs a slice maker");
  n_ = std::max(1, static_cast<int>(std::lround(2.0 * units::kPi / step_)));
  step_ = 2.0 * units::kPi / n_;
}

RollModel RollModel::uniform(ResponseGrid grid, Vec3 laser_position_N_m) {
  RollModel m(units::kPi, std::move(laser_position_N_m), [g = std::move(grid)](int, double) { return g; });
  m.uniform_ = true;
  return m;
}

int RollModel::wrap(int k) const {
  int w = ((k % n_) + n_) % n_;  // [0, n)
  if (w > n_ / 2) w -= n_;        // (−n/2, n/2]
  return w;
}

const ResponseGrid& RollModel::slice(int k) {
  const int w = uniform_ ? 0 : wrap(k);
  auto it = slices_.find(w);
  if (it == slices_.end()) it = slices_.emplace(w, make_(w, w * step_)).first;
  return it->second;
}

PulseResponse RollModel::at(const Quat& q_BN) {
  const Vec3 view_B = q_BN.conjugate() * laser_N_;
  const double el = std::asin(std::clamp(view_B.normalized().z(), -1.0, 1.0));
  elevation_max_ = std::max(elevation_max_, std::abs(el));
  if (uniform_) return slice(0).at(view_B);
  const double roll = roll_about_line_of_sight(q_BN, laser_N_);
  if (!seen_) {
    roll_min_ = roll_max_ = roll;
    seen_ = true;
  }
  roll_min_ = std::min(roll_min_, roll);
  roll_max_ = std::max(roll_max_, roll);
  const double x = roll / step_;
  const double nearest = std::round(x);
  if (std::abs(x - nearest) < 1e-6) return slice(static_cast<int>(nearest)).at(view_B);  // on a slice
  const int k0 = static_cast<int>(std::floor(x));
  const double f = x - k0;
  const PulseResponse a = slice(k0).at(view_B);
  return blend(a, slice(k0 + 1).at(view_B), f);
}

}  // namespace despin::forecast
