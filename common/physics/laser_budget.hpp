// The paper's §3 laser budget (Eqs. 3 and 4).
#pragma once

namespace despin::physics {

struct LaserBudgetInput {
  double pulse_energy_J = 0.42;
  double threshold_fluence_J_cm2 = 1.54;
  double incidence_deg = 60.0;
  double target_fluence_J_cm2 = 6.5;
  double wavelength_m = 1064e-9;
  double m2 = 1.0;              // for divergence_mrad
  double m2_aperture = 2.0;     // for aperture_beam_radius_mm (paper: M² = 2)
  double distance_m = 80.0;
};

struct LaserBudget {
  double spot_radius_threshold_normal_mm;     // Eq. 3, i = 0
  double spot_radius_threshold_incidence_mm;  // Eq. 3, i = incidence
  double waist_for_fluence_mm;                // Eq. 3 with Φ = target fluence, i = 0
  double divergence_mrad;                     // Eq. 4 with M², w0 = waist_for_fluence
  double aperture_beam_radius_mm;             // w(z=0) for a focus at distance with M²_aperture
  double rayleigh_range_m;                    // z_R for w0 = waist_for_fluence, M²
  double peak_fluence_J_cm2;                  // 2E/(π w0²) at the waist
};

LaserBudget compute_laser_budget(const LaserBudgetInput& in);  // throws on bad input

}  // namespace despin::physics
