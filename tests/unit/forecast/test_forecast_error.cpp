// The response model's honesty (docs/forecast.md): on DMSP, the model that a whole de-spin uses
// (the default grid, built from the real optimiser and tracer with the mission's fast cycle)
// against exact windows of the same cycle — at the start, after the spin has halved and near
// capture (ΔL_z per revolution within 1 %), and rolled about the line of sight between two
// roll slices as the mission rolls it (within 2.5 %). A window is several revolutions at
// shifted pulse phases (runs/exact_window.hpp), so the error is not one revolution's phase
// noise. The energy on target within 1 %, the transverse ΔL within 2 % of |ΔL_z|.
#include <gtest/gtest.h>

#include <cstdio>

#include "mission/runs/exact_window.hpp"
#include "mission/runs/response_model.hpp"

using namespace despin;

namespace {

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";

// What `despin run --until-capture` adds before the user's --set (cmd_run_capture.cpp).
// Rolled by roll_deg about the line of sight (x_N): the spin axis, and L, tilted in N.
std::vector<scenario::Override> mission_cycle(const std::string& period_s, double roll_deg) {
  const double h = 0.5 * roll_deg * M_PI / 180.0;
  return {{"optimiser.map_packets", "true"},
          {"optimiser.candidate_rays", "1000"},
          {"laser.ray_sampling", "RAY_SAMPLING_EQUAL_ENERGY"},
          {"laser.rays_per_pulse", "8000"},
          {"target.spin.period_s", period_s},
          {"target.initial_attitude.q_BN.w", std::to_string(std::cos(h))},
          {"target.initial_attitude.q_BN.x", std::to_string(std::sin(h))}};
}

struct Case {
  const char* period_s;
  double roll_deg;
  double axial_bound;  // |model / exact − 1| of ΔL_z per revolution
};

}  // namespace

TEST(ForecastError, DmspModelWithinOnePercentAtTheStartHalfwayAndNearCapture) {
  const auto base = scenario::load_scenario(kDmsp, mission_cycle("7.6", 0.0));
  const mission::TargetModel model(base);
  const mission::ResponseModelOptions options;  // what the run uses, without a cache
  mission::ResponseModel rm = mission::open_response_model(base, model, options);
  // 47.4 °/s (the start), 23.7 °/s (halved), 5 °/s (near the 4 °/s capture rate); the mission
  // also rolls the target about the line of sight as L tilts (2.5° by day 20 on DMSP).
  // Between roll slices the model is linear in roll, and the exact response is not: measured
  // −0.87 % at 2.25° and −2.17 % at 7.3° (docs/forecast.md), bounded at 2.5 %.
  for (const Case c : {Case{"7.6", 0.0, 0.01}, Case{"15.2", 0.0, 0.01}, Case{"72", 0.0, 0.01},
                       Case{"7.6", 2.25, 0.025}, Case{"15.2", 7.3, 0.025}}) {
    const char* period = c.period_s;
    const auto scn = scenario::load_scenario(kDmsp, mission_cycle(period, c.roll_deg));
    ASSERT_EQ(mission::response_cache_key(scn, options).scenario_hash, rm.key.scenario_hash);
    const mission::TwinState start = mission::TwinCore(mission::twin_config(scn, model)).state();
    const mission::ExactWindow w = mission::run_exact_window(scn, model, *rm.model, start, {1520, 1});
    std::printf("roll %.1f deg, period %5s s (%.2f deg/s): %d x %llu pulses, exact dLz/rev %.6e, model %.6e, axial error %+.3f %%, "
                "transverse %.3f %%, exact phase spread %.2f %%, energy on target/rev exact %.2f J model %.2f J\n",
                c.roll_deg, period, w.rate_deg_s, w.phases, static_cast<unsigned long long>(w.pulses_per_phase),
                w.exact_axial_per_rev_kgm2_s, w.model_axial_per_rev_kgm2_s, 100 * w.axial_error,
                100 * w.transverse_error, 100 * w.phase_spread, w.exact_energy_on_target_per_rev_J,
                w.model_energy_on_target_per_rev_J);
    RecordProperty(std::string("axial_error_period_") + period + "_roll_" + std::to_string(c.roll_deg),
                   std::to_string(w.axial_error));
    EXPECT_GE(w.phases * w.pulses_per_phase, 1520u);
    EXPECT_LT(w.exact_axial_per_rev_kgm2_s, 0.0);  // the spin decreases
    EXPECT_LE(std::abs(w.axial_error), c.axial_bound) << "period " << period << " roll " << c.roll_deg;
    // The transverse ΔL (≈ 5 % of ΔL_z) is what the model reaches less well: 1.1–1.4 % of
    // |ΔL_z| measured (docs/forecast.md); bounded at 2 %, the axial component at 1 %.
    EXPECT_LE(w.transverse_error, 0.02) << "period " << period;
    EXPECT_LE(std::abs(w.component_error_N.z()), c.axial_bound) << "period " << period;
    EXPECT_NEAR(w.model_energy_on_target_per_rev_J, w.exact_energy_on_target_per_rev_J,
                0.01 * w.exact_energy_on_target_per_rev_J);
  }
}
