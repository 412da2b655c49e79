// Impulse coupling models: paper Eq. 2 fit and tabulated c_m(Φ).
#include "physics/coupling.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace despin::physics {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("physics/coupling: " + what);
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

void validate_params(const PaperFitParams& p) {
  if (!std::isfinite(p.threshold_J_cm2) || p.threshold_J_cm2 < 0.0)
    fail("PaperFitParams.threshold_J_cm2 = " + num(p.threshold_J_cm2) +
         " J/cm^2, must be finite and >= 0");
  if (!std::isfinite(p.a_J_cm2) || p.a_J_cm2 <= 0.0)
    fail("PaperFitParams.a_J_cm2 = " + num(p.a_J_cm2) + " J/cm^2, must be finite and > 0");
  if (!std::isfinite(p.b) || p.b < 0.0)
    fail("PaperFitParams.b = " + num(p.b) + ", must be finite and >= 0");
  if (!std::isfinite(p.c) || p.c < 0.0 || p.c > 1.0)
    fail("PaperFitParams.c = " + num(p.c) + ", must be in [0, 1]");
  if (!std::isfinite(p.atomic_mass_u) || p.atomic_mass_u <= 0.0)
    fail("PaperFitParams.atomic_mass_u = " + num(p.atomic_mass_u) + " u, must be finite and > 0");
}

void validate_pulse(const PulseSpec& pulse) {
  if (!std::isfinite(pulse.wavelength_m) || pulse.wavelength_m <= 0.0)
    fail("PulseSpec.wavelength_m = " + num(pulse.wavelength_m) + " m, must be finite and > 0");
  if (!std::isfinite(pulse.pulse_length_s) || pulse.pulse_length_s <= 0.0)
    fail("PulseSpec.pulse_length_s = " + num(pulse.pulse_length_s) +
         " s, must be finite and > 0");
}

// A^(7/16) of Eq. 2: a constant of the material, computed once per model.
double mass_term(const PaperFitParams& p) { return std::pow(p.atomic_mass_u, 7.0 / 16.0); }

// Eq. 2 with b = 1 (the value is linear in b); mass = mass_term(p).
double unit_b_cm(const PaperFitParams& p, double mass, double phi_J_cm2, const PulseSpec& pulse) {
  if (!(phi_J_cm2 > p.threshold_J_cm2)) return 0.0;
  const double excess = phi_J_cm2 - p.threshold_J_cm2;
  // Dimensionless group √τ[s] / (λ[m] · Φ[J/cm²]) in units of m·J/(√s·cm²).
  const double x = std::sqrt(pulse.pulse_length_s) / (pulse.wavelength_m * phi_J_cm2);
  return excess / (p.a_J_cm2 + excess) * mass * std::pow(x, p.c);
}

}  // namespace

PaperFitCoupling::PaperFitCoupling(PaperFitParams p) : p_(p) {
  validate_params(p_);
  mass_term_ = mass_term(p_);
}

double PaperFitCoupling::cm_Ns_J(double phi_S_J_cm2, const PulseSpec& pulse) const {
  if (std::isnan(phi_S_J_cm2)) fail("cm_Ns_J: surface fluence is NaN");
  return p_.b * unit_b_cm(p_, mass_term_, phi_S_J_cm2, pulse);
}

double PaperFitCoupling::a_for_peak(double phi_peak_J_cm2, double threshold_J_cm2, double c) {
  if (!std::isfinite(threshold_J_cm2) || threshold_J_cm2 < 0.0)
    fail("a_for_peak: threshold_J_cm2 = " + num(threshold_J_cm2) +
         " J/cm^2, must be finite and >= 0");
  if (!std::isfinite(phi_peak_J_cm2) || phi_peak_J_cm2 <= threshold_J_cm2)
    fail("a_for_peak: peak_fluence_J_cm2 = " + num(phi_peak_J_cm2) +
         " J/cm^2, must be finite and > threshold " + num(threshold_J_cm2) + " J/cm^2");
  if (!std::isfinite(c) || c <= 0.0 || c > 1.0)
    fail("a_for_peak: c = " + num(c) + ", must be in (0, 1] for a peak to exist");
  // d ln c_m / dΦ = 1/x − 1/(a + x) − c/Φ = 0 with x = Φ − Φth  ⇒  a = c x² / (Φ − c x).
  const double x = phi_peak_J_cm2 - threshold_J_cm2;
  const double denom = phi_peak_J_cm2 - c * x;
  if (!(denom > 0.0))
    fail("a_for_peak: no peak at " + num(phi_peak_J_cm2) + " J/cm^2 for threshold " +
         num(threshold_J_cm2) + " J/cm^2 and c = " + num(c) +
         " (needs peak_fluence - c*(peak_fluence - threshold) > 0)");
  return c * x * x / denom;
}

double PaperFitCoupling::b_for_peak_value(const PaperFitParams& p, double phi_peak_J_cm2,
                                          double cm_peak_Ns_J, const PulseSpec& pulse) {
  PaperFitParams q = p;
  q.b = 1.0;
  validate_params(q);
  validate_pulse(pulse);
  if (!std::isfinite(cm_peak_Ns_J) || cm_peak_Ns_J < 0.0)
    fail("b_for_peak_value: cm_peak_Ns_J = " + num(cm_peak_Ns_J) +
         " N s/J, must be finite and >= 0");
  if (!std::isfinite(phi_peak_J_cm2) || phi_peak_J_cm2 <= p.threshold_J_cm2)
    fail("b_for_peak_value: peak_fluence_J_cm2 = " + num(phi_peak_J_cm2) +
         " J/cm^2, must be finite and > threshold " + num(p.threshold_J_cm2) + " J/cm^2");
  return cm_peak_Ns_J / unit_b_cm(q, mass_term(q), phi_peak_J_cm2, pulse);
}

TabulatedCoupling::TabulatedCoupling(double threshold_J_cm2,
                                     std::vector<std::pair<double, double>> table)
    : threshold_J_cm2_(threshold_J_cm2), table_(std::move(table)) {
  if (!std::isfinite(threshold_J_cm2_) || threshold_J_cm2_ < 0.0)
    fail("TabulatedCoupling.threshold_J_cm2 = " + num(threshold_J_cm2_) +
         " J/cm^2, must be finite and >= 0");
  if (table_.size() < 2)
    fail("TabulatedCoupling: table has " + std::to_string(table_.size()) +
         " point(s), needs at least 2");
  for (size_t i = 0; i < table_.size(); ++i) {
    const auto [phi, cm] = table_[i];
    const std::string row = "TabulatedCoupling point " + std::to_string(i) + ": ";
    if (!std::isfinite(phi)) fail(row + "fluence_J_cm2 = " + num(phi) + " is not finite");
    if (!std::isfinite(cm) || cm < 0.0)
      fail(row + "cm_Ns_J = " + num(cm) + " N s/J, must be finite and >= 0");
    if (i == 0 && phi < threshold_J_cm2_)
      fail(row + "fluence_J_cm2 = " + num(phi) + " J/cm^2 lies below the threshold " +
           num(threshold_J_cm2_) + " J/cm^2");
    if (i > 0 && !(phi > table_[i - 1].first))
      fail(row + "fluence_J_cm2 = " + num(phi) + " J/cm^2 is not greater than point " +
           std::to_string(i - 1) + " (" + num(table_[i - 1].first) +
           " J/cm^2); fluence must be strictly increasing");
  }
}

double TabulatedCoupling::cm_Ns_J(double phi_S_J_cm2, const PulseSpec& /*pulse*/) const {
  if (std::isnan(phi_S_J_cm2)) fail("cm_Ns_J: surface fluence is NaN");
  if (!(phi_S_J_cm2 > threshold_J_cm2_)) return 0.0;
  const auto& first = table_.front();
  if (phi_S_J_cm2 < first.first) {
    // Linear from (Φth, 0) to the first point.
    return first.second * (phi_S_J_cm2 - threshold_J_cm2_) / (first.first - threshold_J_cm2_);
  }
  if (phi_S_J_cm2 >= table_.back().first) return table_.back().second;
  // Binary search for the segment [i-1, i] containing Φ.
  size_t lo = 0, hi = table_.size() - 1;
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    if (table_[mid].first <= phi_S_J_cm2) lo = mid; else hi = mid;
  }
  const auto& p0 = table_[lo];
  const auto& p1 = table_[hi];
  const double t = (phi_S_J_cm2 - p0.first) / (p1.first - p0.first);
  return p0.second + t * (p1.second - p0.second);
}

}  // namespace despin::physics
