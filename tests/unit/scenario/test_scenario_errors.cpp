// Each class of bad input gives its own precise message; several are reported together;
// nothing is half-applied.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "scenario_test_util.hpp"

namespace despin::scenario {
namespace {

using test::error_of;
using ::testing::HasSubstr;

std::string abs_data(const std::string& name) {
  return std::filesystem::path(test::data(name)).lexically_normal().string();
}

TEST(ScenarioErrors, SyntaxErrorHasFileLineColumn) {
  const std::string msg = error_of([] { load_scenario(test::data("syntax_error.pbtxt")); });
  // Line 6 is '  mass_kg 10': the parser wants ':' where the value starts (column 11).
  EXPECT_THAT(msg, HasSubstr(abs_data("syntax_error.pbtxt") + ":6:11: "));
  EXPECT_THAT(msg, HasSubstr("\":\""));
}

TEST(ScenarioErrors, UnknownFieldNamed) {
  const std::string msg = error_of([] { load_scenario(test::data("unknown_field.pbtxt")); });
  EXPECT_THAT(msg, HasSubstr(abs_data("unknown_field.pbtxt") + ":5:3: "));
  EXPECT_THAT(msg, HasSubstr("pulse_energy_mJ"));
  EXPECT_THAT(msg, HasSubstr("despin.scenario.Laser"));
}

TEST(ScenarioErrors, MissingFileNamed) {
  const std::string msg = error_of([] { load_scenario(test::data("no_such_scenario.pbtxt")); });
  EXPECT_THAT(msg, HasSubstr(abs_data("no_such_scenario.pbtxt") + ": cannot read"));
}

TEST(ScenarioErrors, NegativeEnergy) {
  EXPECT_THAT(test::reference_error({{"laser.pulse_energy_J", "-0.42"}}),
              HasSubstr("dmsp-5d2-f11.pbtxt: laser.pulse_energy_J = -0.42 J: allowed range (0, 1000] J"));
}

TEST(ScenarioErrors, ZeroRepRate) {
  const std::string msg = test::reference_error({{"laser.rep_rate_hz", "0"}});
  EXPECT_THAT(msg, HasSubstr("laser.rep_rate_hz = 0 Hz: allowed range (0, 100000] Hz"));
  // The derived default (time step 1/rep) is not filled from an invalid rate, so the zero
  // rate is the only problem reported.
  EXPECT_EQ(std::count(msg.begin(), msg.end(), '\n'), 0) << msg;
}

TEST(ScenarioErrors, NanAndInfinityRejectedEverywhere) {
  EXPECT_THAT(test::reference_error({{"laser.waist_radius_mm", "nan"}}),
              HasSubstr("laser.waist_radius_mm = nan mm: must be a finite number"));
  EXPECT_THAT(test::reference_error({{"geometry.laser_position_N_m.y", "inf"}}),
              HasSubstr("geometry.laser_position_N_m.y = inf m: must be a finite number"));
  EXPECT_THAT(test::reference_error({{"target.center_of_mass_B_m.z", "-inf"}}),
              HasSubstr("target.center_of_mass_B_m.z = -inf m: must be a finite number"));
  // NaN written in the file itself (text format accepts 'nan').
  test::TempDir dir;
  const auto path = dir.write("nan.pbtxt", test::valid_scenario_text(
                                               "  inertia_B_kgm2 { ixx: 1 iyy: nan izz: 1 }\n"));
  const std::string msg = error_of([&] { load_scenario(path); });
  EXPECT_THAT(msg, HasSubstr("target.inertia_B_kgm2.iyy = nan kg m^2: must be a finite number"));
  EXPECT_EQ(std::count(msg.begin(), msg.end(), '\n'), 0) << "NaN reported once:\n" << msg;
}

TEST(ScenarioErrors, M2BelowOne) {
  EXPECT_THAT(test::reference_error({{"laser.m2", "0.99"}}),
              HasSubstr("laser.m2 = 0.99: allowed range [1, 100]"));
}

TEST(ScenarioErrors, FocusBehindAperture) {
  EXPECT_THAT(test::reference_error({{"laser.focus_distance_m", "-5"}}),
              HasSubstr("laser.focus_distance_m = -5 m: allowed range (0, 1000000] m (focus behind the aperture"));
  EXPECT_THAT(test::reference_error({{"laser.focus_distance_m", "0"}}), HasSubstr("focus behind the aperture"));
}

TEST(ScenarioErrors, LaserRangeBoundaries) {
  // Inclusive/exclusive ends exactly as documented.
  EXPECT_NO_THROW(test::load_reference({{"laser.wavelength_nm", "100"}}));
  EXPECT_NO_THROW(test::load_reference({{"laser.wavelength_nm", "20000"}}));
  EXPECT_THAT(test::reference_error({{"laser.wavelength_nm", "99.9"}}),
              HasSubstr("laser.wavelength_nm = 99.9 nm: allowed range [100, 20000] nm"));
  EXPECT_NO_THROW(test::load_reference({{"laser.rays_per_pulse", "100"}}));
  EXPECT_THAT(test::reference_error({{"laser.rays_per_pulse", "99"}}),
              HasSubstr("laser.rays_per_pulse = 99: allowed range [100, 10000000]"));
  EXPECT_THAT(test::reference_error({{"laser.rays_per_pulse", "10000001"}}),
              HasSubstr("laser.rays_per_pulse = 10000001"));
  EXPECT_NO_THROW(test::load_reference({{"laser.efficiency_total", "1"}}));
  EXPECT_THAT(test::reference_error({{"laser.efficiency_total", "1.001"}}),
              HasSubstr("laser.efficiency_total = 1.001: allowed range (0, 1]"));
  EXPECT_NO_THROW(test::load_reference({{"laser.pulse_energy_J", "1000"}}));
  EXPECT_THAT(test::reference_error({{"laser.pulse_energy_J", "1000.5"}}), HasSubstr("(0, 1000] J"));
  EXPECT_THAT(test::reference_error({{"laser.pulse_length_ns", "0"}}),
              HasSubstr("laser.pulse_length_ns = 0 ns: allowed range (0, 1000000] ns"));
  EXPECT_THAT(test::reference_error({{"laser.waist_radius_mm", "0"}}), HasSubstr("laser.waist_radius_mm = 0 mm"));
  EXPECT_THAT(test::reference_error({{"laser.aperture_radius_mm", "-1"}}),
              HasSubstr("laser.aperture_radius_mm = -1 mm"));
}

TEST(ScenarioErrors, MissingMeshNamesResolvedPath) {
  const std::string msg = test::reference_error({{"target.mesh_path", "missing/nowhere.obj"}});
  const std::string resolved = std::filesystem::path(test::source("deploy/scenarios/missing/nowhere.obj"))
                                   .lexically_normal()
                                   .string();
  EXPECT_THAT(msg, HasSubstr("target.mesh_path = '" + resolved + "': file not found"));
}

TEST(ScenarioErrors, UnknownMaterialListsKnownOnes) {
  const std::string msg = test::reference_error({{"target.default_material", "unobtainium"}});
  EXPECT_THAT(msg, HasSubstr("target.default_material = 'unobtainium': unknown material"));
  EXPECT_THAT(msg, HasSubstr("aluminium, aluminium_tabulated, solar_cell"));

  test::TempDir dir;
  const auto path = dir.write(
      "map.pbtxt",
      test::valid_scenario_text(std::string(test::kCubeInertiaAndRate) +
                                "  material_map { mesh_material: \"hull\" library_material: \"steel\" }\n"));
  EXPECT_THAT(error_of([&] { load_scenario(path); }),
              HasSubstr("target.material_map[0].library_material = 'steel': unknown material"));
}

TEST(ScenarioErrors, MissingOrBrokenMaterialLibrary) {
  EXPECT_THAT(test::reference_error({{"material_library_path", "nope.pbtxt"}}),
              HasSubstr("material_library_path = '" +
                        std::filesystem::path(test::source("deploy/scenarios/nope.pbtxt")).string() +
                        "': file not found"));
  test::TempDir dir;
  const auto lib = dir.write("lib.pbtxt", "material {\n  name: \"x\"\n  colour: 3\n}\n");
  const std::string msg = test::reference_error({{"material_library_path", lib}});
  EXPECT_THAT(msg, HasSubstr(lib + ":3:3: "));
  EXPECT_THAT(msg, HasSubstr("colour"));
}

TEST(ScenarioErrors, TargetPhysicsChecks) {
  EXPECT_THAT(test::reference_error({{"target.mass_kg", "0"}}),
              HasSubstr("target.mass_kg = 0 kg: allowed range (0, inf) kg"));
  EXPECT_THAT(test::reference_error({{"target.inertia_B_kgm2.izz", "-1"}}),
              HasSubstr("must be symmetric positive definite"));
  // 1500 + 1700 < 3300: no real body has these principal moments.
  EXPECT_THAT(test::reference_error({{"target.inertia_B_kgm2.izz", "3300"}}),
              HasSubstr("violate the triangle inequality"));
  EXPECT_NO_THROW(test::load_reference({{"target.inertia_B_kgm2.izz", "3200"}}));  // flat plate
  EXPECT_THAT(test::reference_error({{"target.spin.period_s", "0"}}),
              HasSubstr("target.spin.period_s = 0 s: allowed range (0, inf) s"));
  EXPECT_THAT(test::reference_error({{"target.spin.axis_B.z", "0"}}), HasSubstr("spin axis must be non-zero"));
  EXPECT_THAT(test::reference_error({{"target.initial_attitude.q_BN.w", "0.9"}}),
              HasSubstr("target.initial_attitude.q_BN = 0.9: quaternion norm must be within 1e-6 of 1"));
  EXPECT_THAT(test::reference_error({{"target.name", ""}}), HasSubstr("target.name: empty"));
}

TEST(ScenarioErrors, JitterOptimiserRunChecks) {
  EXPECT_THAT(test::reference_error({{"jitter.angle_2.sigma_urad", "-1"}}),
              HasSubstr("jitter.angle_2.sigma_urad = -1 urad: allowed range [0, 100000] urad"));
  EXPECT_THAT(test::reference_error({{"jitter.angle_1.tau_s", "0"}}), HasSubstr("jitter.angle_1.tau_s = 0 s"));
  EXPECT_THAT(test::reference_error({{"jitter.time_step_s", "0"}}), HasSubstr("jitter.time_step_s = 0 s"));
  EXPECT_THAT(test::reference_error({{"target_position.tau_s", "-2"}}), HasSubstr("target_position.tau_s = -2 s"));
  EXPECT_THAT(test::reference_error({{"optimiser.map_resolution", "15"}}),
              HasSubstr("optimiser.map_resolution = 15: allowed range [16, 1024]"));
  EXPECT_NO_THROW(test::load_reference({{"optimiser.map_resolution", "1024"}}));
  EXPECT_THAT(test::reference_error({{"optimiser.candidates", "65"}}),
              HasSubstr("optimiser.candidates = 65: allowed range [1, 64]"));
  EXPECT_THAT(test::reference_error({{"optimiser.merit_expression", "  "}}),
              HasSubstr("optimiser.merit_expression: empty"));
  EXPECT_THAT(test::reference_error({{"run.revolutions", "0"}}), HasSubstr("run.revolutions = 0: allowed range (0, inf)"));
  EXPECT_THAT(test::reference_error({{"run.pulses", "0"}}), HasSubstr("run.pulses = 0"));
  EXPECT_THAT(test::reference_error({{"run.duration_s", "-1"}}), HasSubstr("run.duration_s = -1 s"));
  EXPECT_THAT(test::reference_error({{"run.until_capture", "false"}}), HasSubstr("run.until_capture = false"));
  EXPECT_THAT(test::reference_error({{"run.capture_rate_deg_s", "0"}}),
              HasSubstr("run.capture_rate_deg_s = 0 deg/s"));
  EXPECT_THAT(test::reference_error({{"run.time_scale", "0"}}), HasSubstr("run.time_scale = 0: allowed range (0, 1000000]"));
}

TEST(ScenarioErrors, AlarmLimitsOutOfRange) {
  EXPECT_THAT(test::reference_error({{"alarms.transverse_rate_deg_s", "-0.5"}}),
              HasSubstr("alarms.transverse_rate_deg_s = -0.5 deg/s: allowed range [0, 360] deg/s"));
  EXPECT_THAT(test::reference_error({{"alarms.silent_heartbeats", "0.5"}}),
              HasSubstr("alarms.silent_heartbeats = 0.5: allowed range [1, 1000]"));
  EXPECT_THAT(test::reference_error({{"alarms.deadline_misses", "2000000000"}}),
              HasSubstr("alarms.deadline_misses = 2000000000: allowed range [0, 1000000000] (misses per service in a run)"));
  EXPECT_THAT(test::reference_error({{"alarms.omega_rising_deg_s", "400"}}),
              HasSubstr("alarms.omega_rising_deg_s = 400 deg/s: allowed range [0, 360] deg/s"));
  EXPECT_NO_THROW(test::load_reference({{"alarms.silent_heartbeats", "1"}, {"alarms.transverse_rate_deg_s", "0"}}));
}

TEST(ScenarioErrors, StopConditionRequired) {
  test::TempDir dir;
  const auto path = dir.write("nostop.pbtxt", test::valid_scenario_text(test::kCubeInertiaAndRate, ""));
  EXPECT_THAT(error_of([&] { load_scenario(path); }), HasSubstr("run: no stop condition"));
  // Revolutions need a spinning target.
  const auto rest = dir.write(
      "rest.pbtxt", test::valid_scenario_text("  inertia_B_kgm2 { ixx: 1 iyy: 1 izz: 1 }\n",
                                              "run { revolutions: 1 }"));
  EXPECT_THAT(error_of([&] { load_scenario(rest); }),
              HasSubstr("run.revolutions = 1: needs a spinning target"));
}

TEST(ScenarioErrors, SeveralErrorsReportedTogether) {
  try {
    load_scenario(test::data("several_errors.pbtxt"));
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    const std::string file = abs_data("several_errors.pbtxt");
    const std::string msg = e.what();
    ASSERT_EQ(e.problems().size(), 5u) << msg;
    EXPECT_EQ(std::count(msg.begin(), msg.end(), '\n'), 4) << "one problem per line";
    for (const auto& p : e.problems()) EXPECT_EQ(p.rfind(file + ": ", 0), 0u) << p;
    EXPECT_THAT(msg, HasSubstr("no_such_mesh.obj': file not found"));
    EXPECT_THAT(msg, HasSubstr("target.mass_kg = -1 kg"));
    EXPECT_THAT(msg, HasSubstr("laser.rep_rate_hz = 0 Hz"));
    EXPECT_THAT(msg, HasSubstr("laser.m2 = 0.5"));
    EXPECT_THAT(msg, HasSubstr("'unobtainium': unknown material"));
  }
}

TEST(ScenarioErrors, NothingHalfApplied) {
  LoadedScenario s = test::load_reference();
  const std::string hash = s.hash;
  // A valid override together with an invalid value: the load fails as a whole.
  EXPECT_THROW(s = test::load_reference({{"laser.rep_rate_hz", "100"}, {"laser.m2", "0"}}),
               ScenarioError);
  EXPECT_EQ(s.rep_rate_hz, 50.0);
  EXPECT_EQ(s.hash, hash);
}

}  // namespace
}  // namespace despin::scenario
