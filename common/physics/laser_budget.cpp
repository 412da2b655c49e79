// The paper's §3 laser budget: spot radii (Eq. 3), divergence (Eq. 4), aperture beam size.
#include "physics/laser_budget.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "physics/units.hpp"

namespace despin::physics {
namespace {

using units::kPi;

void require(bool ok, const std::string& field, double v, const std::string& unit,
             const std::string& range) {
  if (ok) return;
  std::ostringstream s;
  s.precision(10);
  s << "physics/laser_budget: LaserBudgetInput." << field << " = " << v << " " << unit
    << ", allowed " << range;
  throw std::invalid_argument(s.str());
}

bool pos(double v) { return std::isfinite(v) && v > 0.0; }

// Eq. 3: radius whose disc π w² carries E cos i at average fluence Φ (Φ in J/cm²) [m].
double spot_radius_m(double energy_J, double incidence_rad, double phi_J_cm2) {
  return std::sqrt(energy_J * std::cos(incidence_rad) / (kPi * units::J_cm2_to_J_m2(phi_J_cm2)));
}

}  // namespace

LaserBudget compute_laser_budget(const LaserBudgetInput& in) {
  require(pos(in.pulse_energy_J), "pulse_energy_J", in.pulse_energy_J, "J", "> 0");
  require(pos(in.threshold_fluence_J_cm2), "threshold_fluence_J_cm2", in.threshold_fluence_J_cm2,
          "J/cm^2", "> 0");
  require(std::isfinite(in.incidence_deg) && in.incidence_deg >= 0.0 && in.incidence_deg < 90.0,
          "incidence_deg", in.incidence_deg, "deg", "[0, 90)");
  require(pos(in.target_fluence_J_cm2), "target_fluence_J_cm2", in.target_fluence_J_cm2,
          "J/cm^2", "> 0");
  require(pos(in.wavelength_m), "wavelength_m", in.wavelength_m, "m", "> 0");
  require(std::isfinite(in.m2) && in.m2 >= 1.0, "m2", in.m2, "", ">= 1");
  require(std::isfinite(in.m2_aperture) && in.m2_aperture >= 1.0, "m2_aperture", in.m2_aperture,
          "", ">= 1");
  require(pos(in.distance_m), "distance_m", in.distance_m, "m", "> 0");

  LaserBudget b{};
  const double E = in.pulse_energy_J;
  b.spot_radius_threshold_normal_mm = 1e3 * spot_radius_m(E, 0.0, in.threshold_fluence_J_cm2);
  b.spot_radius_threshold_incidence_mm =
      1e3 * spot_radius_m(E, units::deg_to_rad(in.incidence_deg), in.threshold_fluence_J_cm2);
  const double w0 = spot_radius_m(E, 0.0, in.target_fluence_J_cm2);
  b.waist_for_fluence_mm = 1e3 * w0;
  b.divergence_mrad = 1e3 * in.m2 * in.wavelength_m / (kPi * w0);  // Eq. 4
  b.rayleigh_range_m = kPi * w0 * w0 / (in.m2 * in.wavelength_m);
  // Beam radius at the aperture when focusing to w0 at the target distance.
  const double zr_ap = kPi * w0 * w0 / (in.m2_aperture * in.wavelength_m);
  const double s = in.distance_m / zr_ap;
  b.aperture_beam_radius_mm = 1e3 * w0 * std::sqrt(1.0 + s * s);
  b.peak_fluence_J_cm2 = units::J_m2_to_J_cm2(2.0 * E / (kPi * w0 * w0));
  return b;
}

}  // namespace despin::physics
