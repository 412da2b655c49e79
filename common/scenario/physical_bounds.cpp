// Physical sanity bounds (see physical_bounds.hpp).
#include "scenario/physical_bounds.hpp"

#include <cmath>
#include <limits>

#include "physics/units.hpp"
#include "scenario/scenario_validate.hpp"

namespace despin::scenario {
namespace {

bool all_finite(const Vector3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

std::string at_rate(double f_hz) { return "at laser.rep_rate_hz = " + format_number(f_hz) + " Hz"; }

void check_rate(const Scenario& s, double f, Problems& p) {
  const Target& t = s.target();
  const double w = initial_rate_rad_s(t);
  if (!std::isfinite(w) || w == 0.0) return;
  const double rays = s.laser().rays_per_pulse();
  const double period_min_s = limits::kMinPulsesPerSpinPeriod / f;
  const double period_max_s = limits::kMaxRaysPerRevolution / (rays * f);
  const std::string why = "at least " + format_number(limits::kMinPulsesPerSpinPeriod) +
                          " pulses and at most " + format_number(limits::kMaxRaysPerRevolution) +
                          " rays per spin period " + at_rate(f) + ", laser.rays_per_pulse = " +
                          format_number(rays);
  if (t.has_spin()) {
    p.check_range("target.spin.period_s", t.spin().period_s(), closed(period_min_s, period_max_s),
                  why);
    return;
  }
  const Interval rate = closed(2.0 * units::kPi / period_max_s, 2.0 * units::kPi / period_min_s);
  if (!rate.contains(w))
    p.add("target.omega_BN_B_rad_s: |omega| = " + format_number(w) +
          " rad/s: allowed 0 (at rest) or " + rate.describe() + " rad/s (" + why + ")");
}

// The pointing RMS as JitterCore::pointing_rms_rad computes it: sqrt(½(σ1² + σ2²) +
// (σ_servicer² + σ_target²) / d²), d the laser distance.
void check_pointing_rms(const Scenario& s, Problems& p) {
  const Vector3& pos = s.geometry().laser_position_n_m();
  const double d = scaled_norm({pos.x(), pos.y(), pos.z()});
  const double s1 = s.jitter().angle_1().sigma_urad() / 1e6, s2 = s.jitter().angle_2().sigma_urad() / 1e6;
  const double sp = s.servicer_position().sigma_m(), st = s.target_position().sigma_m();
  if (!(d > 0.0) || !std::isfinite(d)) return;  // reported by the distance check
  const double rms = std::sqrt(0.5 * (s1 * s1 + s2 * s2) + (sp * sp + st * st) / (d * d));
  if (std::isfinite(rms) && rms >= limits::kMaxPointingRms_rad)
    p.add("jitter: pointing RMS " + format_number(rms) + " rad (jitter.angle_1/2.sigma_urad and "
          "servicer/target_position.sigma_m at the laser distance " + format_number(d) +
          " m): allowed [0, 0.1) rad (the optimiser's range)");
}

}  // namespace

double scaled_norm(std::initializer_list<double> components) {
  double m = 0.0;
  for (double c : components) {
    if (std::isnan(c)) return NAN;
    m = std::max(m, std::abs(c));
  }
  if (m == 0.0 || std::isinf(m)) return m;
  double sum = 0.0;
  for (double c : components) sum += (c / m) * (c / m);
  return m * std::sqrt(sum);
}

double initial_rate_rad_s(const Target& t) {
  if (t.has_spin()) {
    const double T = t.spin().period_s();
    return T > 0.0 && std::isfinite(T) ? 2.0 * units::kPi / T : NAN;
  }
  if (t.has_omega_bn_b_rad_s()) {
    const Vector3& w = t.omega_bn_b_rad_s();
    return scaled_norm({w.x(), w.y(), w.z()});
  }
  return 0.0;
}

void check_physical_bounds(const Scenario& s, Problems& p) {
  const Vector3& pos = s.geometry().laser_position_n_m();
  if (all_finite(pos)) {
    const double d = scaled_norm({pos.x(), pos.y(), pos.z()});
    if (d > 0.0 && !limits::kLaserDistance_m.contains(d))
      p.add("geometry.laser_position_N_m: distance " + format_number(d) +
            " m: allowed range " + limits::kLaserDistance_m.describe() +
            " m (laser to target centre of mass)");
  }
  check_pointing_rms(s, p);
  const double f = s.laser().rep_rate_hz();
  if (!limits::kRepRate_hz.contains(f)) return;  // reported by the laser checks
  const Jitter& j = s.jitter();
  if (j.has_time_step_s())
    p.check_range("jitter.time_step_s", j.time_step_s(),
                  Interval{1.0 / (limits::kMaxJitterStepsPerPulse * f),
                           std::numeric_limits<double>::infinity(), false, true},
                  "at most " + format_number(limits::kMaxJitterStepsPerPulse) +
                      " jitter steps per pulse interval " + at_rate(f));
  const int rays = s.laser().rays_per_pulse();
  if (limits::kRaysPerPulse.contains(rays)) check_rate(s, f, p);
}

}  // namespace despin::scenario
