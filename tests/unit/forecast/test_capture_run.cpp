// The whole-de-spin loop (runs/capture_run.hpp) on DMSP with a coarse equatorial grid: it stops
// at capture with the simulated time matching the linear law a flat spin follows, at the
// mission-time limit, when the spin does not decrease, and when asked to.
#include <gtest/gtest.h>

#include <atomic>

#include "forecast/response_builder.hpp"
#include "mission/outputs/capture_outputs.hpp"
#include "mission/runs/capture_run.hpp"

using namespace despin;

namespace {

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";

std::vector<scenario::Override> with_until_capture(std::vector<scenario::Override> o) {
  o.insert(o.begin(), {"run.until_capture", "true"});
  return o;
}

struct Fixture {
  scenario::LoadedScenario scn;
  mission::TargetModel model;
  forecast::ResponseGrid grid;
  explicit Fixture(std::vector<scenario::Override> extra)
      : scn(scenario::load_scenario(kDmsp, with_until_capture(std::move(extra)))), model(scn), grid(forecast::ResponseGridSpec{64, 1, 0.0, 0.0}) {
    optimise::AimOptimiser opt(model.scene(), scn.materials, model.tracer(), mission::optimiser_config(scn));
    grid = forecast::build_response_grid(opt, {&model.tracer(), scn.laser_position_N_m, scn.initial_state.omega_BN_B, 0.0, {}},
                                         grid.spec());
  }
  mission::CaptureResult run(mission::CaptureOptions o, const forecast::ResponseGrid* g = nullptr) {
    mission::TwinCore twin(mission::twin_config(scn, model));
    forecast::RollModel response = forecast::RollModel::uniform(g ? *g : grid, scn.laser_position_N_m);
    mission::ModelPulseSource source(response, scn);
    return mission::run_until_capture(twin, source, scn, o);
  }
};

}  // namespace

TEST(CaptureRun, StopsAtCaptureAfterTheTimeTheLinearLawGives) {
  // Capture at 46 °/s: 2.9 % of the spin to remove, ≈ 1.5 days of pulses.
  Fixture f({{"run.capture_rate_deg_s", "46"}, {"run.max_duration_s", "864000"}});
  mission::CaptureOptions o;
  o.stop = mission::stop_rule(f.scn);
  uint64_t rows = 0, revs = 0;
  o.on_pulse = [&](const mission::PulseRecord&) { ++rows; };
  o.on_revolution = [&](const mission::PulseRecord&) { ++revs; };
  const mission::CaptureResult r = f.run(o);
  EXPECT_EQ(r.stop_reason, "captured");
  EXPECT_TRUE(r.captured && r.complete);
  EXPECT_EQ(rows, r.pulses);
  EXPECT_EQ(revs, r.revolutions);
  EXPECT_LT(r.summary_inputs.final_omega_BN_B_rad_s.norm(), o.stop.capture_rate_rad_s);
  // A flat spin about a principal axis keeps its ΔL per revolution: |L| falls linearly in time,
  // so the simulated time is the one-revolution extrapolation (to the sampling of revolution 1).
  const double est_days = mission::extrapolated_despin_days(r);
  EXPECT_NEAR(r.sim_time_s / 86400.0, est_days, 0.01 * est_days);
  // Energy: every pulse fires its 0.42 J; the curve has one point per revolution plus the end.
  EXPECT_NEAR(r.energy_fired_J, 0.42 * r.pulses, 1e-6 * r.energy_fired_J);
  EXPECT_EQ(r.curve.size(), r.revolutions + 1);
  EXPECT_LT(r.max_transverse_rate_deg_s, 0.01);  // FOM_2 keeps the spin flat
  // |ω| only falls: the closest approach to capture is the end.
  const nlohmann::json j = mission::capture_summary_json(r);
  EXPECT_EQ(j["min_rate_deg_s"].get<double>(), r.curve.back().rate_deg_s);
  EXPECT_NEAR(j["min_rate_day"].get<double>(), r.sim_time_s / 86400.0, 1e-9);
}

TEST(CaptureRun, StopsAtTheMissionTimeLimitWithTheReason) {
  Fixture f(std::vector<scenario::Override>{{"run.max_duration_s", "600"}});
  mission::CaptureOptions o;
  o.stop = mission::stop_rule(f.scn);
  const mission::CaptureResult r = f.run(o);
  EXPECT_EQ(r.stop_reason, "mission_time_limit");
  EXPECT_FALSE(r.captured);
  EXPECT_EQ(r.pulses, 30000u);
  EXPECT_TRUE(mission::capture_summary_json(r)["despin_time_days"].is_null());
}

TEST(CaptureRun, ASpinUpOrAllHeldTargetStopsWhenTheSpinDoesNotDecrease) {
  // The merit maximises L_z: every pulse spins the target up.
  Fixture up({{"optimiser.merit_expression", "-1e-3*Lz"}, {"run.max_duration_s", "864000"}});
  mission::CaptureOptions o;
  o.stop = mission::stop_rule(up.scn);
  o.stall_window_s = 120.0;
  const mission::CaptureResult r = up.run(o);
  EXPECT_EQ(r.stop_reason, "spin_not_decreasing");
  EXPECT_GT(r.summary_inputs.final_omega_BN_B_rad_s.norm(), up.scn.initial_state.omega_BN_B.norm());
  EXPECT_LT(r.sim_time_s, 200.0);
  // Every node held: torque-free, |L| constant.
  const forecast::ResponseGrid held(forecast::ResponseGridSpec{64, 1, 0.0, 0.0});
  const mission::CaptureResult h = up.run(o, &held);
  EXPECT_EQ(h.stop_reason, "spin_not_decreasing");
  EXPECT_EQ(h.pulses_fired, 0u);
  EXPECT_EQ(h.pulses_held, h.pulses);
}

TEST(CaptureRun, AStopRequestEndsTheRunMarkedIncomplete) {
  Fixture f(std::vector<scenario::Override>{});
  mission::CaptureOptions o;
  o.stop = mission::stop_rule(f.scn);
  o.stop.max_pulses = 1000000;
  std::atomic<bool> stop{false};
  o.stop_requested = &stop;
  o.on_pulse = [&](const mission::PulseRecord& p) {
    if (p.seq == 5000) stop = true;
  };
  const mission::CaptureResult r = f.run(o);
  EXPECT_EQ(r.stop_reason, "interrupted");
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.pulses, 5120u);  // polled every 1024 pulses
  EXPECT_FALSE(mission::capture_summary_json(r)["complete"].get<bool>());
}
