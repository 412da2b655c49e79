#include "mission/cores/plant_core.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace despin::mission {

PlantCore::PlantCore(PlantConfig cfg) : cfg_(std::move(cfg)), body_(cfg_.truth), rng_(cfg_.seed) {
  if (!(cfg_.coupling_scale > 0.0)) throw std::invalid_argument("plant: coupling_scale must be > 0");
  for (const SensorSpec* s : {&cfg_.rate, &cfg_.attitude, &cfg_.spin_period}) {
    if (!(s->rate_hz >= 0.0 && s->rate_hz <= cfg_.truth.rep_rate_hz))
      throw std::invalid_argument("plant: sensor rate_hz must be in [0, rep_rate_hz]");
    if (s->rate_hz > 0.0 && !(s->sigma > 0.0))
      throw std::invalid_argument("plant: sensor sigma must be > 0 when the sensor is on");
  }
}

// Sampling period index of pulse `seq`: floor(seq · rate / f); a sample when it changes.
bool PlantCore::due(const SensorSpec& s, uint64_t seq) const {
  if (!(s.rate_hz > 0.0)) return false;
  if (seq == 0) return true;
  const double r = s.rate_hz / cfg_.truth.rep_rate_hz;
  return std::floor(static_cast<double>(seq) * r + 1e-9) !=
         std::floor(static_cast<double>(seq - 1) * r + 1e-9);
}

void PlantCore::queue(RotationMeasurement m, double latency_s) {
  m.seq = next_id_++;
  m.source = "plant";
  const Queued q{m.t_s + latency_s, std::move(m)};
  const auto pos = std::upper_bound(queue_.begin(), queue_.end(), q.deliver_s,
                                    [](double t, const Queued& e) { return t < e.deliver_s; });
  queue_.insert(pos, q);
  ++counters_.sampled;
}

void PlantCore::sample() {
  const TwinState s = body_.state();
  if (due(cfg_.rate, s.seq)) {
    const SensorSpec& c = cfg_.rate;
    RotationMeasurement m;
    m.t_s = s.t_s;
    m.has_omega = true;
    Vec3 noise(gauss_(rng_), gauss_(rng_), gauss_(rng_));
    if (c.outlier_probability > 0.0 && uniform_(rng_) < c.outlier_probability) {
      noise = noise.normalized() * c.outlier_sigma_multiple * std::sqrt(3.0);
      ++counters_.outliers_injected;
    }
    m.omega_BN_B_rad_s = s.omega_BN_B_rad_s + c.bias + c.sigma * noise;
    m.omega_cov_rad2_s2 = Mat3::Identity() * (c.sigma * c.sigma);
    queue(std::move(m), c.latency_s);
  }
  if (due(cfg_.attitude, s.seq)) {
    const SensorSpec& c = cfg_.attitude;
    RotationMeasurement m;
    m.t_s = s.t_s;
    m.has_attitude = true;
    const Vec3 e = c.sigma * Vec3(gauss_(rng_), gauss_(rng_), gauss_(rng_));
    const double a = e.norm();
    const Quat dq = a > 0.0 ? Quat(Eigen::AngleAxisd(a, e / a)) : Quat::Identity();
    m.q_BN = (s.q_BN * dq).normalized();  // error as a rotation vector in B
    m.attitude_cov_rad2 = Mat3::Identity() * (c.sigma * c.sigma);
    queue(std::move(m), c.latency_s);
  }
  if (due(cfg_.spin_period, s.seq)) {
    const SensorSpec& c = cfg_.spin_period;
    RotationMeasurement m;
    m.t_s = s.t_s;
    m.has_period = true;
    m.spin_period_s = 2.0 * M_PI / s.omega_BN_B_rad_s.norm() + c.sigma * gauss_(rng_);
    m.period_sigma_s = c.sigma;
    queue(std::move(m), c.latency_s);
  }
}

std::vector<RotationMeasurement> PlantCore::deliver(double t_s) {
  std::vector<RotationMeasurement> out;
  while (!queue_.empty() && queue_.front().deliver_s <= t_s + 1e-9) {
    out.push_back(std::move(queue_.front().m));
    queue_.pop_front();
  }
  counters_.delivered += out.size();
  return out;
}

void PlantCore::step(const Vec3& traced_delta_L_N_kgm2_s) {
  body_.step(cfg_.coupling_scale * traced_delta_L_N_kgm2_s);
}

}  // namespace despin::mission
