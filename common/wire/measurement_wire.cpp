#include "wire/measurement_wire.hpp"

namespace despin::services {

despin::RotationMeasurement to_wire(const mission::RotationMeasurement& m, const std::string& target_id) {
  despin::RotationMeasurement w;
  w.seq(m.seq);
  w.t_s(m.t_s);
  w.target_id(target_id);
  w.source(m.source);
  w.has_omega(m.has_omega);
  w.has_attitude(m.has_attitude);
  w.has_period(m.has_period);
  for (int i = 0; i < 3; ++i) w.omega_BN_B_rad_s()[i] = m.omega_BN_B_rad_s[i];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      w.omega_cov_rad2_s2()[3 * r + c] = m.omega_cov_rad2_s2(r, c);
      w.attitude_cov_rad2()[3 * r + c] = m.attitude_cov_rad2(r, c);
    }
  w.q_BN_wxyz()[0] = m.q_BN.w();
  w.q_BN_wxyz()[1] = m.q_BN.x();
  w.q_BN_wxyz()[2] = m.q_BN.y();
  w.q_BN_wxyz()[3] = m.q_BN.z();
  w.spin_period_s(m.spin_period_s);
  w.period_sigma_s(m.period_sigma_s);
  return w;
}

mission::RotationMeasurement from_wire(const despin::RotationMeasurement& w) {
  mission::RotationMeasurement m;
  m.seq = w.seq();
  m.t_s = w.t_s();
  m.source = w.source();
  m.has_omega = w.has_omega();
  m.has_attitude = w.has_attitude();
  m.has_period = w.has_period();
  for (int i = 0; i < 3; ++i) m.omega_BN_B_rad_s[i] = w.omega_BN_B_rad_s()[i];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      m.omega_cov_rad2_s2(r, c) = w.omega_cov_rad2_s2()[3 * r + c];
      m.attitude_cov_rad2(r, c) = w.attitude_cov_rad2()[3 * r + c];
    }
  m.q_BN = Quat(w.q_BN_wxyz()[0], w.q_BN_wxyz()[1], w.q_BN_wxyz()[2], w.q_BN_wxyz()[3]);
  m.spin_period_s = w.spin_period_s();
  m.period_sigma_s = w.period_sigma_s();
  return m;
}

}  // namespace despin::services

namespace despin::services {

despin::RotationMeasurement delivery_marker(uint64_t seq, double t_s, const std::string& target_id) {
  mission::RotationMeasurement m;  // measures nothing
  m.seq = seq;
  m.t_s = t_s;
  m.source = kDeliveryMarkerSource;
  return to_wire(m, target_id);
}

bool is_delivery_marker(const despin::RotationMeasurement& w) {
  return w.source() == kDeliveryMarkerSource && !w.has_omega() && !w.has_attitude() && !w.has_period();
}

}  // namespace despin::services
