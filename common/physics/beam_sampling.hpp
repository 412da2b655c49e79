// Where the ray bundle's rays cross the normalised waist plane (beam.hpp, RaySampling).
//
// Both samplings are sunflower (golden-angle) lattices: point i of n sits at angle
// i · π(3 − √5) and radius ρ_i, and represents the normalised area element dA_i (units of w²).
//   equal area:   ρ_i = ρ_max √((i + ½)/n), dA_i = π ρ_max² / n.
//   equal energy: ρ_i = C⁻¹((i + ½)/n · C(ρ_max)), C(ρ) = ∫₀^ρ ḡ(r) 2πr dr the radial energy
//                 distribution of the profile (ḡ its azimuthal mean; for the Gaussian
//                 C(ρ) = 1 − e^{−2ρ²}, inverted exactly), dA_i = C(ρ_max) / (n ḡ(ρ_i)).
// A ray's energy is E · f(ξ_i) · dA_i either way (importance sampling with density ḡ / C), so
// the fluence it reports, E_ray / (dA_i w²), is the profile's own value at ξ_i. With equal
// energy the rays concentrate where the energy — and, above the ablation threshold, the
// impulse — is, instead of the faint wings (for the Gaussian on ρ ≤ 2.5, 64 % of the equal-area
// rays lie beyond ρ = 1.5 and carry 1.1 % of the energy).
#pragma once

#include <vector>

#include "physics/beam.hpp"

namespace despin::physics {

struct DiscSample {
  double xi0 = 0.0, eta0 = 0.0;  // normalised waist coordinates (units of w0)
  double area_norm = 0.0;        // dA_i (units of w²); 0 = the point carries nothing
};

// n ≥ 1 points on ρ ≤ rho_max for the caustic's profile. Throws std::invalid_argument when
// the profile has no energy on the disc.
std::vector<DiscSample> disc_samples(const BeamCaustic& caustic, double rho_max, int n,
                                     RaySampling sampling);

const char* to_string(RaySampling s);

}  // namespace despin::physics
