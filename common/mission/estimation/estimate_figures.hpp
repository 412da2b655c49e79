// The estimator's figures that leave it: k̂ and the 1-σ of k̂ and of ω, as TwinState carries them
// and a resync row records them.
#pragma once

#include "mission/estimation/twin_estimator.hpp"

namespace despin::mission {

struct EstimateFigures {
  double coupling_scale = 1.0;
  double coupling_scale_sigma = 0.0;  // √P_kk
  double omega_sigma_rad_s = 0.0;     // √(trace P_ωω / 3)
};
EstimateFigures estimate_figures(const Estimate& est);

}  // namespace despin::mission
