#include "physics/beam_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace despin::physics {
namespace {

using units::kPi;

double golden_angle() { return kPi * (3.0 - std::sqrt(5.0)); }

// Azimuthal mean of the normalised profile at radius rho (exact for axisymmetric profiles).
double radial_mean(const BeamCaustic& c, double rho) {
  if (c.config().profile != ProfileKind::kTabulated) return c.shape(rho, 0.0);
  constexpr int kAngles = 64;
  double s = 0.0;
  for (int j = 0; j < kAngles; ++j) {
    const double t = (j + 0.5) * 2.0 * kPi / kAngles;
    s += c.shape(rho * std::cos(t), rho * std::sin(t));
  }
  return s / kAngles;
}

// Radial energy distribution on a fine grid (trapezoid in ρ of ḡ · 2πρ), inverted by linear
// interpolation: used for every profile but the Gaussian, whose inverse is closed-form.
class RadialCdf {
 public:
  RadialCdf(const BeamCaustic& c, double rho_max) : h_(rho_max / kNodes) {
    g_.resize(kNodes + 1);
    cdf_.assign(kNodes + 1, 0.0);
    for (int j = 0; j <= kNodes; ++j) g_[j] = radial_mean(c, j * h_);
    for (int j = 1; j <= kNodes; ++j) {
      const double r0 = (j - 1) * h_, r1 = j * h_;
      cdf_[j] = cdf_[j - 1] + 0.5 * h_ * 2.0 * kPi * (g_[j - 1] * r0 + g_[j] * r1);
    }
  }
  double total() const { return cdf_.back(); }
  double inverse(double c) const {
    const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), c);
    const int j = std::clamp(static_cast<int>(it - cdf_.begin()), 1, kNodes);
    const double span = cdf_[j] - cdf_[j - 1];
    const double f = span > 0.0 ? (c - cdf_[j - 1]) / span : 0.5;
    return (j - 1 + f) * h_;
  }
  double mean_at(double rho) const {
    const double x = std::clamp(rho / h_, 0.0, static_cast<double>(kNodes));
    const int j = std::min(static_cast<int>(x), kNodes - 1);
    const double f = x - j;
    return (1.0 - f) * g_[j] + f * g_[j + 1];
  }

 private:
  static constexpr int kNodes = 4096;
  double h_;
  std::vector<double> g_, cdf_;
};

}  // namespace

const char* to_string(RaySampling s) {
  return s == RaySampling::kEqualEnergy ? "equal_energy" : "equal_area";
}

std::vector<DiscSample> disc_samples(const BeamCaustic& caustic, double rho_max, int n,
                                     RaySampling sampling) {
  if (n < 1 || !(rho_max > 0.0)) {
    throw std::invalid_argument("physics/beam_sampling: need n >= 1 points and rho_max > 0, got " +
                                std::to_string(n) + ", " + std::to_string(rho_max));
  }
  std::vector<DiscSample> out(static_cast<size_t>(n));
  const double ga = golden_angle();
  if (sampling == RaySampling::kEqualArea) {
    const double dA = kPi * rho_max * rho_max / n;
    for (int i = 0; i < n; ++i) {
      const double rho = rho_max * std::sqrt((i + 0.5) / n);
      const double theta = i * ga;
      out[static_cast<size_t>(i)] = {rho * std::cos(theta), rho * std::sin(theta), dA};
    }
    return out;
  }

  const bool gaussian = caustic.config().profile == ProfileKind::kGaussian;
  std::optional<RadialCdf> table;
  if (!gaussian) table.emplace(caustic, rho_max);
  // Energy fraction of the unclipped profile on the disc: 1 − e^{−2ρ_max²} for the Gaussian.
  const double total = gaussian ? -std::expm1(-2.0 * rho_max * rho_max) : table->total();
  if (!(total > 0.0)) {
    throw std::invalid_argument("physics/beam_sampling: the profile carries no energy on the "
                                "sampled disc (check the table)");
  }
  for (int i = 0; i < n; ++i) {
    const double c = (i + 0.5) / n * total;
    const double rho = gaussian ? std::sqrt(-0.5 * std::log1p(-c)) : table->inverse(c);
    const double g = gaussian ? caustic.shape(rho, 0.0) : table->mean_at(rho);
    const double theta = i * ga;
    out[static_cast<size_t>(i)] = {rho * std::cos(theta), rho * std::sin(theta),
                                   g > 0.0 ? total / (n * g) : 0.0};
  }
  return out;
}

}  // namespace despin::physics
