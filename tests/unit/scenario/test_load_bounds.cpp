// Issue 14: every range the cores need is refused at load, with field path, value, unit and
// range; enum numbers, NUL bytes, huge vector components and non-regular files are refused or
// handled; every stop condition ends within the mission-time limit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>

#include "physics/beam.hpp"
#include "physics/ou_process.hpp"
#include "scenario_test_util.hpp"

namespace despin::scenario {
namespace {

using test::error_of;
using ::testing::HasSubstr;

std::string file_error(const std::string& extra_target, const std::string& extra = "") {
  test::TempDir dir;
  const auto path = dir.write("s.pbtxt", test::valid_scenario_text(extra_target) + extra);
  return error_of([&] { load_scenario(path); });
}

TEST(LoadBounds, UnknownEnumNumberInFileRefused) {
  test::TempDir dir;
  std::string text = test::valid_scenario_text(test::kCubeInertiaAndRate, "run { pulses: 10 mode: 5 }");
  const std::string eff = "efficiency_total: 0.2\n";
  text.replace(text.find(eff), eff.size(), "efficiency_total: 0.2 profile { kind: 7 }\n");
  const std::string msg = error_of([&] { load_scenario(dir.write("s.pbtxt", text)); });
  EXPECT_THAT(msg, HasSubstr("s.pbtxt: laser.profile.kind = 7: not a value of ProfileKind; "
                             "allowed: PROFILE_GAUSSIAN, PROFILE_TOP_HAT, PROFILE_SUPER_GAUSSIAN, "
                             "PROFILE_TABULATED"));
  EXPECT_THAT(msg, HasSubstr("s.pbtxt: run.mode = 5: not a value of RunMode; allowed: "
                             "RUN_MODE_INPROC, RUN_MODE_DISTRIBUTED"));
}

TEST(LoadBounds, NulInPathRefused) {
  test::TempDir dir;
  std::string text = test::valid_scenario_text();
  const std::string mesh = "tiny_cube.obj\"";
  text.replace(text.find(mesh), mesh.size(), "tiny_cube.obj\\0.stl\"");
  const std::string msg = error_of([&] { load_scenario(dir.write("s.pbtxt", text)); });
  EXPECT_THAT(msg, HasSubstr("target.mesh_path: contains a NUL byte at offset"));
}

TEST(LoadBounds, FifoScenarioPathRefusedWithoutReading) {
  test::TempDir dir;
  const std::string fifo = dir.path() + "/fifo.pbtxt";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Opening a FIFO with no writer blocks forever: the loader must not open it at all.
  EXPECT_THAT(error_of([&] { load_scenario(fifo); }),
              HasSubstr("fifo.pbtxt: cannot read: not a regular file (a device, FIFO or socket)"));
  EXPECT_THAT(error_of([&] { load_scenario("/dev/zero"); }),
              HasSubstr("/dev/zero: cannot read: not a regular file"));
}

TEST(LoadBounds, HugeQuaternionComponentsRefusedNotOverflowed) {
  const std::string msg =
      file_error("  inertia_B_kgm2 { ixx: 1 iyy: 1 izz: 1 }\n"
                 "  initial_attitude { q_BN { w: 1e300 x: 1e300 } }\n");
  EXPECT_THAT(msg, HasSubstr("target.initial_attitude.q_BN = 1.4142135623730952e+300: "
                             "quaternion norm must be within 1e-6 of 1"));
}

TEST(LoadBounds, HugeAndTinySpinAxisNormalisedWithoutOverflow) {
  for (const char* z : {"1e300", "1e-300"}) {  // squares overflow / underflow
    const auto s = test::load_reference({{"target.spin.axis_B.x", "0"},
                                         {"target.spin.axis_B.y", "0"},
                                         {"target.spin.axis_B.z", z}});
    const Vec3 w = s.initial_state.omega_BN_B;
    EXPECT_NEAR(w.z(), 2.0 * M_PI / 7.6, 1e-12) << z;
    EXPECT_EQ(w.x(), 0.0);
    EXPECT_EQ(s.proto.target().spin().axis_b().z(), 1.0) << z;
  }
}

TEST(LoadBounds, SpinPeriodAgainstPulseRate) {
  // 1 µs at 50 Hz is 2e-5 pulses per revolution; the propagator would take 1e7 steps a pulse.
  EXPECT_THAT(test::reference_error({{"target.spin.period_s", "1e-6"}}),
              HasSubstr("target.spin.period_s = 1e-06 s: allowed range [0.08, 1000000] s (at "
                        "least 4 pulses and at most 1000000000000 rays per spin period at "
                        "laser.rep_rate_hz = 50 Hz, laser.rays_per_pulse = 20000)"));
  EXPECT_THAT(test::reference_error({{"target.spin.period_s", "1e300"}}),
              HasSubstr("target.spin.period_s = 1e+300 s: allowed range [0.08, 1000000] s"));
}

TEST(LoadBounds, AngularVelocityAgainstPulseRate) {
  EXPECT_THAT(file_error("  inertia_B_kgm2 { ixx: 1 iyy: 1 izz: 1 }\n"
                         "  omega_BN_B_rad_s { z: 1e200 }\n"),
              HasSubstr("target.omega_BN_B_rad_s: |omega| = 1e+200 rad/s: allowed 0 (at rest) "
                        "or [6.283185307179587e-06, 78.53981633974483] rad/s (at least 4 pulses"));
}

TEST(LoadBounds, StopConditionsWithinMissionTime) {
  EXPECT_THAT(test::reference_error({{"run.pulses", "18446744073709551615"}}),
              HasSubstr("run.pulses = 18446744073709551615: allowed range [1, 15778800000] "
                        "(the 10-year mission-time limit at laser.rep_rate_hz = 50 Hz)"));
  EXPECT_THAT(test::reference_error({{"run.pulses", "-1"}}),
              HasSubstr("override 'run.pulses=-1': bad value '-1' for field 'run.pulses' of "
                        "type uint64"));
  EXPECT_THAT(test::reference_error({{"run.duration_s", "1e300"}}),
              HasSubstr("run.duration_s = 1e+300 s: allowed range [0.02, 315576000] s (one pulse "
                        "interval at laser.rep_rate_hz = 50 Hz to the 10-year mission-time limit)"));
  // Shorter than one pulse interval: would fire nothing and report zeros with exit 0.
  EXPECT_THAT(test::reference_error({{"run.duration_s", "1e-7"}}),
              HasSubstr("run.duration_s = 1e-07 s: allowed range [0.02, 315576000] s"));
  EXPECT_THAT(test::reference_error({{"run.revolutions", "1e300"}}),
              HasSubstr("run.revolutions = 1e+300: allowed range [0.0026315789473684214, "
                        "41523157.89473684] (one pulse interval at laser.rep_rate_hz = 50 Hz to "
                        "the 10-year mission-time limit, at the initial rate"));
  EXPECT_THAT(test::reference_error({{"run.until_capture", "true"}, {"run.max_duration_s", "1e12"}}),
              HasSubstr("run.max_duration_s = 1000000000000 s: allowed range [0.02, 315576000] s"));
  EXPECT_THAT(test::reference_error({{"run.seed", "18446744073709551616"}}),
              HasSubstr("override 'run.seed=18446744073709551616': bad value "
                        "'18446744073709551616' for field 'run.seed' of type uint64"));
}

TEST(LoadBounds, JitterStepAndSigmasBounded) {
  // A 1 ns OU step at 50 Hz would be 2e7 steps per pulse interval.
  EXPECT_THAT(test::reference_error({{"jitter.time_step_s", "1e-9"}}),
              HasSubstr("jitter.time_step_s = 1e-09 s: allowed range [2e-05, inf) s (at most 1000 "
                        "jitter steps per pulse interval at laser.rep_rate_hz = 50 Hz)"));
  EXPECT_THAT(test::reference_error({{"jitter.angle_1.sigma_urad", "1e300"}}),
              HasSubstr("jitter.angle_1.sigma_urad = 1e+300 urad: allowed range [0, 100000] urad"));
  EXPECT_THAT(test::reference_error({{"target_position.sigma_m", "1e30"}}),
              HasSubstr("target_position.sigma_m = 1e+30 m: allowed range [0, 1000] m"));
  EXPECT_THAT(test::reference_error({{"geometry.laser_position_N_m.x", "-1e300"}}),
              HasSubstr("geometry.laser_position_N_m: distance 1e+300 m: allowed range (0, 100000] m"));
}

TEST(LoadBounds, OptimiserJitterRangesCheckedAtLoad) {
  // Each angle is within its own bound, but together they exceed the optimiser's RMS range.
  EXPECT_THAT(test::reference_error({{"jitter.angle_1.sigma_urad", "1e5"}, {"jitter.angle_2.sigma_urad", "1e5"}}),
              HasSubstr("jitter: pointing RMS 0.1 rad (jitter.angle_1/2.sigma_urad and "
                        "servicer/target_position.sigma_m at the laser distance 80 m): allowed "
                        "[0, 0.1) rad (the optimiser's range)"));
  EXPECT_THAT(test::reference_error({{"target_position.sigma_m", "1000"}}),
              HasSubstr("jitter: pointing RMS 12.5 rad"));
  // A huge erosion multiple overflowed the pixel radius (int) in the map filters.
  EXPECT_THAT(test::reference_error({{"optimiser.erosion_jitter_multiple", "1e300"}}),
              HasSubstr("optimiser.erosion_jitter_multiple = 1e+300: allowed range [0, 10]"));
  EXPECT_THAT(test::reference_error({{"optimiser.lowpass_jitter_multiple", "11"}}),
              HasSubstr("optimiser.lowpass_jitter_multiple = 11: allowed range [0, 10]"));
}

TEST(LoadBounds, BeamRangesAreTheBeamCoresRanges) {
  // Named after the scenario field, not after BeamConfig.
  EXPECT_THAT(test::reference_error({{"laser.waist_radius_mm", "20000"}}),
              HasSubstr("laser.waist_radius_mm = 20000 mm: allowed range (0, 10000] mm"));
  EXPECT_THAT(test::reference_error({{"laser.aperture_radius_mm", "2e5"}}),
              HasSubstr("laser.aperture_radius_mm = 200000 mm: allowed range (0, 100000] mm"));
}

// What load accepts at its bounds, the cores accept: check and run agree.
TEST(LoadBounds, ValuesAtTheBoundsBuildTheCores) {
  const auto s = test::load_reference({{"laser.waist_radius_mm", "10000"},
                                       {"laser.aperture_radius_mm", "100000"},
                                       {"laser.focus_distance_m", "1e6"},
                                       {"laser.m2", "100"},
                                       {"laser.wavelength_nm", "20000"},
                                       {"laser.pulse_length_ns", "1e6"},
                                       {"laser.pulse_energy_J", "1000"},
                                       {"jitter.angle_1.sigma_urad", "1e5"},
                                       {"jitter.time_step_s", "2e-5"},
                                       {"geometry.laser_position_N_m.x", "-1e5"},
                                       {"target_position.sigma_m", "1000"}});
  EXPECT_NO_THROW(physics::validate(s.beam));
  EXPECT_NO_THROW(physics::OuProcess(s.jitter_1, 1, 0));
  EXPECT_NO_THROW(physics::OuProcess(s.target_position, 1, 0));
}

// The merit expression is compiled and test-evaluated at load (check refuses what run would).
TEST(LoadBounds, MeritExpressionCheckedAtLoad) {
  EXPECT_THAT(test::reference_error({{"optimiser.merit_expression", "foo + 1"}}),
              HasSubstr("dmsp-5d2-f11.pbtxt: optimiser.merit_expression: Unexpected token \"foo\" "
                        "found at position 0:\n  foo + 1\n  ^"));
  EXPECT_THAT(test::reference_error({{"optimiser.merit_expression", "Lz = 1"}}),
              HasSubstr("optimiser.merit_expression: assignment is not allowed"));
  EXPECT_THAT(test::reference_error({{"optimiser.merit_expression", "0/0"}}),
              HasSubstr("optimiser.merit_expression: evaluates to nan at Lx=-0.01"));
}

}  // namespace
}  // namespace despin::scenario
