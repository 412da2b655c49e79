// The response model's honesty (docs/forecast.md, "The error"): on DMSP, the model that a whole
// de-spin uses (the default lattices, built from the real optimiser and tracer with the
// mission's fast cycle, no cache) against exact windows of the same cycle over the same pulse
// phases, at states the full DMSP run passes through: the start; |L| halved (day 25.8), a flat
// spin with the view elevation and roll the run's window reported there; near capture (day
// 50.35, 5.30 °/s), with the run's ω in B (nutating by 1.5° about L) and its L direction in N.
// Two states of a whole run nutating near alignment (0.0024° and 0.0093°), where the attitude's
// offset turns through the tie's sectors within a revolution (the model's tie cells, read pulse by
// pulse, here out to 0.02°: the default run reads them within 0.001° only, docs/forecast.md). Two
// states coning 0.3° and 0.5° about an aligned L, where the attitude circles alignment: the tie
// rings (mission::tie_with_rings(), `despin run --tie-rings`; the coarse lattice is 2 % off there).
// Every component of ΔL per revolution within 1 % of |ΔL|, the exact means resolved to 0.5 %,
// energy on target within 1 %. The start is taken 0.0001° off the aligned attitude (roll 0,
// elevation 0), on its diagonal: at the aligned attitude itself mirror-image aims tie and
// rounding picks one, so only its ΔL_z is defined (asserted; its transverse part flips sign
// between attitudes 1e-6° apart). The model must pick its lattice itself: the hold lattice (its
// tie cells near alignment, the pinned 0.001° cell at the halved state), the bilinear coarse
// cells where it nutates by degrees (near capture).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "forecast/response_builder.hpp"
#include "mission/runs/exact_window.hpp"
#include "mission/runs/pulse_sources.hpp"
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

// z_B coning `nutation_deg` about an L along z_N (the aligned attitude's L), at the start's rate:
// the attitude's offset circles alignment at ≈ that radius (the tie rings).
std::vector<scenario::Override> nutating(double period_s, double nutation_deg) {
  const double wz = 2.0 * M_PI / period_s, wx = std::tan(nutation_deg * kDeg) * 460.0 * wz / 1500.0;
  return mission_state({wx, 0.0, wz}, Quat::FromTwoVectors(Vec3(1500.0 * wx, 0.0, 460.0 * wz), Vec3::UnitZ()));
}

// A state of a whole model run (summary.json forecast_error.windows[]: start_q_BN w, x, y, z and
// start_omega_BN_B_rad_s), nutating about an L near the aligned attitude.
std::vector<scenario::Override> run_state(const Quat& q_BN, const Vec3& w_B) { return mission_state(w_B, q_BN); }

struct State {
  const char* what;
  std::vector<scenario::Override> overrides;
  int lattice;       // the lookup lattice the model must choose
  bool transverse;   // the transverse part is defined (not a tie)
};

}  // namespace

TEST(ForecastError, DmspModelWithinOnePercentPerComponentAtTheStartHalfwayAndNearCapture) {
  const auto base = scenario::load_scenario(kDmsp, flat_spin(7.6, 0.0, 0.0));
  const mission::TargetModel model(base);
  // What `despin run --tie-rings` uses (tie cells within 0.02° of alignment, tie rings to 0.5°;
  // the default run reads the tie cells within 0.001° only and no rings), without a cache. At
  // the start, halved and near capture the two are the same model.
  mission::ResponseModelOptions options;
  options.tie = mission::tie_with_rings();
  mission::ResponseModel rm = mission::open_response_model(base, model, options);
  for (const State& c : {State{"aligned start", flat_spin(7.6, 0.0, 0.0), 0, false},
                         State{"start", flat_spin(7.6, 1e-4, 1e-4), 0, true},
                         // Session 7's run (tie radius 0.001°), day 25.89: nutating 0.0024° about an L
                         // 0.0002° off alignment, so the attitude's offset turns through the tie's sectors.
                         State{"day 25.9, nutating 0.0024 deg",
                               run_state(Quat(-0.22523259806285612, 1.720376293717755e-05, -9.9558876472157999e-06,
                                              0.97430502224650728),
                                         {4.6015316190254241e-06, -3.4085765384300485e-06, 0.45962786054277005}),
                               0, true},
                         // The same run, day 51.78 (5.30 °/s): nutating 0.0093° about an L 0.0095° off.
                         State{"day 51.8, nutating 0.0093 deg",
                               run_state(Quat(0.14628099571219408, -4.1316871415839853e-05, -7.1664732115130384e-05,
                                              0.98924307601849382),
                                         {-1.6932367040615057e-06, -3.767784398312388e-06, 0.092520817964111393}),
                               0, true},
                         // The exact cycle pumps the nutation (≈ 0.03° a day from the start): coning
                         // 0.3° and 0.5° about L along z_N, the tie rings (the coarse lattice: 2 % off).
                         State{"nutating 0.3 deg", nutating(7.6, 0.3), 1, true},
                         State{"nutating 0.5 deg", nutating(7.6, 0.5), 1, true},
                         State{"halved", flat_spin(13.673, 0.2044, 0.2708), 0, true},
                         State{"near capture", near_capture(), 1, true}}) {
    const auto scn = scenario::load_scenario(kDmsp, c.overrides);
    ASSERT_EQ(mission::response_cache_key(scn, options).scenario_hash, rm.key.scenario_hash);
    const mission::TwinState start = mission::TwinCore(mission::twin_config(scn, model)).state();
    const mission::ExactWindow w = mission::run_exact_window(scn, model, *rm.model, start, {3040, 1});
    const Vec3 e = 100.0 * w.component_error_N, sem = 100.0 * w.exact_phase_sem_N;
    std::printf("%s: %.2f deg/s, elevation %.4f deg, roll %.4f deg, sweep %.3f deg, lattice %d: %d x %llu pulses, "
                "exact dL/rev %+.6e %+.6e %+.6e, model %+.6e %+.6e %+.6e; error per component of |dL| x %+.3f %% "
                "y %+.3f %% z %+.3f %% (exact mean +- %.2f %.2f %.2f %%), axial %+.3f %%, transverse %.3f %%, "
                "energy on target/rev exact %.2f J model %.2f J; %zu cells so far\n",
                c.what, w.rate_deg_s, w.view_elevation_deg, w.roll_deg, w.sweep_deg, w.model_lattice, w.phases,
                static_cast<unsigned long long>(w.pulses_per_phase), w.exact_dL_per_rev_N_kgm2_s.x(),
                w.exact_dL_per_rev_N_kgm2_s.y(), w.exact_dL_per_rev_N_kgm2_s.z(), w.model_dL_per_rev_N_kgm2_s.x(),
                w.model_dL_per_rev_N_kgm2_s.y(), w.model_dL_per_rev_N_kgm2_s.z(), e.x(), e.y(), e.z(), sem.x(), sem.y(),
                sem.z(), 100 * w.axial_error, 100 * w.transverse_error, w.exact_energy_on_target_per_rev_J,
                w.model_energy_on_target_per_rev_J, rm.model->cells());
    RecordProperty(std::string("axial_error_") + c.what, std::to_string(w.axial_error));
    EXPECT_EQ(w.model_lattice, c.lattice) << c.what;
    EXPECT_GE(w.phases * w.pulses_per_phase, 3040u);
    EXPECT_LT(w.exact_axial_per_rev_kgm2_s, 0.0);  // the spin decreases
    EXPECT_LE(std::abs(w.component_error_N.z()), 0.01) << c.what;
    EXPECT_LE(w.exact_phase_sem_N.z(), 0.005) << c.what;
    if (c.transverse) {
      EXPECT_LE(std::abs(w.component_error_N.x()), 0.01) << c.what;
      EXPECT_LE(std::abs(w.component_error_N.y()), 0.01) << c.what;
      EXPECT_LE(w.exact_phase_sem_N.maxCoeff(), 0.005) << c.what;
    }
    EXPECT_NEAR(w.model_energy_on_target_per_rev_J, w.exact_energy_on_target_per_rev_J,
                0.01 * w.exact_energy_on_target_per_rev_J);
  }

  // The exact cycle pumps DMSP's nutation near alignment (docs/forecast.md, "The error"): from
  // the aligned start, 10 000 pulses (26 revolutions) of each, each on its own twin. The model
  // (its tie cells, pulse by pulse) must gather the same ΔL in N — every component within 1 % of
  // |ΔL| per revolution — and grow the same nutation (the angle between L and z_B) within 25 %.
  {
    const auto scn = scenario::load_scenario(kDmsp, flat_spin(7.6, 0.0, 0.0));
    const mission::TwinConfig cfg = mission::twin_config(scn, model);
    mission::ExactPulseSource exact(scn, model, 1);
    mission::ModelPulseSource modelled(*rm.model, scn, &cfg);
    struct Flight {
      Vec3 dL_N = Vec3::Zero();
      double nutation_deg = 0.0;
    };
    auto fly = [&](mission::PulseSource& source) {
      mission::TwinCore twin(cfg);
      Flight f;
      for (int i = 0; i < 10000; ++i) {
        const mission::PulseRecord r = source.pulse(twin.state());
        f.dL_N += r.delta_L_N_kgm2_s;
        twin.step(r.delta_L_N_kgm2_s);
      }
      const mission::TwinState end = twin.state();
      const Vec3 L_B = end.q_BN.conjugate() * end.L_N_kgm2_s;
      f.nutation_deg = std::atan2(std::hypot(L_B.x(), L_B.y()), L_B.z()) * 180.0 / M_PI;
      return f;
    };
    const Flight e = fly(exact), m = fly(modelled);
    const double revolutions = 10000.0 / 380.0, per_rev = e.dL_N.norm() / revolutions;
    const Vec3 err = (m.dL_N - e.dL_N) / revolutions / per_rev;
    std::printf("aligned start, 10 000 pulses: exact dL %+.6e %+.6e %+.6e, nutation %.7f deg; model dL %+.6e %+.6e "
                "%+.6e, nutation %.7f deg; error per revolution per component of |dL| x %+.3f %% y %+.3f %% z %+.3f %%\n",
                e.dL_N.x(), e.dL_N.y(), e.dL_N.z(), e.nutation_deg, m.dL_N.x(), m.dL_N.y(), m.dL_N.z(), m.nutation_deg,
                100 * err.x(), 100 * err.y(), 100 * err.z());
    EXPECT_LE(err.cwiseAbs().maxCoeff(), 0.01);
    EXPECT_GT(e.nutation_deg, 2e-5);  // the exact cycle does pump it (≈ 0.03° a day)
    EXPECT_NEAR(m.nutation_deg, e.nutation_deg, 0.25 * e.nutation_deg);
  }
}
