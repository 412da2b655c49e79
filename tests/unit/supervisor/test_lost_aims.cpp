// The supervisor's recomputation of an AimCommand that reached the tracer only
// (services/supervisor/lost_aims.hpp, docs/faults.md). It is right only if the optimiser core's
// aim for state k does not depend on the states it aimed at before: a fresh core, built as the
// supervisor builds it, must give the aim of a core that has been through the run so far, bit
// for bit, in both merit modes (robust: erosion and low-pass by the jitter RMS).
#include <gtest/gtest.h>

#include "lost_aims.hpp"
#include "mission/cores/core_configs.hpp"
#include "mission/cores/target_model.hpp"

using namespace despin;

namespace {

void expect_a_fresh_core_aims_as_the_running_one(const std::vector<scenario::Override>& overrides) {
  const auto scn = scenario::load_scenario(DESPIN_SOURCE_DIR "/deploy/scenarios/dmsp-5d2-f11.pbtxt", overrides);
  const mission::TargetModel model(scn);
  mission::TwinCore twin(mission::twin_config(scn, model));
  optimise::AimOptimiser running(model.scene(), scn.materials, model.tracer(), mission::optimiser_config(scn));
  std::vector<mission::TwinState> lost;
  std::vector<optimise::AimDecision> sent;
  for (int k = 0; k < 24; ++k) {  // ~1/16 revolution: the view changes from pulse to pulse
    const mission::TwinState s = twin.state();
    const optimise::AimDecision a = running.step({s.seq, s.q_BN, s.omega_BN_B_rad_s, scn.laser_position_N_m});
    if (k == 9 || k == 23) lost.push_back(s), sent.push_back(a);
    twin.step(a.hold_fire ? Vec3::Zero() : Vec3(a.predicted.delta_L_N_kgm2_s));
  }
  const std::vector<optimise::AimDecision> again = services::recompute_lost_aims(scn, lost);
  ASSERT_EQ(again.size(), sent.size());
  for (size_t i = 0; i < sent.size(); ++i) {
    SCOPED_TRACE("seq " + std::to_string(sent[i].seq));
    EXPECT_FALSE(sent[i].hold_fire);  // a real aim, not the trivial hold
    EXPECT_EQ(again[i].seq, sent[i].seq);
    EXPECT_EQ(again[i].hold_fire, sent[i].hold_fire);
    EXPECT_EQ(again[i].aim_dir_N, sent[i].aim_dir_N);  // exact: what pulses.csv would hold
    EXPECT_EQ(again[i].aim_point_B_m, sent[i].aim_point_B_m);
    EXPECT_EQ(again[i].merit, sent[i].merit);
  }
  EXPECT_NE(sent[0].aim_dir_N, sent[1].aim_dir_N);  // two different pulses' aims
}

}  // namespace

TEST(LostAims, AFreshOptimiserCoreGivesTheRunsAimBitForBit) {
  expect_a_fresh_core_aims_as_the_running_one({{"optimiser.map_resolution", "48"}, {"optimiser.candidates", "3"},
                                               {"laser.rays_per_pulse", "3000"}});
}

TEST(LostAims, AFreshOptimiserCoreGivesTheRunsAimBitForBitInRobustMode) {
  expect_a_fresh_core_aims_as_the_running_one({{"optimiser.map_resolution", "48"}, {"optimiser.candidates", "3"},
                                               {"laser.rays_per_pulse", "3000"}, {"optimiser.robust", "true"},
                                               {"jitter.angle_1.sigma_urad", "40"}, {"jitter.angle_2.sigma_urad", "40"}});
}

TEST(LostAims, NothingLostNothingBuilt) {
  const auto scn = scenario::load_scenario(DESPIN_SOURCE_DIR "/deploy/scenarios/dmsp-5d2-f11.pbtxt");
  EXPECT_TRUE(services::recompute_lost_aims(scn, {}).empty());
}
