// Impulse coupling coefficient models c_m(Φ_S) [N·s/J] (paper Eq. 2, docs/physics.md).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace despin::physics {

// Laser quantities the coupling depends on.
struct PulseSpec {
  double wavelength_m = 1064e-9;
  double pulse_length_s = 8e-9;
};

class CouplingModel {
 public:
  virtual ~CouplingModel() = default;
  // c_m for surface fluence Φ_S [J/cm²]; 0 at and below the threshold.
  virtual double cm_Ns_J(double phi_S_J_cm2, const PulseSpec& pulse) const = 0;
  virtual double threshold_J_cm2() const = 0;
};

// Paper Eq. 2:
// c_m = (Φ−Φth)/(a + Φ−Φth) · b · A^(7/16) · (√τ / (λ Φ) · [m·J/(√s·cm²)])^c   for Φ > Φth.
struct PaperFitParams {
  double threshold_J_cm2 = 1.54;  // Φ_th
  double a_J_cm2 = 3.70;
  double b = 0.0;                 // scale, chosen so the peak equals the measured value
  double c = 0.56;
  double atomic_mass_u = 26.9815; // A
};

class PaperFitCoupling final : public CouplingModel {
 public:
  explicit PaperFitCoupling(PaperFitParams p);  // validates
  double cm_Ns_J(double phi_S_J_cm2, const PulseSpec& pulse) const override;
  double threshold_J_cm2() const override { return p_.threshold_J_cm2; }
  const PaperFitParams& params() const { return p_; }
  // a that puts the peak at phi_peak for the given Φ_th and c (docs/physics.md).
  static double a_for_peak(double phi_peak_J_cm2, double threshold_J_cm2, double c);
  // b that makes c_m(phi_peak) == cm_peak for the other parameters.
  static double b_for_peak_value(const PaperFitParams& p, double phi_peak_J_cm2,
                                 double cm_peak_Ns_J, const PulseSpec& pulse);

 private:
  PaperFitParams p_;
  double mass_term_ = 0.0;  // A^(7/16), hoisted out of the per-ray evaluation
};

// Tabulated c_m(Φ): strictly increasing Φ [J/cm²], c_m [N·s/J] ≥ 0, linear interpolation;
// 0 at and below the threshold; below the first point, linear from (Φ_th, 0); above the last
// point the last value is held. The table does not depend on λ or τ: it is measured for one.
class TabulatedCoupling final : public CouplingModel {
 public:
  TabulatedCoupling(double threshold_J_cm2, std::vector<std::pair<double, double>> table);
  double cm_Ns_J(double phi_S_J_cm2, const PulseSpec& pulse) const override;
  double threshold_J_cm2() const override { return threshold_J_cm2_; }

 private:
  double threshold_J_cm2_;
  std::vector<std::pair<double, double>> table_;
};

}  // namespace despin::physics
