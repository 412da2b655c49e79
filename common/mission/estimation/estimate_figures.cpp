#include "mission/estimation/estimate_figures.hpp"

#include <algorithm>
#include <cmath>

namespace despin::mission {

EstimateFigures estimate_figures(const Estimate& est) {
  EstimateFigures e;
  e.coupling_scale = est.coupling_scale;
  e.coupling_scale_sigma = std::sqrt(std::max(0.0, est.P(6, 6)));
  e.omega_sigma_rad_s = std::sqrt(std::max(0.0, est.P.block<3, 3>(3, 3).trace() / 3.0));
  return e;
}

}  // namespace despin::mission
