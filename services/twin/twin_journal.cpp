// despin-twin's journal entries (see twin_journal.hpp).
#include "twin_journal.hpp"

#include <stdexcept>
#include <vector>

#include "kit/state_journal.hpp"

namespace despin::services {

namespace {

constexpr size_t kNumbers = 1 + 3 + 9 + 4 + 9 + 2;  // t_s, ω, cov, q, cov, period, σ

std::runtime_error bad(size_t n, const std::string& what) {
  return std::runtime_error("journal line " + std::to_string(n) + ": " + what + " (not a despin-twin entry)");
}

}  // namespace

std::string measurement_line(const mission::RotationMeasurement& m) {
  std::string s = "M " + std::to_string(m.seq) + " " + (m.has_omega ? "1" : "0") + (m.has_attitude ? "1" : "0") +
                  (m.has_period ? "1" : "0");
  const auto add = [&](double v) { s += " " + hex(v); };
  add(m.t_s);
  for (int i = 0; i < 3; ++i) add(m.omega_BN_B_rad_s[i]);
  for (int i = 0; i < 9; ++i) add(m.omega_cov_rad2_s2(i / 3, i % 3));
  for (double q : {m.q_BN.w(), m.q_BN.x(), m.q_BN.y(), m.q_BN.z()}) add(q);
  for (int i = 0; i < 9; ++i) add(m.attitude_cov_rad2(i / 3, i % 3));
  add(m.spin_period_s);
  add(m.period_sigma_s);
  return s + " " + m.source;  // last: it may hold spaces
}

mission::RotationMeasurement measurement_from_line(const std::string& line, size_t n) {
  const std::vector<std::string> w = words(line);
  if (w.size() < 3 + kNumbers + 1 || w[0] != "M" || w[2].size() != 3) throw bad(n, "expected 'M <seq> <flags> ...'");
  mission::RotationMeasurement m;
  m.seq = std::stoull(w[1]);
  m.has_omega = w[2][0] == '1';
  m.has_attitude = w[2][1] == '1';
  m.has_period = w[2][2] == '1';
  size_t i = 3;
  const auto next = [&] { return parse_hex(w[i++]); };
  m.t_s = next();
  for (int j = 0; j < 3; ++j) m.omega_BN_B_rad_s[j] = next();
  for (int j = 0; j < 9; ++j) m.omega_cov_rad2_s2(j / 3, j % 3) = next();
  const double qw = next(), qx = next(), qy = next(), qz = next();
  m.q_BN = Quat(qw, qx, qy, qz);
  for (int j = 0; j < 9; ++j) m.attitude_cov_rad2(j / 3, j % 3) = next();
  m.spin_period_s = next();
  m.period_sigma_s = next();
  // The source: the rest of the line after the numbers (the words' text, spaces kept).
  size_t pos = 0;
  for (size_t k = 0; k < i; ++k) pos = line.find(w[k], pos) + w[k].size();
  m.source = line.substr(pos + 1);
  return m;
}

std::string applied_line(const AppliedPulse& p) {
  return "R " + std::to_string(p.seq) + " " + p.kind + " " + hex(p.delta_L_N_kgm2_s.x()) + " " +
         hex(p.delta_L_N_kgm2_s.y()) + " " + hex(p.delta_L_N_kgm2_s.z()) + " " + hex(p.energy_fired_J);
}

AppliedPulse applied_from_line(const std::string& line, size_t n) {
  const std::vector<std::string> w = words(line);
  if (w.size() != 7 || w[0] != "R" || w[2].size() != 1 || std::string("fhn").find(w[2][0]) == std::string::npos)
    throw bad(n, "expected 'R <seq> <f|h|n> <dL x y z> <energy>'");
  AppliedPulse p;
  p.seq = std::stoull(w[1]);
  p.kind = w[2][0];
  p.delta_L_N_kgm2_s = Vec3(parse_hex(w[3]), parse_hex(w[4]), parse_hex(w[5]));
  p.energy_fired_J = parse_hex(w[6]);
  return p;
}

}  // namespace despin::services
