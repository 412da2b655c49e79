// The in-process pulse cycle on the reference DMSP scenario: what physics fixes about the
// two merit functions of paper §5.2, and determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "mission/outputs/mission_summary.hpp"
#include "mission/runs/inproc_run.hpp"

using namespace despin;

namespace {

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";

// A quarter revolution with a lighter map and beam keeps the test fast; the claims below
// do not depend on resolution.
std::vector<scenario::Override> light(const std::string& merit) {
  return {{"optimiser.map_resolution", "64"}, {"optimiser.candidates", "4"},
          {"laser.rays_per_pulse", "4000"}, {"run.revolutions", "0.25"},
          {"optimiser.merit_expression", merit}};
}

struct MissionRun {
  scenario::LoadedScenario scn;
  std::unique_ptr<mission::TargetModel> model;
  mission::RunResult result;
  mission::MissionSummary summary;
};

MissionRun run(const std::vector<scenario::Override>& ov) {
  MissionRun r{scenario::load_scenario(kDmsp, ov), nullptr, {}, {}};
  r.model = std::make_unique<mission::TargetModel>(r.scn);
  r.result = mission::run_inproc(r.scn, *r.model, mission::stop_rule(r.scn), r.scn.proto.run().seed());
  r.summary = mission::summarise(r.result.records, r.result.summary_inputs);
  return r;
}

}  // namespace

TEST(InprocRun, OneRevolutionIs380PulsesAt50Hz) {
  const auto scn = scenario::load_scenario(kDmsp, {{"run.revolutions", "1"}});
  EXPECT_EQ(mission::stop_rule(scn).max_pulses, 380u);  // paper §5.2
  const auto scn100 = scenario::load_scenario(kDmsp, {{"run.revolutions", "1"}, {"laser.rep_rate_hz", "100"}});
  EXPECT_EQ(mission::stop_rule(scn100).max_pulses, 760u);
}

TEST(InprocRun, Fom1DeceleratesMoreButTiltsMoreThanFom2) {
  const MissionRun fom1 = run(light("Lz + Lx^2 + Ly^2"));
  const MissionRun fom2 = run(light("1e-3*Lz + 1e5*(Lx^2 + Ly^2)"));
  // Both decelerate the +z spin.
  EXPECT_LT(fom1.summary.delta_L_z_per_rev_kgm2_s, 0.0);
  EXPECT_LT(fom2.summary.delta_L_z_per_rev_kgm2_s, 0.0);
  // FOM_1 takes the largest lever arm: more |ΔL_z| and more transverse ΔL (paper §5.2).
  EXPECT_GT(std::abs(fom1.summary.delta_L_z_per_rev_kgm2_s), std::abs(fom2.summary.delta_L_z_per_rev_kgm2_s));
  EXPECT_GT(fom1.summary.transverse_delta_L_per_rev_kgm2_s, fom2.summary.transverse_delta_L_per_rev_kgm2_s);
  // Energy bookkeeping closes for every pulse.
  for (const auto& r : fom2.result.records) {
    if (r.held) continue;
    EXPECT_NEAR(r.energy_fired_J, r.energy_clipped_J + r.energy_on_target_J + r.energy_restricted_J + r.energy_missed_J,
                1e-12 * r.energy_fired_J);
  }
  // Momentum bookkeeping: L_N after the run = L_N before + ΣΔL_N (torque-free in between).
  const auto& in = fom2.result.summary_inputs;
  EXPECT_NEAR((in.final_L_N_kgm2_s - in.initial_L_N_kgm2_s - fom2.summary.delta_L_N_kgm2_s).norm(), 0.0,
              1e-9 * in.initial_L_N_kgm2_s.norm());
}

TEST(InprocRun, DoublingTheRepetitionRateHalvesTheDespinEstimate) {
  auto ov50 = light("1e-3*Lz + 1e5*(Lx^2 + Ly^2)");
  auto ov100 = ov50;
  ov100.push_back({"laser.rep_rate_hz", "100"});
  const MissionRun r50 = run(ov50), r100 = run(ov100);
  ASSERT_GT(r50.summary.despin_time_estimate_days, 0.0);
  EXPECT_NEAR(r100.summary.despin_time_estimate_days / r50.summary.despin_time_estimate_days, 0.5, 0.05);
}

TEST(InprocRun, SameSeedSameRunBitForBit) {
  auto ov = light("1e-3*Lz + 1e5*(Lx^2 + Ly^2)");
  ov.push_back({"jitter.angle_1.sigma_urad", "40"});
  ov.push_back({"jitter.angle_2.sigma_urad", "40"});
  const MissionRun a = run(ov), b = run(ov);
  ASSERT_EQ(a.result.records.size(), b.result.records.size());
  for (size_t i = 0; i < a.result.records.size(); ++i) {
    EXPECT_EQ(a.result.records[i].delta_L_N_kgm2_s, b.result.records[i].delta_L_N_kgm2_s) << "pulse " << i;
    EXPECT_EQ(a.result.records[i].omega_BN_B_rad_s, b.result.records[i].omega_BN_B_rad_s) << "pulse " << i;
  }
}
