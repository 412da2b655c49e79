// Beam caustic, profiles, aperture clipping and the skew-ray bundle (see beam.hpp); the
// waist-plane sampling of the rays is in beam_sampling.cpp.
#include "physics/beam.hpp"

#include "physics/beam_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace despin::physics {
namespace {

using units::kPi;

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

[[noreturn]] void refuse(const std::string& field, double value, const std::string& unit,
                         const std::string& range) {
  throw std::invalid_argument("physics/beam: BeamConfig." + field + " = " + num(value) +
                              (unit.empty() ? "" : " " + unit) + ", allowed " + range);
}

void require_range(const std::string& field, double v, const std::string& unit, double lo,
                   double hi, bool lo_open, const std::string& range) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  if (!ok) refuse(field, v, unit, range);
}

// Raw (unnormalised) tabulated profile: bilinear inside the grid, zero outside.
double table_raw(const TabulatedProfile& t, double xi, double eta) {
  const double h = t.half_extent;
  if (!(std::abs(xi) <= h && std::abs(eta) <= h)) return 0.0;
  const double gx = (xi + h) / (2.0 * h) * (t.nx - 1);
  const double gy = (eta + h) / (2.0 * h) * (t.ny - 1);
  const int ix = std::min(static_cast<int>(gx), t.nx - 2);
  const int iy = std::min(static_cast<int>(gy), t.ny - 2);
  const double fx = gx - ix, fy = gy - iy;
  const auto v = [&](int x, int y) { return t.values[static_cast<size_t>(y) * t.nx + x]; };
  return (1 - fy) * ((1 - fx) * v(ix, iy) + fx * v(ix + 1, iy)) +
         fy * ((1 - fx) * v(ix, iy + 1) + fx * v(ix + 1, iy + 1));
}

// ∫∫ of the bilinear interpolant: the trapezoidal rule on the grid is exact for it.
double table_integral(const TabulatedProfile& t) {
  const double dx = 2.0 * t.half_extent / (t.nx - 1);
  const double dy = 2.0 * t.half_extent / (t.ny - 1);
  double s = 0.0;
  for (int iy = 0; iy < t.ny; ++iy) {
    const double wy = (iy == 0 || iy == t.ny - 1) ? 0.5 : 1.0;
    for (int ix = 0; ix < t.nx; ++ix) {
      const double wx = (ix == 0 || ix == t.nx - 1) ? 0.5 : 1.0;
      s += wx * wy * t.values[static_cast<size_t>(iy) * t.nx + ix];
    }
  }
  return s * dx * dy;
}

// Radius (units of w) of the disc the ray bundle samples.
double rho_max(const BeamConfig& cfg) {
  switch (cfg.profile) {
    case ProfileKind::kGaussian: return 2.5;
    case ProfileKind::kTopHat: return 1.0;
    case ProfileKind::kSuperGaussian:
      // exp(−2 ρ^n) = 1e-7  ⇔  ρ = (ln(1e7) / 2)^(1/n).
      return std::pow(0.5 * std::log(1e7), 1.0 / cfg.super_gaussian_order);
    case ProfileKind::kTabulated: return cfg.table.half_extent * std::sqrt(2.0);
  }
  return 0.0;
}

// Composite Simpson rule on [a, b] with an even number of intervals.
template <class F>
double simpson(F&& f, double a, double b, int intervals) {
  const double h = (b - a) / intervals;
  double s = f(a) + f(b);
  for (int i = 1; i < intervals; ++i) s += f(a + i * h) * ((i % 2) ? 4.0 : 2.0);
  return s * h / 3.0;
}

}  // namespace

void validate(const BeamConfig& cfg) {
  require_range("wavelength_m", cfg.wavelength_m, "m", 1e-7, 1e-4, false, "[1e-7, 1e-4] m");
  require_range("pulse_energy_J", cfg.pulse_energy_J, "J", 0.0, 1e6, true, "(0, 1e6] J");
  require_range("pulse_length_s", cfg.pulse_length_s, "s", 0.0, 1.0, true, "(0, 1] s");
  require_range("m2", cfg.m2, "", 1.0, 1e3, false, "[1, 1000] (beam quality factor M^2)");
  require_range("waist_radius_m", cfg.waist_radius_m, "m", 0.0, 10.0, true, "(0, 10] m");
  require_range("focus_distance_m", cfg.focus_distance_m, "m", 0.0, 1e8, true, "(0, 1e8] m");
  require_range("aperture_radius_m", cfg.aperture_radius_m, "m", 0.0, 100.0, true,
                "(0, 100] m");
  if (cfg.rays_per_pulse < 100 || cfg.rays_per_pulse > 10000000)
    refuse("rays_per_pulse", cfg.rays_per_pulse, "rays", "[100, 10000000]");
  if (cfg.profile == ProfileKind::kSuperGaussian)
    require_range("super_gaussian_order", cfg.super_gaussian_order, "", 2.0, 1e3, false,
                  "[2, 1000]");
  if (cfg.profile == ProfileKind::kTabulated) {
    const TabulatedProfile& t = cfg.table;
    if (t.nx < 2 || t.nx > 4096) refuse("table.nx", t.nx, "points", "[2, 4096]");
    if (t.ny < 2 || t.ny > 4096) refuse("table.ny", t.ny, "points", "[2, 4096]");
    require_range("table.half_extent", t.half_extent, "(units of w)", 0.0, 100.0, true,
                  "(0, 100]");
    const size_t want = static_cast<size_t>(t.nx) * static_cast<size_t>(t.ny);
    if (t.values.size() != want)
      throw std::invalid_argument("physics/beam: BeamConfig.table.values has " +
                                  std::to_string(t.values.size()) + " values, needs nx*ny = " +
                                  std::to_string(want));
    double sum = 0.0;
    for (size_t i = 0; i < t.values.size(); ++i) {
      const double v = t.values[i];
      if (!std::isfinite(v) || v < 0.0)
        refuse("table.values[" + std::to_string(i) + "]", v, "(relative fluence)",
               "finite and >= 0");
      sum += v;
    }
    if (!(sum > 0.0))
      throw std::invalid_argument("physics/beam: BeamConfig.table.values are all zero");
  }
}

// ---------------------------------------------------------------------------------------
// BeamCaustic

BeamCaustic::BeamCaustic(const BeamConfig& cfg) : cfg_(cfg) {
  validate(cfg_);
  z_R_m_ = kPi * cfg_.waist_radius_m * cfg_.waist_radius_m / (cfg_.m2 * cfg_.wavelength_m);
  switch (cfg_.profile) {
    case ProfileKind::kGaussian: shape_norm_ = 2.0 / kPi; break;  // ∫ e^{−2ρ²} = π/2
    case ProfileKind::kTopHat: shape_norm_ = 1.0 / kPi; break;
    case ProfileKind::kSuperGaussian: {
      // ∫ exp(−2ρ^n) 2πρ dρ = 2π Γ(2/n) / (n · 2^(2/n)).
      const double n = cfg_.super_gaussian_order;
      shape_norm_ = n * std::pow(2.0, 2.0 / n) / (2.0 * kPi * std::tgamma(2.0 / n));
      break;
    }
    case ProfileKind::kTabulated: shape_norm_ = 1.0 / table_integral(cfg_.table); break;
  }
}

double BeamCaustic::radius_at_m(double z_m) const {
  const double s = (z_m - cfg_.focus_distance_m) / z_R_m_;
  return cfg_.waist_radius_m * std::sqrt(1.0 + s * s);
}

double BeamCaustic::divergence_half_angle_rad() const {
  return cfg_.m2 * cfg_.wavelength_m / (kPi * cfg_.waist_radius_m);
}

double BeamCaustic::shape(double xi, double eta) const {
  const double rho2 = xi * xi + eta * eta;
  switch (cfg_.profile) {
    case ProfileKind::kGaussian: return shape_norm_ * std::exp(-2.0 * rho2);
    case ProfileKind::kTopHat: return rho2 <= 1.0 ? shape_norm_ : 0.0;
    case ProfileKind::kSuperGaussian:
      return shape_norm_ * std::exp(-2.0 * std::pow(rho2, 0.5 * cfg_.super_gaussian_order));
    case ProfileKind::kTabulated: return shape_norm_ * table_raw(cfg_.table, xi, eta);
  }
  return 0.0;
}

double BeamCaustic::fluence_J_m2(double x_m, double y_m, double z_m) const {
  const double w = radius_at_m(z_m);
  return cfg_.pulse_energy_J / (w * w) * shape(x_m / w, y_m / w);
}

double BeamCaustic::clipped_fraction() const {
  const double R = cfg_.aperture_radius_m / radius_at_m(0.0);  // aperture radius in units of w
  switch (cfg_.profile) {
    case ProfileKind::kGaussian: return std::exp(-2.0 * R * R);
    case ProfileKind::kTopHat: return R >= 1.0 ? 0.0 : 1.0 - R * R;
    case ProfileKind::kSuperGaussian: {
      // Outside energy = ∫_R^∞ f(ρ) 2πρ dρ; the integrand is < 1e-17 beyond 2ρ^n = 40.
      const double n = cfg_.super_gaussian_order;
      const double rho_end = std::pow(20.0, 1.0 / n);
      if (R >= rho_end) return 0.0;
      const auto g = [&](double r) { return shape_norm_ * std::exp(-2.0 * std::pow(r, n)) * 2.0 * kPi * r; };
      return std::clamp(simpson(g, R, rho_end, 20000), 0.0, 1.0);
    }
    case ProfileKind::kTabulated: {
      // Inside energy by polar midpoint quadrature over the part of the disc that meets
      // the table; the profile is zero beyond the table's corners.
      const double r_end = std::min(R, cfg_.table.half_extent * std::sqrt(2.0));
      const int nr = 600, nt = 720;
      const double dr = r_end / nr, dt = 2.0 * kPi / nt;
      double inside = 0.0;
      for (int i = 0; i < nr; ++i) {
        const double r = (i + 0.5) * dr;
        double ring = 0.0;
        for (int j = 0; j < nt; ++j) {
          const double t = (j + 0.5) * dt;
          ring += shape(r * std::cos(t), r * std::sin(t));
        }
        inside += ring * r;
      }
      return std::clamp(1.0 - inside * dr * dt, 0.0, 1.0);
    }
  }
  return 0.0;
}

// ---------------------------------------------------------------------------------------
// RayBundle

RayBundle::RayBundle(const BeamConfig& cfg) : caustic_(cfg) {
  const int n = cfg.rays_per_pulse;
  const std::vector<DiscSample> points = disc_samples(caustic_, rho_max(cfg), n, cfg.sampling);

  std::vector<BeamRay> all(static_cast<size_t>(n));
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const DiscSample& p = points[static_cast<size_t>(i)];
    BeamRay& r = all[static_cast<size_t>(i)];
    r.xi0 = p.xi0;
    r.eta0 = p.eta0;
    r.area_norm = p.area_norm;
    r.energy_J = cfg.pulse_energy_J * caustic_.shape(r.xi0, r.eta0) * p.area_norm;
    sum += r.energy_J;
  }
  if (!(sum > 0.0))
    throw std::invalid_argument(
        "physics/beam: the profile is zero on every ray of the bundle (check the table)");

  // Renormalise so the unclipped bundle carries exactly the pulse energy, then clip at the
  // aperture plane z = 0 where |p(0)| = ρ0 · w(0).
  const double scale = cfg.pulse_energy_J / sum;
  const double w_ap = caustic_.radius_at_m(0.0);
  const double R2 = cfg.aperture_radius_m * cfg.aperture_radius_m;
  rays_.reserve(all.size());
  for (BeamRay& r : all) {
    r.energy_J *= scale;
    if (r.energy_J <= 0.0) continue;  // carries nothing (outside a top-hat or table)
    const double rho2 = r.xi0 * r.xi0 + r.eta0 * r.eta0;
    if (rho2 * w_ap * w_ap > R2) {
      energy_clipped_J_ += r.energy_J;
    } else {
      rays_.push_back(r);
    }
  }
  energy_fired_J_ = cfg.pulse_energy_J;
}

Eigen::Vector2d RayBundle::position_at_m(const BeamRay& ray, double z_m) const {
  const BeamConfig& c = caustic_.config();
  const double s = (z_m - c.focus_distance_m) / caustic_.rayleigh_range_m();
  const double w0 = c.waist_radius_m;
  // p(z) = p0 + s · R90 p0, R90 (x, y) = (−y, x).
  return {w0 * (ray.xi0 - s * ray.eta0), w0 * (ray.eta0 + s * ray.xi0)};
}

void RayBundle::origin_and_direction(const BeamRay& ray, Vec3& origin_m, Vec3& dir) const {
  const Eigen::Vector2d p0 = position_at_m(ray, 0.0);
  origin_m = Vec3(p0.x(), p0.y(), 0.0);
  // dp/dz = (w0 / z_R) · R90 ξ0.
  const double k = caustic_.config().waist_radius_m / caustic_.rayleigh_range_m();
  dir = Vec3(-k * ray.eta0, k * ray.xi0, 1.0).normalized();
}

double RayBundle::fluence_at_J_m2(const BeamRay& ray, double z_m) const {
  const double w = caustic_.radius_at_m(z_m);
  return ray.energy_J / (ray.area_norm * w * w);
}

// ---------------------------------------------------------------------------------------

Mat3 beam_frame_N(const Vec3& aim_dir_N) {
  const double n = aim_dir_N.norm();
  if (!std::isfinite(n) || !(n > 0.0))
    throw std::invalid_argument("physics/beam: beam_frame_N: aim direction must be finite and "
                                "non-zero, got norm " + num(n));
  const Vec3 aim = aim_dir_N / n;
  Vec3 e1 = aim.cross(Vec3::UnitZ());
  if (e1.norm() < 1e-12) e1 = aim.cross(Vec3::UnitX());
  e1.normalize();
  const Vec3 e2 = aim.cross(e1);  // e1 × e2 = aim: right-handed
  Mat3 m;
  m.col(0) = e1;
  m.col(1) = e2;
  m.col(2) = aim;
  return m;
}

}  // namespace despin::physics
