#include "forecast/response_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace despin::forecast {
namespace {

void require(bool ok, const std::string& field, double value, const std::string& range) {
  if (!ok) {
    throw std::invalid_argument("ResponseGridSpec." + field + " = " + std::to_string(value) +
                                ", allowed " + range);
  }
}

}  // namespace

PulseResponse blend(const PulseResponse& a, const PulseResponse& b, double f) {
  PulseResponse r;
  r.delta_L_B_kgm2_s = (1.0 - f) * a.delta_L_B_kgm2_s + f * b.delta_L_B_kgm2_s;
  r.delta_p_B_Ns = (1.0 - f) * a.delta_p_B_Ns + f * b.delta_p_B_Ns;
  r.energy_on_target_J = (1.0 - f) * a.energy_on_target_J + f * b.energy_on_target_J;
  r.energy_restricted_J = (1.0 - f) * a.energy_restricted_J + f * b.energy_restricted_J;
  r.fired = (1.0 - f) * a.fired + f * b.fired;
  return r;
}

void validate(const ResponseGridSpec& s) {
  const double half_pi = 0.5 * units::kPi;
  require(s.azimuth_nodes >= 4 && s.azimuth_nodes <= 100000, "azimuth_nodes", s.azimuth_nodes,
          "[4, 100000]");
  require(s.elevation_nodes >= 1 && s.elevation_nodes <= 100000, "elevation_nodes",
          s.elevation_nodes, "[1, 100000]");
  require(std::isfinite(s.elevation_min_rad) && std::abs(s.elevation_min_rad) <= half_pi,
          "elevation_min_rad", s.elevation_min_rad, "[-pi/2, pi/2]");
  require(std::isfinite(s.elevation_max_rad) && std::abs(s.elevation_max_rad) <= half_pi &&
              s.elevation_max_rad >= s.elevation_min_rad,
          "elevation_max_rad", s.elevation_max_rad, "[elevation_min_rad, pi/2]");
  require(s.elevation_nodes == 1 || s.elevation_max_rad > s.elevation_min_rad, "elevation_max_rad",
          s.elevation_max_rad, "> elevation_min_rad when elevation_nodes > 1");
}

ResponseGrid::ResponseGrid(ResponseGridSpec spec) : spec_(spec) {
  validate(spec_);
  nodes_.resize(static_cast<size_t>(spec_.azimuth_nodes) * static_cast<size_t>(spec_.elevation_nodes));
}

double ResponseGrid::elevation(int i_el) const {
  if (spec_.elevation_nodes == 1) return spec_.elevation_min_rad;
  return spec_.elevation_min_rad +
         (spec_.elevation_max_rad - spec_.elevation_min_rad) * i_el / (spec_.elevation_nodes - 1);
}

Vec3 ResponseGrid::view_B(int i_az, int i_el) const {
  const double az = 2.0 * units::kPi * i_az / spec_.azimuth_nodes;
  const double el = elevation(i_el);
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

PulseResponse& ResponseGrid::node(int i_az, int i_el) {
  return nodes_.at(static_cast<size_t>(i_el) * spec_.azimuth_nodes + i_az);
}

const PulseResponse& ResponseGrid::node(int i_az, int i_el) const {
  return nodes_.at(static_cast<size_t>(i_el) * spec_.azimuth_nodes + i_az);
}

PulseResponse ResponseGrid::at(const Vec3& v) const {
  const double n = v.norm();
  if (!(n > 0.0) || !std::isfinite(n)) {
    throw std::invalid_argument("ResponseGrid::at: view direction must be finite and non-zero");
  }
  const Vec3 u = v / n;
  const int n_az = spec_.azimuth_nodes, n_el = spec_.elevation_nodes;
  double az = std::atan2(u.y(), u.x());
  if (az < 0.0) az += 2.0 * units::kPi;
  const double x = az / (2.0 * units::kPi) * n_az;
  const int i0 = std::min(static_cast<int>(x), n_az - 1);
  const int i1 = (i0 + 1) % n_az;
  const double fa = std::clamp(x - i0, 0.0, 1.0);
  if (n_el == 1) return blend(node(i0, 0), node(i1, 0), fa);
  const double el = std::asin(std::clamp(u.z(), -1.0, 1.0));
  const double y = std::clamp((el - spec_.elevation_min_rad) /
                                  (spec_.elevation_max_rad - spec_.elevation_min_rad) * (n_el - 1),
                              0.0, static_cast<double>(n_el - 1));
  const int j0 = std::min(static_cast<int>(y), n_el - 2);
  const double fe = y - j0;
  return blend(blend(node(i0, j0), node(i1, j0), fa), blend(node(i0, j0 + 1), node(i1, j0 + 1), fa),
               fe);
}

}  // namespace despin::forecast
