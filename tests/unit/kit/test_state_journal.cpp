// The services' journal of applied steps (services/kit/state_journal.hpp, docs/faults.md) and
// the plant's and the twin's entries: what a restarted service replays must be exactly what
// the dead one wrote, a cut last line dropped, another run's journal emptied.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "kit/state_journal.hpp"
#include "plant_journal.hpp"
#include "twin_journal.hpp"

namespace despin::services {
namespace {

std::string temp_path(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string(name) + std::to_string(getpid()))).string();
}

TEST(StateJournal, KeepsWholeEntriesOfItsRunAndDropsACutTail) {
  const std::string path = temp_path("journal-");
  std::filesystem::remove(path);
  {
    StateJournal j(path, "despin-plant DMSP abc");
    EXPECT_TRUE(j.entries().empty());
    j.append({"P 0 0"});
    j.append({"P 1 0", "P 2 0"});
  }
  { std::ofstream(path, std::ios::app) << "P 3 1 0x1p"; }  // a kill during the write
  {
    StateJournal j(path, "despin-plant DMSP abc");
    EXPECT_FALSE(j.other_run());
    EXPECT_EQ(j.entries(), (std::vector<std::string>{"P 0 0", "P 1 0", "P 2 0"}));
    j.append({"P 3 0"});  // goes after the last whole entry
  }
  EXPECT_EQ(StateJournal(path, "despin-plant DMSP abc").entries().back(), "P 3 0");
  StateJournal other(path, "despin-plant DMSP other-hash");
  EXPECT_TRUE(other.other_run());
  EXPECT_TRUE(other.entries().empty());
  std::filesystem::remove(path);
}

TEST(StateJournal, PlantAndTwinEntriesRoundTripBitForBit) {
  trace::PulseOutput o;
  o.delta_p_N_Ns = Vec3(1e-9, -std::nextafter(0.3, 1.0), 7.0 / 3.0);
  o.delta_L_N_kgm2_s = Vec3(M_PI * 1e-7, -1e-300, 0.1);
  o.energy_fired_J = 0.1 + 0.2;
  o.hits = 1234;
  o.mean_fluence_J_cm2 = 13.1;
  const PlantJournalEntry back = from_journal_line(to_journal_line({42, o}), 2);
  ASSERT_TRUE(back.traced);
  EXPECT_EQ(back.seq, 42u);
  EXPECT_EQ(back.traced->delta_p_N_Ns, o.delta_p_N_Ns);
  EXPECT_EQ(back.traced->delta_L_N_kgm2_s, o.delta_L_N_kgm2_s);
  EXPECT_EQ(back.traced->energy_fired_J, o.energy_fired_J);
  EXPECT_EQ(back.traced->hits, 1234);
  EXPECT_EQ(back.traced->mean_fluence_J_cm2, 13.1);
  EXPECT_FALSE(from_journal_line(to_journal_line({7, std::nullopt}), 2).traced);
  EXPECT_THROW(from_journal_line("P 7 1 0x1p+0", 9), std::runtime_error);

  mission::RotationMeasurement m;
  m.seq = 9;
  m.t_s = 0.02 * 3;
  m.source = "csv:my light curve.csv";  // spaces kept
  m.has_omega = m.has_period = true;
  m.omega_BN_B_rad_s = Vec3(0.1, -0.2, 0.99208189060730301);
  m.omega_cov_rad2_s2 = Mat3::Identity() * 1e-12;
  m.spin_period_s = 6.3321;
  const mission::RotationMeasurement r = measurement_from_line(measurement_line(m), 3);
  EXPECT_EQ(r.seq, 9u);
  EXPECT_EQ(r.t_s, m.t_s);
  EXPECT_EQ(r.source, m.source);
  EXPECT_TRUE(r.has_omega && r.has_period && !r.has_attitude);
  EXPECT_EQ(r.omega_BN_B_rad_s, m.omega_BN_B_rad_s);
  EXPECT_EQ(r.omega_cov_rad2_s2, m.omega_cov_rad2_s2);
  EXPECT_EQ(r.spin_period_s, m.spin_period_s);
  const AppliedPulse p = applied_from_line(applied_line({5, 'h', Vec3(1, 2, 3), 0.5}), 4);
  EXPECT_EQ(p.seq, 5u);
  EXPECT_EQ(p.kind, 'h');
  EXPECT_EQ(p.delta_L_N_kgm2_s, Vec3(1, 2, 3));
}

}  // namespace
}  // namespace despin::services
