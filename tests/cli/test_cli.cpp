// The front door as a user meets it: the paper's §3 numbers from `despin laser-budget --json`,
// one clear message and a non-zero exit for bad input, and physically closed pulse output.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "run_despin.hpp"

namespace {

using despin_cli_test::despin;
using despin_cli_test::Result;

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";

}  // namespace

TEST(LaserBudgetCli, DefaultsReproduceThePapersSection3Within2Percent) {
  const Result r = despin("laser-budget --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["spot_radius_threshold_normal_mm"].get<double>(), 2.95, 0.02 * 2.95);
  EXPECT_NEAR(j["spot_radius_threshold_incidence_mm"].get<double>(), 2.08, 0.02 * 2.08);
  EXPECT_NEAR(j["waist_for_fluence_mm"].get<double>(), 1.43, 0.02 * 1.43);
  EXPECT_NEAR(j["divergence_mrad"].get<double>(), 0.237, 0.02 * 0.237);
  // "≈ 40 mm aperture radius at 80 m with M² = 2": w0·√(1 + (d/z_R)²) = 37.8 mm.
  EXPECT_GE(j["aperture_beam_radius_mm"].get<double>(), 37.0);
  EXPECT_LE(j["aperture_beam_radius_mm"].get<double>(), 40.8);
  // Peak fluence 2E/(πw0²) at the waist that gives 6.5 J/cm² average: twice that.
  EXPECT_NEAR(j["peak_fluence_J_cm2"].get<double>(), 2 * 6.5, 0.02 * 13.0);
  EXPECT_TRUE(j.contains("rayleigh_range_m"));
}

TEST(LaserBudgetCli, FlagsChangeTheInputs) {
  // Eq. 3 scales with √E: four times the energy doubles the spot radius.
  const auto a = nlohmann::json::parse(despin("laser-budget --json").out);
  const auto b = nlohmann::json::parse(despin("laser-budget --json --pulse-energy-J 1.68").out);
  EXPECT_NEAR(b["spot_radius_threshold_normal_mm"].get<double>() / a["spot_radius_threshold_normal_mm"].get<double>(),
              2.0, 1e-9);
}

TEST(CheckCli, ReferenceScenarioIsValidAndResolved) {
  const Result r = despin("check " + kDmsp);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("OK (hash "), std::string::npos);
  EXPECT_NE(r.out.find("rep_rate_hz: 50"), std::string::npos);
}

TEST(CheckCli, BadOverrideGivesOneMessageNamingFieldValueAndRange) {
  const Result r = despin("check " + kDmsp + " --set laser.rep_rate_hz=0");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("laser.rep_rate_hz"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0"), std::string::npos);
  const Result m2 = despin("check " + kDmsp + " --set laser.m2=0.5");
  EXPECT_EQ(m2.status, 1);
  EXPECT_NE(m2.out.find("laser.m2"), std::string::npos) << m2.out;
}

TEST(CheckCli, MissingFileAndBadFlagsExitNonZero) {
  const Result r = despin("check /nonexistent/scenario.pbtxt");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("/nonexistent/scenario.pbtxt"), std::string::npos) << r.out;
  EXPECT_EQ(despin("no-such-command").status, 2);
  EXPECT_EQ(despin("pulse " + kDmsp + " --aim-body 1,2").status, 2);
}

TEST(PulseCli, EnergyClosesAndTorqueIsLeverArmTimesImpulse) {
  // Beam centre on the front face (x = −0.7 m) at z = 1 m: Δp ∥ +x, so ΔL = r × Δp = (0, z Δp, −y Δp).
  const Result r = despin("pulse " + kDmsp + " --aim-body -0.7,0,1.0 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const double fired = j["energy_fired_J"], on = j["energy_on_target_J"], res = j["energy_restricted_J"],
               miss = j["energy_missed_J"], clip = j["energy_clipped_J"];
  EXPECT_NEAR(fired, 0.42, 1e-12);
  EXPECT_NEAR(on + res + miss + clip, fired, 1e-12);
  const double px = j["delta_p_B_Ns"][0];
  EXPECT_GT(px, 0.0);
  // c_m ≤ 23 µN s/J (the aluminium peak): |Δp| ≤ c_m,peak · E.
  EXPECT_LE(px, 23e-6 * 0.42 * (1 + 1e-9));
  EXPECT_NEAR(j["delta_L_B_kgm2_s"][1].get<double>(), 1.0 * px, 0.02 * px);  // spot spread on a flat face
}
