// The response model built from the real optimiser and tracer on DMSP, against the exact
// (fast) pulse cycle over one revolution. One revolution's ΔL_z depends on where the 380
// pulses fall in azimuth (the optimal aim jumps between faces): four revolutions started a
// quarter pulse apart give −0.5802, −0.5815, −0.5682, −0.5802 g m²/s. The model is therefore
// compared with each phase at that phase's attitudes, and with the mean over the phases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "forecast/response_builder.hpp"
#include "mission/runs/inproc_run.hpp"

using namespace despin;

namespace {

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";

std::vector<scenario::Override> fast_at_phase(double phase) {
  // Initial attitude turned by `phase` of the 2π/380 between pulses about the spin axis z_B.
  const double half = 0.5 * phase * 2.0 * M_PI / 380.0;
  return {{"optimiser.map_packets", "true"},
          {"optimiser.candidate_rays", "1000"},
          {"laser.ray_sampling", "RAY_SAMPLING_EQUAL_ENERGY"},
          {"laser.rays_per_pulse", "8000"},
          {"target.initial_attitude.q_BN.w", std::to_string(std::cos(half))},
          {"target.initial_attitude.q_BN.z", std::to_string(std::sin(half))}};
}

struct Revolution {
  double exact_Lz = 0.0, model_Lz = 0.0;
};

// The exact revolution, and the model summed at the same attitudes (the twin re-run with the
// exact pulses reproduces them).
Revolution revolution(double phase, const forecast::ResponseGrid& grid) {
  const scenario::LoadedScenario scn = scenario::load_scenario(kDmsp, fast_at_phase(phase));
  const mission::TargetModel model(scn);
  const auto exact = mission::run_inproc(scn, model, mission::stop_rule(scn), scn.proto.run().seed());
  EXPECT_EQ(exact.records.size(), 380u);
  mission::TwinCore twin(mission::twin_config(scn, model));
  Revolution r;
  for (const auto& p : exact.records) {
    const Quat q_BN = twin.state().q_BN;
    r.exact_Lz += p.delta_L_N_kgm2_s.z();
    r.model_Lz += (q_BN * grid.at(q_BN.conjugate() * scn.laser_position_N_m).delta_L_B_kgm2_s).z();
    twin.step(p.delta_L_N_kgm2_s);
  }
  return r;
}

}  // namespace

TEST(ResponseBuilder, DmspRevolutionFromTheGridMatchesTheExactCycle) {
  const scenario::LoadedScenario scn = scenario::load_scenario(kDmsp, fast_at_phase(0.0));
  const mission::TargetModel model(scn);
  optimise::AimOptimiser opt(model.scene(), scn.materials, model.tracer(), mission::optimiser_config(scn));
  const mission::TwinState s0 = mission::TwinCore(mission::twin_config(scn, model)).state();
  const forecast::BuildContext ctx{&model.tracer(), scn.laser_position_N_m, s0.omega_BN_B_rad_s, 0.0, {}};
  // 331 azimuth nodes on the equator (1.09°), incommensurate with the 380 pulses per turn.
  uint64_t last = 0;
  const forecast::ResponseGrid grid = forecast::build_response_grid(
      opt, ctx, {331, 1, 0.0, 0.0}, [&](uint64_t done, uint64_t) { last = done; });
  EXPECT_EQ(last, 331u);

  double exact_sum = 0.0, model_sum = 0.0, worst = 0.0;
  for (double phase : {0.0, 0.25, 0.5, 0.75}) {
    const Revolution r = revolution(phase, grid);
    const double rel = r.model_Lz / r.exact_Lz - 1.0;
    std::printf("phase %.2f: dLz exact %.5e, model %.5e, rel %+.2e\n", phase, r.exact_Lz, r.model_Lz, rel);
    exact_sum += r.exact_Lz;
    model_sum += r.model_Lz;
    worst = std::max(worst, std::abs(rel));
  }
  const double mean_rel = model_sum / exact_sum - 1.0;
  std::printf("mean over phases: rel %+.2e, worst phase %.2e\n", mean_rel, worst);
  RecordProperty("mean_rel_error", std::to_string(mean_rel));
  RecordProperty("worst_phase_rel_error", std::to_string(worst));
  EXPECT_LT(exact_sum, 0.0);
  EXPECT_LT(std::abs(mean_rel), 0.02);
  EXPECT_LT(worst, 0.04);
}
