// despin-plant's journal entries (see plant_journal.hpp).
#include "plant_journal.hpp"

#include <stdexcept>
#include <vector>

#include "kit/state_journal.hpp"

namespace despin::services {

namespace {
constexpr size_t kNumbers = 21;  // 4 vectors, 5 energies, hits, 3 means / peaks
}  // namespace

std::string to_journal_line(const PlantJournalEntry& e) {
  std::string s = "P " + std::to_string(e.seq) + (e.traced ? " 1" : " 0");
  if (!e.traced) return s;
  const trace::PulseOutput& o = *e.traced;
  for (const Vec3* v : {&o.delta_p_N_Ns, &o.delta_p_B_Ns, &o.delta_L_N_kgm2_s, &o.delta_L_B_kgm2_s})
    for (int i = 0; i < 3; ++i) s += " " + hex((*v)[i]);
  for (double d : {o.energy_fired_J, o.energy_clipped_J, o.energy_on_target_J, o.energy_restricted_J,
                   o.energy_missed_J, static_cast<double>(o.hits), o.peak_fluence_J_cm2, o.mean_cm_Ns_J,
                   o.mean_fluence_J_cm2})
    s += " " + hex(d);
  return s;
}

PlantJournalEntry from_journal_line(const std::string& line, size_t n) {
  const std::vector<std::string> w = words(line);
  const auto bad = [&](const std::string& what) {
    return std::runtime_error("journal line " + std::to_string(n) + ": " + what + " (not a despin-plant entry)");
  };
  if (w.size() < 3 || w[0] != "P" || (w[2] != "0" && w[2] != "1")) throw bad("expected 'P <seq> <0|1> ...'");
  PlantJournalEntry e;
  e.seq = std::stoull(w[1]);
  if (w[2] == "0") return e;
  if (w.size() != 3 + kNumbers) throw bad(std::to_string(w.size() - 3) + " numbers, expected " + std::to_string(kNumbers));
  std::vector<double> x;
  for (size_t i = 3; i < w.size(); ++i) x.push_back(parse_hex(w[i]));
  trace::PulseOutput o;
  size_t i = 0;
  for (Vec3* v : {&o.delta_p_N_Ns, &o.delta_p_B_Ns, &o.delta_L_N_kgm2_s, &o.delta_L_B_kgm2_s}) {
    *v = Vec3(x[i], x[i + 1], x[i + 2]);
    i += 3;
  }
  for (double* d : {&o.energy_fired_J, &o.energy_clipped_J, &o.energy_on_target_J, &o.energy_restricted_J,
                    &o.energy_missed_J})
    *d = x[i++];
  o.hits = static_cast<int>(x[i++]);
  o.peak_fluence_J_cm2 = x[i++];
  o.mean_cm_Ns_J = x[i++];
  o.mean_fluence_J_cm2 = x[i++];
  e.traced = o;
  return e;
}

}  // namespace despin::services
