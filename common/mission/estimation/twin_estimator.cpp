#include "mission/estimation/twin_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace despin::mission {
namespace {

Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// exp: rotation vector -> unit quaternion; log: the inverse (shortest rotation).
Quat quat_exp(const Vec3& v) {
  const double a = v.norm();
  if (a < 1e-12) return Quat(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z()).normalized();
  return Quat(Eigen::AngleAxisd(a, v / a));
}

Vec3 quat_log(Quat q) {
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Vec3 u = q.vec();
  const double s = u.norm();
  if (s < 1e-12) return 2.0 * u;
  return 2.0 * std::atan2(s, q.w()) * u / s;
}

// Regularised lower incomplete gamma P(a, x): series below a + 1, continued fraction above.
double gamma_p(double a, double x) {
  if (x <= 0.0) return 0.0;
  const double front = std::exp(-x + a * std::log(x) - std::lgamma(a));
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 1000 && std::abs(term) > 1e-17 * sum; ++n) {
      term *= x / (a + n);
      sum += term;
    }
    return sum * front;
  }
  // Lentz's method for the continued fraction of Q(a, x).
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-16) break;
  }
  return 1.0 - front * h;
}

}  // namespace

double chi_square_quantile(double p, int dof) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("chi_square_quantile: p must be in (0, 1)");
  if (dof < 1) throw std::invalid_argument("chi_square_quantile: dof must be >= 1");
  const double a = 0.5 * dof;
  double lo = 0.0, hi = 2.0 * dof + 10.0;
  while (gamma_p(a, 0.5 * hi) < p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (gamma_p(a, 0.5 * mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TwinEstimator::TwinEstimator(EstimatorConfig cfg)
    : cfg_(std::move(cfg)),
      body_(physics::RigidBodyConfig{cfg_.inertia_B_kgm2, cfg_.max_step_angle_rad}) {
  if (!(cfg_.rep_rate_hz > 0.0)) throw std::invalid_argument("twin estimator: rep_rate_hz must be > 0");
  if (!(cfg_.history_s > 0.0)) throw std::invalid_argument("twin estimator: history_s must be > 0");
  if (!(cfg_.sigma_attitude_rad > 0.0 && cfg_.sigma_omega_rad_s > 0.0 && cfg_.sigma_coupling_scale > 0.0))
    throw std::invalid_argument("twin estimator: initial sigmas must be > 0");
  for (int m = 1; m <= 7; ++m) gate_[m] = chi_square_quantile(cfg_.gate_probability, m);
  x_.q = cfg_.initial.q_BN;
  x_.w = cfg_.initial.omega_BN_B;
  x_.k = cfg_.initial_coupling_scale;
  P_.setZero();
  P_.diagonal() << Vec3::Constant(cfg_.sigma_attitude_rad * cfg_.sigma_attitude_rad),
      Vec3::Constant(cfg_.sigma_omega_rad_s * cfg_.sigma_omega_rad_s),
      cfg_.sigma_coupling_scale * cfg_.sigma_coupling_scale;
  hist_.push_back(Slot{0, x_, P_, Vec3::Zero()});
}

Estimate TwinEstimator::estimate() const {
  Estimate e;
  e.seq = hist_.back().seq;
  e.t_s = t_of(e.seq);
  e.q_BN = x_.q;
  e.omega_BN_B_rad_s = x_.w;
  e.coupling_scale = x_.k;
  e.P = P_;
  return e;
}

TwinState TwinEstimator::twin_state() const {
  TwinState s;
  s.seq = hist_.back().seq;
  s.t_s = t_of(s.seq);
  s.q_BN = x_.q;
  s.omega_BN_B_rad_s = x_.w;
  s.L_N_kgm2_s = x_.q * (cfg_.inertia_B_kgm2 * x_.w);
  return s;
}

void TwinEstimator::propagate(X& x, Cov7& P, double dt_s) {
  if (!(dt_s > 0.0)) return;
  body_.reset({x.q, x.w});
  body_.propagate(dt_s);
  const X nominal{body_.state().q_BN, body_.state().omega_BN_B, x.k};
  if (cfg_.policy == ResyncPolicy::kFilter) {
    // Transition of the 6 rotational error states by finite differences of the propagator.
    Eigen::Matrix<double, 6, 6> phi;
    const double h_theta = 1e-6;
    const double h_omega = 1e-7 * std::max(1.0, x.w.norm());
    for (int i = 0; i < 6; ++i) {
      physics::RigidBodyState s{x.q, x.w};
      const double h = i < 3 ? h_theta : h_omega;
      if (i < 3) s.q_BN = x.q * quat_exp(h * Vec3::Unit(i));
      else s.omega_BN_B[i - 3] += h;
      body_.reset(s);
      body_.propagate(dt_s);
      phi.col(i).head<3>() = quat_log(nominal.q.conjugate() * body_.state().q_BN) / h;
      phi.col(i).tail<3>() = (body_.state().omega_BN_B - nominal.w) / h;
    }
    Cov7 F = Cov7::Identity();
    F.topLeftCorner<6, 6>() = phi;
    P = F * P * F.transpose();
    Eigen::Matrix<double, 7, 1> q;
    q << Vec3::Constant(cfg_.q_attitude_rad_sqrt_s * cfg_.q_attitude_rad_sqrt_s),
        Vec3::Constant(cfg_.q_omega_rad_s_sqrt_s * cfg_.q_omega_rad_s_sqrt_s),
        cfg_.q_coupling_scale_sqrt_s * cfg_.q_coupling_scale_sqrt_s;
    P.diagonal() += q * dt_s;
    P = 0.5 * (P + P.transpose()).eval();
  }
  x = nominal;
}

void TwinEstimator::kick(X& x, Cov7& P, const Vec3& dL_N) {
  if (dL_N.isZero(0.0)) return;
  const Vec3 u_B = x.q.normalized().conjugate() * dL_N;  // as RigidBody::apply_delta_L_N
  const Mat3& Iinv = body_.inertia_inv_B();
  if (cfg_.policy == ResyncPolicy::kFilter) {
    Cov7 J = Cov7::Identity();
    J.block<3, 3>(3, 0) = x.k * Iinv * skew(u_B);  // ΔL_B = R(q)ᵀ ΔL_N moves with δθ
    J.block<3, 1>(3, 6) = Iinv * u_B;
    P = J * P * J.transpose();
  }
  // The mean through the twin's own kick (bit-identical to TwinCore when k̂ = 1).
  body_.reset({x.q, x.w});
  body_.apply_delta_L_N(x.k * dL_N);
  x.w = body_.state().omega_BN_B;
}

template <int M>
bool TwinEstimator::ekf_update(const Eigen::Matrix<double, M, 1>& r,
                               const Eigen::Matrix<double, M, 7>& H,
                               const Eigen::Matrix<double, M, M>& R, Stored& st, X& x, Cov7& P,
                               const Cov7* gain_projection) {
  const Eigen::Matrix<double, M, M> S = H * P * H.transpose() + R;
  const Eigen::LDLT<Eigen::Matrix<double, M, M>> ldlt(S);
  if (!st.decided) {
    const double d2 = r.dot(ldlt.solve(r));
    st.accepted = std::isfinite(d2) && d2 <= gate_[M];
    st.decided = true;
  }
  if (!st.accepted) return false;
  Eigen::Matrix<double, 7, M> K = ldlt.solve(H * P).transpose();  // P Hᵀ S⁻¹ (S, P symmetric)
  if (gain_projection != nullptr) K = (*gain_projection * K).eval();
  const Eigen::Matrix<double, 7, 1> dx = K * r;
  x.q = (x.q * quat_exp(dx.template head<3>())).normalized();
  x.w += dx.template segment<3>(3);
  x.k += dx(6);
  const Cov7 A = Cov7::Identity() - K * H;  // Joseph form: right for any gain, stays SPD
  P = A * P * A.transpose() + K * R * K.transpose();
  P = 0.5 * (P + P.transpose()).eval();
  return true;
}

bool TwinEstimator::reset_to(const RotationMeasurement& m, X& x) {
  if (m.has_attitude) x.q = m.q_BN.normalized();
  if (m.has_omega) x.w = m.omega_BN_B_rad_s;
  if (m.has_period && !m.has_omega && x.w.norm() > 0.0) x.w *= (2.0 * M_PI / m.spin_period_s) / x.w.norm();
  return true;
}

bool TwinEstimator::update(const RotationMeasurement& m, Stored& st, X& x, Cov7& P) {
  if (cfg_.policy == ResyncPolicy::kReset) {
    st.decided = st.accepted = true;
    return reset_to(m, x);
  }
  // One measurement may carry several quantities: one joint update, one gate decision.
  const int n = (m.has_attitude ? 3 : 0) + (m.has_omega ? 3 : 0) + (m.has_period ? 1 : 0);
  Eigen::Matrix<double, 7, 1> r = Eigen::Matrix<double, 7, 1>::Zero();
  Eigen::Matrix<double, 7, 7> H = Eigen::Matrix<double, 7, 7>::Zero();
  Eigen::Matrix<double, 7, 7> R = Eigen::Matrix<double, 7, 7>::Zero();
  int row = 0;
  if (m.has_attitude) {
    r.segment<3>(row) = quat_log(x.q.conjugate() * m.q_BN.normalized());
    H.block<3, 3>(row, 0).setIdentity();
    R.block<3, 3>(row, row) = m.attitude_cov_rad2;
    row += 3;
  }
  if (m.has_omega) {
    r.segment<3>(row) = m.omega_BN_B_rad_s - x.w;
    H.block<3, 3>(row, 3).setIdentity();
    R.block<3, 3>(row, row) = m.omega_cov_rad2_s2;
    row += 3;
  }
  if (m.has_period) {
    const double T = m.spin_period_s;
    const double wn = x.w.norm();
    r(row) = 2.0 * M_PI / T - wn;
    if (wn > 0.0) H.block<1, 3>(row, 3) = (x.w / wn).transpose();
    const double s = 2.0 * M_PI * m.period_sigma_s / (T * T);
    R(row, row) = s * s;
    row += 1;
  }
  // A spin period alone observes |ω| only: to first order it would also "see" the transverse
  // rates through the estimate's own small tilt, and drag them around. Its gain is restricted
  // to the spin rate along ω̂ and k (a Schmidt-style consider update; Joseph form keeps P right).
  Cov7 proj = Cov7::Zero();
  const Cov7* pj = nullptr;
  if (n == 1 && m.has_period && x.w.norm() > 0.0) {
    const Vec3 a = x.w.normalized();
    proj.block<3, 3>(3, 3) = a * a.transpose();
    proj(6, 6) = 1.0;
    pj = &proj;
  }
  switch (n) {
    case 1: return ekf_update<1>(r.head<1>(), H.topRows<1>(), R.topLeftCorner<1, 1>(), st, x, P, pj);
    case 3: return ekf_update<3>(r.head<3>(), H.topRows<3>(), R.topLeftCorner<3, 3>(), st, x, P, pj);
    case 4: return ekf_update<4>(r.head<4>(), H.topRows<4>(), R.topLeftCorner<4, 4>(), st, x, P, pj);
    case 6: return ekf_update<6>(r.head<6>(), H.topRows<6>(), R.topLeftCorner<6, 6>(), st, x, P, pj);
    case 7: return ekf_update<7>(r.head<7>(), H.topRows<7>(), R.topLeftCorner<7, 7>(), st, x, P, pj);
    default: return false;
  }
}

void TwinEstimator::apply_measurements_at(uint64_t slot, bool at_start, double t_lo, X& x, Cov7& P) {
  double t = t_lo;
  for (Stored& st : meas_) {
    if (st.slot != slot || st.at_start != at_start) continue;
    if (!at_start) {
      propagate(x, P, st.m.t_s - t);
      t = st.m.t_s;
    }
    const bool first = !st.decided;
    update(st.m, st, x, P);
    if (first) {
      if (st.accepted) ++counters_.accepted;
      else ++counters_.rejected;
    }
  }
  // Without a measurement inside the interval the step is exactly 1 / f_rep, as in TwinCore.
  if (!at_start) propagate(x, P, t == t_lo ? 1.0 / cfg_.rep_rate_hz : t_of(slot + 1) - t);
}

// Interval [t_s, t_s+1): (measurements at t_s were applied by the caller) kick, measurements
// inside the interval in time order, propagation to t_s+1.
void TwinEstimator::run_interval(const Slot& s, X& x, Cov7& P) {
  kick(x, P, s.dL_N);
  apply_measurements_at(s.seq, false, t_of(s.seq), x, P);
}

void TwinEstimator::step(const Vec3& predicted_delta_L_N_kgm2_s) {
  Slot& cur = hist_.back();
  cur.dL_N = predicted_delta_L_N_kgm2_s;
  X x = x_;
  Cov7 P = P_;
  run_interval(cur, x, P);
  hist_.push_back(Slot{cur.seq + 1, x, P, Vec3::Zero()});
  apply_measurements_at(hist_.back().seq, true, t_of(hist_.back().seq), x, P);
  x_ = x;
  P_ = P;
  trim();
}

void TwinEstimator::replay_from(uint64_t seq) {
  ++counters_.replays;
  const size_t first = static_cast<size_t>(seq - hist_.front().seq);
  X x = hist_[first].x;
  Cov7 P = hist_[first].P;
  for (size_t i = first; i < hist_.size(); ++i) {
    if (i > first) {
      hist_[i].x = x;
      hist_[i].P = P;
    }
    apply_measurements_at(hist_[i].seq, true, t_of(hist_[i].seq), x, P);
    if (i + 1 < hist_.size()) run_interval(hist_[i], x, P);
  }
  x_ = x;
  P_ = P;
}

std::vector<MeasurementOutcome> TwinEstimator::add(const std::vector<RotationMeasurement>& ms) {
  std::vector<MeasurementOutcome> out(ms.size(), MeasurementOutcome::kIgnored);
  const uint64_t now = hist_.back().seq;
  const uint64_t oldest = hist_.front().seq;
  uint64_t replay = UINT64_MAX;
  bool apply_now = false;
  std::vector<size_t> orders(ms.size(), SIZE_MAX);
  for (size_t i = 0; i < ms.size(); ++i) {
    const RotationMeasurement& m = ms[i];
    if (cfg_.policy == ResyncPolicy::kNone || !(m.has_omega || m.has_attitude || m.has_period) ||
        !std::isfinite(m.t_s) || (m.has_period && !(m.spin_period_s > 0.0))) {
      ++counters_.ignored;
      continue;
    }
    const double n = m.t_s * cfg_.rep_rate_hz;
    const double j = std::round(n);
    Stored st;
    st.m = m;
    st.order = arrivals_++;
    if (std::abs(n - j) < 1e-6) {
      st.at_start = true;
      st.slot = j < 0.0 ? UINT64_MAX : static_cast<uint64_t>(j);
    } else {
      st.slot = n < 0.0 ? UINT64_MAX : static_cast<uint64_t>(std::floor(n));
    }
    if (st.slot == UINT64_MAX || st.slot < oldest) {
      ++counters_.too_old;
      out[i] = MeasurementOutcome::kTooOld;
      continue;
    }
    if (st.slot > now || (st.slot == now && !st.at_start)) {
      out[i] = MeasurementOutcome::kPending;
    } else if (st.slot == now) {
      apply_now = true;
    } else {
      ++counters_.late;
      replay = std::min(replay, st.slot);
    }
    orders[i] = st.order;
    const auto pos = std::upper_bound(meas_.begin(), meas_.end(), st, [](const Stored& a, const Stored& b) {
      return a.m.t_s < b.m.t_s || (a.m.t_s == b.m.t_s && a.order < b.order);
    });
    meas_.insert(pos, std::move(st));
  }
  if (replay != UINT64_MAX) {
    replay_from(replay);
  } else if (apply_now) {
    // Only measurements at the current instant: re-apply this instant's set in order.
    X x = hist_.back().x;
    Cov7 P = hist_.back().P;
    apply_measurements_at(now, true, t_of(now), x, P);
    x_ = x;
    P_ = P;
  }
  for (size_t i = 0; i < ms.size(); ++i) {
    if (orders[i] == SIZE_MAX || out[i] == MeasurementOutcome::kPending) continue;
    for (const Stored& st : meas_) {
      if (st.order == orders[i]) {
        out[i] = st.accepted ? MeasurementOutcome::kAccepted : MeasurementOutcome::kRejected;
        break;
      }
    }
  }
  return out;
}

void TwinEstimator::trim() {
  const size_t keep = static_cast<size_t>(std::ceil(cfg_.history_s * cfg_.rep_rate_hz)) + 1;
  while (hist_.size() > keep) hist_.pop_front();
  const uint64_t oldest = hist_.front().seq;
  while (!meas_.empty() && meas_.front().slot < oldest) meas_.pop_front();
}

}  // namespace despin::mission
