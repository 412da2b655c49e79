// The response model's honesty (docs/forecast.md): on DMSP, the model that a whole de-spin uses
// (the default lattices, built from the real optimiser and tracer with the mission's fast cycle,
// no cache) against exact windows of the same cycle, at states the full DMSP run passes through:
// the start; |L| halved (day 25.8), a flat spin with the view elevation and roll the run's
// window reported there (off every cell of the coarse lattice); near capture (day 50.35,
// 5.30 °/s), with the run's ω in B (nutating by 1.5° about L) and its L direction in N. ΔL_z per
// revolution within 1 %, energy on target within 1 %, transverse ΔL within 2 % of |ΔL_z|. The
// model must pick its lattice itself: the nearest 0.05° cell where the attitude holds still
// (start, halved), the bilinear coarse cells where it nutates (near capture).
#include <gtest/gtest.h>

#include <cstdio>

#include "forecast/response_builder.hpp"
#include "mission/runs/exact_window.hpp"
#include "mission/runs/response_model.hpp"

using namespace despin;

namespace {

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// What `despin run --until-capture` adds before the user's --set (cmd_run_capture.cpp), and
// the state: ω in B (its norm sets the period) and the attitude.
std::vector<scenario::Override> mission_state(const Vec3& omega_B, const Quat& q_BN) {
  return {{"optimiser.map_packets", "true"},
          {"optimiser.candidate_rays", "1000"},
          {"laser.ray_sampling", "RAY_SAMPLING_EQUAL_ENERGY"},
          {"laser.rays_per_pulse", "8000"},
          {"target.spin.period_s", num(2.0 * M_PI / omega_B.norm())},
          {"target.spin.axis_B.x", num(omega_B.x() / omega_B.norm())},
          {"target.spin.axis_B.y", num(omega_B.y() / omega_B.norm())},
          {"target.spin.axis_B.z", num(omega_B.z() / omega_B.norm())},
          {"target.initial_attitude.q_BN.w", num(q_BN.w())},
          {"target.initial_attitude.q_BN.x", num(q_BN.x())},
          {"target.initial_attitude.q_BN.y", num(q_BN.y())},
          {"target.initial_attitude.q_BN.z", num(q_BN.z())}};
}

const Vec3 kLaser(-80.0, 0.0, 0.0);  // the scenario's laser position
constexpr double kDeg = M_PI / 180.0;

// A flat spin about z_B seen at `elevation_deg` over x_B-y_B, rolled by `roll_deg`.
std::vector<scenario::Override> flat_spin(double period_s, double elevation_deg, double roll_deg) {
  const Vec3 view_B(std::cos(elevation_deg * kDeg), 0.0, std::sin(elevation_deg * kDeg));
  return mission_state(Vec3(0, 0, 2.0 * M_PI / period_s), forecast::pose_for_view(view_B, kLaser, roll_deg * kDeg));
}

// ω in B and L in N of the run's pulses.csv row at day 50.35 (seq 217 512 206); the attitude
// is the smallest rotation taking L_B = I ω onto that L_N (the spin phase about L is free).
std::vector<scenario::Override> near_capture() {
  const Vec3 w_B(-0.00074500758011414, -8.0043971847866775e-06, 0.092547953357948312);
  const Vec3 L_N(-0.17800478354287308, 0.17171906564102929, 42.586007237295824);
  const Vec3 L_B(1500.0 * w_B.x(), 1700.0 * w_B.y(), 460.0 * w_B.z());  // the scenario's inertia
  return mission_state(w_B, Quat::FromTwoVectors(L_B, L_N));
}

struct State {
  const char* what;
  std::vector<scenario::Override> overrides;
  int lattice;  // the lookup lattice the model must choose
};

}  // namespace

TEST(ForecastError, DmspModelWithinOnePercentAtTheStartHalfwayAndNearCapture) {
  const auto base = scenario::load_scenario(kDmsp, flat_spin(7.6, 0.0, 0.0));
  const mission::TargetModel model(base);
  const mission::ResponseModelOptions options;  // what the run uses, without a cache
  mission::ResponseModel rm = mission::open_response_model(base, model, options);
  for (const State& c : {State{"start", flat_spin(7.6, 0.0, 0.0), 0},
                         State{"halved", flat_spin(13.673, 0.2044, 0.2708), 0},
                         State{"near capture", near_capture(), 1}}) {
    const auto scn = scenario::load_scenario(kDmsp, c.overrides);
    ASSERT_EQ(mission::response_cache_key(scn, options).scenario_hash, rm.key.scenario_hash);
    const mission::TwinState start = mission::TwinCore(mission::twin_config(scn, model)).state();
    const mission::ExactWindow w = mission::run_exact_window(scn, model, *rm.model, start, {1520, 1});
    std::printf("%s: %.2f deg/s, elevation %.3f deg, roll %.3f deg, sweep %.3f deg, lattice %d: %d x %llu pulses, "
                "exact dLz/rev %.6e, model %.6e, axial error %+.3f %%, transverse %.3f %%, exact phase spread "
                "%.2f %%, energy on target/rev exact %.2f J model %.2f J; %zu cells so far\n",
                c.what, w.rate_deg_s, w.view_elevation_deg, w.roll_deg, w.sweep_deg, w.model_lattice, w.phases,
                static_cast<unsigned long long>(w.pulses_per_phase), w.exact_axial_per_rev_kgm2_s,
                w.model_axial_per_rev_kgm2_s, 100 * w.axial_error, 100 * w.transverse_error, 100 * w.phase_spread,
                w.exact_energy_on_target_per_rev_J, w.model_energy_on_target_per_rev_J, rm.model->cells());
    RecordProperty(std::string("axial_error_") + c.what, std::to_string(w.axial_error));
    EXPECT_EQ(w.model_lattice, c.lattice) << c.what;
    EXPECT_GE(w.phases * w.pulses_per_phase, 1520u);
    EXPECT_LT(w.exact_axial_per_rev_kgm2_s, 0.0);  // the spin decreases
    EXPECT_LE(std::abs(w.axial_error), 0.01) << c.what;
    EXPECT_LE(w.transverse_error, 0.02) << c.what;
    EXPECT_NEAR(w.model_energy_on_target_per_rev_J, w.exact_energy_on_target_per_rev_J,
                0.01 * w.exact_energy_on_target_per_rev_J);
  }
}
