// Beam-steering model (docs/targets.md): each limit against the figure its definition fixes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "mission/cores/beam_steering.hpp"
#include "mission/cores/core_configs.hpp"
#include "mission/runs/inproc_run.hpp"

using namespace despin;
using mission::BeamSteering;
using mission::SteeringAngles;

namespace {

const std::string kDir = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/";
constexpr double kUrad = 1e-6;

optimise::AimDecision command(const BeamSteering& s, double a1_rad, double a2_rad) {
  optimise::AimDecision a;
  a.hold_fire = false;
  a.aim_dir_N = s.direction_of({a1_rad, a2_rad});
  return a;
}

// The reference scenario aimed at the 1 m analytic plate (face-on at 80 m, normal ±x).
std::vector<scenario::Override> plate(const std::string& extra_path = "",
                                      const std::string& extra_value = "") {
  std::vector<scenario::Override> ov = {
      {"target.mesh_path", std::string(DESPIN_SOURCE_DIR) + "/meshes/analytic/plate.obj"},
      {"target.spin.period_s", "1000"}, {"laser.rays_per_pulse", "4000"}};
  if (!extra_path.empty()) ov.push_back({extra_path, extra_value});
  return ov;
}

std::string num17(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

Vec3 hit_centroid_B(const trace::PulseOutput& out) {
  Vec3 c = Vec3::Zero();
  double e = 0.0;
  for (const auto& h : out.hit_points) {
    c += h.energy_J * h.r_B_m;
    e += h.energy_J;
  }
  return c / e;
}

}  // namespace

TEST(BeamSteering, AnglesAndDirectionsAreExactInverses) {
  BeamSteering s({Vec3(1, 2, -0.5).normalized()});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int i = 0; i < 1000; ++i) {
    const SteeringAngles a{u(rng), u(rng)};
    const SteeringAngles b = s.angles_of(s.direction_of(a));
    EXPECT_NEAR(b.alpha_1_rad, a.alpha_1_rad, 1e-12);
    EXPECT_NEAR(b.alpha_2_rad, a.alpha_2_rad, 1e-12);
  }
}

TEST(BeamSteering, IdealMirrorPassesTheCommandBitForBit) {
  BeamSteering s({Vec3::UnitX()});
  optimise::AimDecision a;
  a.hold_fire = false;
  a.aim_dir_N = Vec3(0.99, 0.1, -0.05).normalized();
  const auto out = s.step(a);
  EXPECT_EQ(out.fired.aim_dir_N, a.aim_dir_N);
  EXPECT_FALSE(out.fired.hold_fire);
}

TEST(BeamSteering, QuantisationErrorIsAtMostHalfAStep) {
  const double step = 50.0 * kUrad;
  BeamSteering s({Vec3::UnitX(), 0.0, 0.0, step});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const double a1 = u(rng), a2 = u(rng);
    const SteeringAngles f = s.angles_of(s.step(command(s, a1, a2)).fired.aim_dir_N);
    const double e1 = std::abs(f.alpha_1_rad - a1), e2 = std::abs(f.alpha_2_rad - a2);
    EXPECT_LE(e1, 0.5 * step + 1e-12);
    EXPECT_LE(e2, 0.5 * step + 1e-12);
    // the fired angles sit on the grid
    EXPECT_NEAR(f.alpha_1_rad / step, std::round(f.alpha_1_rad / step), 1e-6);
    worst = std::max({worst, e1, e2});
  }
  EXPECT_GT(worst, 0.49 * step);  // uniform commands reach the bound: it really quantises
}

TEST(BeamSteering, SlewLimitedAimConvergesAtTheSlewRate) {
  const double slew = 100.0 * kUrad;
  BeamSteering s({Vec3::UnitX(), 0.0, 0.0, 0.0, slew});
  const double a1 = 3e-3, a2 = -4e-3;  // 5 mrad from the boresight = 50 pulse intervals
  const auto cmd = command(s, a1, a2);
  for (int k = 1; k <= 50; ++k) {
    const auto out = s.step(cmd);
    EXPECT_FALSE(out.fired.hold_fire);  // the pulse fires where the beam is
    const SteeringAngles f = s.angles_of(out.fired.aim_dir_N);
    EXPECT_NEAR(std::hypot(f.alpha_1_rad, f.alpha_2_rad), k * slew, 1e-12) << "pulse " << k;
    EXPECT_NEAR(f.alpha_1_rad * a2 - f.alpha_2_rad * a1, 0.0, 1e-15);  // on the straight path
    EXPECT_NEAR(out.slew_remaining_rad, 5e-3 - k * slew, 1e-12);
  }
  const SteeringAngles f = s.angles_of(s.step(cmd).fired.aim_dir_N);
  EXPECT_NEAR(f.alpha_1_rad, a1, 1e-12);
  EXPECT_NEAR(f.alpha_2_rad, a2, 1e-12);
}

TEST(BeamSteering, FieldOfRegardHoldsAndKeepsTheMirror) {
  const double for_rad = 0.01;
  BeamSteering s({Vec3::UnitX(), 0.0, 0.0, 0.0, 0.0, for_rad});
  const auto inside = s.step(command(s, 0.006, 0.007));  // 9.2 mrad off boresight
  EXPECT_FALSE(inside.fired.hold_fire);
  const auto outside = s.step(command(s, 0.008, 0.007));  // 10.6 mrad
  EXPECT_TRUE(outside.fired.hold_fire);
  EXPECT_TRUE(outside.held_by_field_of_regard);
  EXPECT_NEAR(outside.mirror.alpha_1_rad, 0.006, 1e-12);
  EXPECT_NEAR(outside.mirror.alpha_2_rad, 0.007, 1e-12);
}

TEST(BeamSteering, FieldOfRegardFromTheScenarioHoldsEveryPulseOfARun) {
  // 1e-6 deg about the boresight is a 1.4 µm circle at 80 m: the optimiser's aims (rails and
  // end caps of the CubeSat, centimetres off the line of sight) all fall outside, so every
  // pulse must be held and L must not change.
  const auto scn = scenario::load_scenario(kDir + "cubesat-3u.pbtxt",
      {{"pointing.field_of_regard_deg", "1e-6"}, {"run.pulses", "20"},
       {"optimiser.map_resolution", "32"}, {"optimiser.candidates", "1"},
       {"laser.rays_per_pulse", "1000"}});
  const mission::TargetModel model(scn);
  const auto res = mission::run_inproc(scn, model, mission::stop_rule(scn), 1);
  ASSERT_EQ(res.records.size(), 20u);
  for (const auto& r : res.records) EXPECT_TRUE(r.held);
  EXPECT_EQ(res.summary_inputs.final_L_N_kgm2_s, res.summary_inputs.initial_L_N_kgm2_s);
}

TEST(BeamSteering, BiasShiftsHitsByBiasTimesRange) {
  const double b1 = 800.0 * kUrad, b2 = -500.0 * kUrad;
  const auto scn = scenario::load_scenario(kDir + "dmsp-5d2-f11.pbtxt", plate());
  const mission::TargetModel model(scn);
  mission::BeamSteeringConfig cfg = mission::beam_steering_config(scn);
  BeamSteering ideal(cfg);
  cfg.bias_1_rad = b1;
  cfg.bias_2_rad = b2;
  BeamSteering biased(cfg);
  optimise::AimDecision cmd;
  cmd.hold_fire = false;
  cmd.aim_dir_N = cfg.boresight_N;
  trace::PulseInput in;
  in.laser_position_N_m = scn.laser_position_N_m;
  in.record_hits = true;
  in.aim_dir_N = ideal.step(cmd).fired.aim_dir_N;
  const Vec3 c0 = hit_centroid_B(model.tracer().fire(in));
  in.aim_dir_N = biased.step(cmd).fired.aim_dir_N;
  const Vec3 c1 = hit_centroid_B(model.tracer().fire(in));
  // Small angles: the axis tilts by b2 toward +e1 and by b1 toward −e2 (beam_pose.hpp).
  const Mat3 F = physics::beam_frame_N(cfg.boresight_N);
  const double range = scn.laser_position_N_m.norm();  // plate face at 80 m − 1 mm
  const Vec3 expected = range * (b2 * F.col(0) - b1 * F.col(1));
  EXPECT_NEAR((c1 - c0 - expected).norm(), 0.0, 1e-3 * expected.norm());
  EXPECT_NEAR(expected.norm(), 80.0 * std::hypot(b1, b2), 1e-9);  // 75.5 mm
}

TEST(BeamSteering, DefocusLowersPeakFluenceAsTheCausticSays) {
  const auto focused = scenario::load_scenario(kDir + "dmsp-5d2-f11.pbtxt", plate());
  const physics::BeamCaustic caustic(focused.beam);
  const double zR = caustic.rayleigh_range_m();  // π w0²/(M² λ) = 6.04 m
  const auto defocused = scenario::load_scenario(
      kDir + "dmsp-5d2-f11.pbtxt", plate("pointing.range_error_m", num17(zR)));
  const physics::BeamConfig fired = mission::fired_beam_config(defocused);
  EXPECT_DOUBLE_EQ(fired.focus_distance_m, 80.0 + zR);
  const mission::TargetModel model(focused);
  const trace::AblationTracer defocused_tracer(model.scene(), focused.materials, fired);
  trace::PulseInput in;
  in.laser_position_N_m = focused.laser_position_N_m;
  in.aim_dir_N = Vec3::UnitX();
  const double peak0 = model.tracer().fire(in).peak_fluence_J_cm2;
  const double peak1 = defocused_tracer.fire(in).peak_fluence_J_cm2;
  const double z = 80.0 - 0.001;  // the plate's front face
  // w² grows by 1 + (Δz/z_R)² with Δz = z_R (plus the 1 mm plate offset): peak halves.
  const double w0 = caustic.radius_at_m(z), w1 = physics::BeamCaustic(fired).radius_at_m(z);
  EXPECT_NEAR(peak1 / peak0, (w0 * w0) / (w1 * w1), 1e-6);
  EXPECT_NEAR(peak1 / peak0, 0.5, 1e-3);
  // and the focused peak is the caustic's 2E/(π w²) within the bundle's sampling
  EXPECT_NEAR(peak0, 1e-4 * caustic.peak_fluence_J_m2(z), 0.02 * peak0);
}
