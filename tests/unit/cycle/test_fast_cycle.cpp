// The fast pulse cycle (docs/performance.md) against the reference cycle on DMSP: the map in
// Embree packets equals the one-ray-per-pixel map, and a whole revolution with the fast
// options gives today's ΔL_z per revolution within 1 % (docs/performance.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mission/runs/inproc_run.hpp"

using namespace despin;

namespace {

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";

const std::vector<scenario::Override> kFast{{"optimiser.map_packets", "true"},
                                            {"optimiser.candidate_rays", "1000"},
                                            {"laser.ray_sampling", "RAY_SAMPLING_EQUAL_ENERGY"},
                                            {"laser.rays_per_pulse", "8000"}};

struct Totals {
  Vec3 dL_N = Vec3::Zero();
  double on_target_J = 0.0;
  int held = 0;
};

Totals revolution(const std::vector<scenario::Override>& ov) {
  const scenario::LoadedScenario scn = scenario::load_scenario(kDmsp, ov);
  const mission::TargetModel model(scn);
  const auto r = mission::run_inproc(scn, model, mission::stop_rule(scn), scn.proto.run().seed());
  Totals t;
  for (const auto& p : r.records) {
    t.dL_N += p.delta_L_N_kgm2_s;
    t.on_target_J += p.energy_on_target_J;
    t.held += p.held ? 1 : 0;
  }
  EXPECT_EQ(r.records.size(), 380u);
  return t;
}

}  // namespace

TEST(FastCycle, PacketMapEqualsTheOneRayMap) {
  const scenario::LoadedScenario scn = scenario::load_scenario(kDmsp);
  const mission::TargetModel model(scn);
  mission::TwinCore twin(mission::twin_config(scn, model));
  optimise::OptimiserConfig cfg = mission::optimiser_config(scn);
  optimise::AimOptimiser single(model.scene(), scn.materials, model.tracer(), cfg);
  cfg.map_packets = true;
  optimise::AimOptimiser packets(model.scene(), scn.materials, model.tracer(), cfg);
  size_t pixels = 0, valid_differs = 0, value_differs = 0;
  for (int k = 0; k < 380; ++k) {
    const mission::TwinState s = twin.state();
    twin.step(Vec3::Zero());
    if (k % 19 != 0) continue;
    const optimise::OptimiserInput in{s.seq, s.q_BN, s.omega_BN_B_rad_s, scn.laser_position_N_m};
    single.step(in);
    packets.step(in);
    const auto &a = single.maps(), &b = packets.maps();
    float scale = 0.0f;
    for (size_t i = 0; i < a.Lz.size(); ++i) {
      if (a.valid[i]) scale = std::max(scale, std::abs(a.Lz[i]));
    }
    for (size_t i = 0; i < a.valid.size(); ++i) {
      ++pixels;
      if (a.valid[i] != b.valid[i]) {
        ++valid_differs;
      } else if (a.valid[i] && (std::abs(a.Lz[i] - b.Lz[i]) > 1e-5f * scale ||
                                std::abs(a.merit[i] - b.merit[i]) > 1e-5f * std::abs(a.merit[i]))) {
        ++value_differs;  // same validity, another face hit (a ray grazing an edge)
      }
    }
  }
  RecordProperty("pixels", static_cast<int>(pixels));
  RecordProperty("valid_differs", static_cast<int>(valid_differs));
  RecordProperty("value_differs", static_cast<int>(value_differs));
  std::printf("pixels %zu, validity differs %zu, value differs %zu\n", pixels, valid_differs,
              value_differs);
  // Only rays that graze an edge may find another face in float packets: < 0.1 % of pixels.
  EXPECT_LE(valid_differs + value_differs, pixels / 1000);
}

TEST(FastCycle, RevolutionDeltaLzWithinOnePercentOfTheReference) {
  const Totals ref = revolution({});
  const Totals fast = revolution(kFast);
  std::printf("dLz per rev: reference %.6e, fast %.6e kg m^2/s (rel. diff %.2e); on target %.3f / %.3f J\n",
              ref.dL_N.z(), fast.dL_N.z(), (fast.dL_N.z() - ref.dL_N.z()) / std::abs(ref.dL_N.z()),
              ref.on_target_J, fast.on_target_J);
  RecordProperty("dLz_reference", std::to_string(ref.dL_N.z()));
  RecordProperty("dLz_fast", std::to_string(fast.dL_N.z()));
  ASSERT_LT(ref.dL_N.z(), 0.0);  // FOM_2 de-spins
  EXPECT_NEAR(fast.dL_N.z() / ref.dL_N.z(), 1.0, 0.01);
  EXPECT_NEAR(fast.on_target_J / ref.on_target_J, 1.0, 0.01);
  // FOM_2 keeps the transverse impulse small: the fast cycle must not trade it for speed.
  EXPECT_LE(fast.dL_N.head<2>().norm(), 1.01 * ref.dL_N.head<2>().norm() + 1e-3 * std::abs(ref.dL_N.z()));
  EXPECT_EQ(fast.held, ref.held);
}

TEST(FastCycle, ScenarioNamesAScreeningBeamOutOfRange) {
  for (const char* bad : {"50", "-1", "20000000"}) {
    try {
      scenario::load_scenario(kDmsp, {{"optimiser.candidate_rays", bad}});
      ADD_FAILURE() << "candidate_rays = " << bad << " was accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("optimiser.candidate_rays = ") + bad),
                std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("allowed range [100, 10000000] (or 0 = rank"),
                std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(scenario::load_scenario(kDmsp, {{"optimiser.candidate_rays", "100"}}));
}
