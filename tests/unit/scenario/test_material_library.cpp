// deploy/materials.pbtxt through the physics coupling models, and library validation.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "physics/coupling.hpp"
#include "scenario/text_file.hpp"
#include "scenario_test_util.hpp"

namespace despin::scenario {
namespace {

using test::error_of;
using ::testing::HasSubstr;

const physics::PulseSpec kReferencePulse{1064e-9, 8e-9};

MaterialLibrary library_proto() {
  Problems problems(test::materials_path());
  std::string text;
  MaterialLibrary proto;
  EXPECT_TRUE(read_text_file(test::materials_path(), text, problems) &&
              parse_text_format(text, proto, problems))
      << (problems.empty() ? "" : problems.list().front());
  return proto;
}

TEST(ScenarioMaterialLibrary, AluminiumPeakIs23MicroNewtonSecondsPerJoule) {
  const auto lib = load_material_library(test::materials_path());
  const auto& al = lib.at("aluminium");
  EXPECT_TRUE(al.irradiable);
  const double peak = al.coupling->cm_Ns_J(6.5, kReferencePulse);
  EXPECT_NEAR(peak / 23e-6, 1.0, 1e-6);
  // The peak sits at 6.5 J/cm²: a = c·x²/(Φ_pk − c·x), x = Φ_pk − Φ_th (docs/physics.md) ≈ 3.70.
  const auto* fit = dynamic_cast<const physics::PaperFitCoupling*>(al.coupling.get());
  ASSERT_NE(fit, nullptr);
  const double x = 6.5 - 1.54;
  EXPECT_NEAR(fit->params().a_J_cm2, 0.56 * x * x / (6.5 - 0.56 * x), 1e-12);
  EXPECT_NEAR(fit->params().a_J_cm2, 3.70, 0.005);
  EXPECT_LT(al.coupling->cm_Ns_J(6.4, kReferencePulse), peak);
  EXPECT_LT(al.coupling->cm_Ns_J(6.6, kReferencePulse), peak);
  EXPECT_EQ(al.coupling->threshold_J_cm2(), 1.54);
  EXPECT_EQ(al.coupling->cm_Ns_J(1.54, kReferencePulse), 0.0);  // no ablation at threshold
}

TEST(ScenarioMaterialLibrary, TabulatedAluminiumMatchesTheFit) {
  const auto lib = load_material_library(test::materials_path());
  const auto& fit = *lib.at("aluminium").coupling;
  const auto& tab = *lib.at("aluminium_tabulated").coupling;
  // At the nodes the table holds the fit to its 7 printed digits.
  const MaterialLibrary proto = library_proto();
  int nodes = 0;
  for (const auto& e : proto.material()) {
    if (e.name() != "aluminium_tabulated") continue;
    for (const auto& p : e.tabulated().point()) {
      EXPECT_NEAR(tab.cm_Ns_J(p.fluence_j_cm2(), kReferencePulse) /
                      fit.cm_Ns_J(p.fluence_j_cm2(), kReferencePulse),
                  1.0, 1e-6)
          << "at " << p.fluence_j_cm2() << " J/cm^2";
      ++nodes;
    }
  }
  EXPECT_GE(nodes, 20);
  // Between nodes near the peak the fit is flat, so linear interpolation is within 0.5 %.
  for (double phi = 4.0; phi <= 20.0; phi += 0.25)
    EXPECT_NEAR(tab.cm_Ns_J(phi, kReferencePulse) / fit.cm_Ns_J(phi, kReferencePulse), 1.0, 5e-3)
        << "at " << phi << " J/cm^2";
}

TEST(ScenarioMaterialLibrary, RestrictedMaterialsStillAblate) {
  const auto lib = load_material_library(test::materials_path());
  EXPECT_EQ(lib.names(), (std::vector<std::string>{"aluminium", "aluminium_tabulated", "solar_cell",
                                                   "mli_kapton", "thruster", "edge"}));
  for (const char* name : {"solar_cell", "mli_kapton", "thruster", "edge"}) {
    const auto& m = lib.at(name);
    EXPECT_FALSE(m.irradiable) << name;
    ASSERT_NE(m.coupling, nullptr) << name;
    const double th = m.coupling->threshold_J_cm2();
    EXPECT_GT(th, 0.0) << name;
    EXPECT_EQ(m.coupling->cm_Ns_J(th, kReferencePulse), 0.0) << name;
    EXPECT_GT(m.coupling->cm_Ns_J(3.0 * th, kReferencePulse), 0.0) << name;
    EXPECT_THAT(m.provenance, HasSubstr("(estimate)")) << name;
  }
  // Thruster and edge copy aluminium's coupling: identical c_m at any fluence.
  for (double phi : {2.0, 6.5, 30.0})
    EXPECT_EQ(lib.at("thruster").coupling->cm_Ns_J(phi, kReferencePulse),
              lib.at("aluminium").coupling->cm_Ns_J(phi, kReferencePulse));
}

TEST(ScenarioMaterialLibrary, EveryNumberHasProvenance) {
  const MaterialLibrary proto = library_proto();
  ASSERT_GT(proto.material_size(), 0);
  for (const auto& e : proto.material()) {
    EXPECT_THAT(fields_without_provenance(e), ::testing::IsEmpty()) << e.name();
  }
  // The check itself finds an unsourced number.
  MaterialEntry e = proto.material(0);
  e.mutable_paper_fit()->set_c(0.5);
  auto* prov = e.mutable_provenance();
  for (int i = prov->size() - 1; i >= 0; --i)
    if (prov->Get(i).field() == "c") prov->DeleteSubrange(i, 1);
  EXPECT_EQ(fields_without_provenance(e), std::vector<std::string>{"c"});
}

TEST(ScenarioMaterialLibrary, ValidationReportsEveryProblemWithItsPath) {
  test::TempDir dir;
  const auto path = dir.write("lib.pbtxt", R"(
material { name: "a" paper_fit { threshold_J_cm2: 1.5 peak_fluence_J_cm2: 1.0 c: 0.56 atomic_mass_u: 27 b: 1e-6 } }
material { name: "a" tabulated { threshold_J_cm2: 1 point { fluence_J_cm2: 2 cm_Ns_J: 1e-5 } point { fluence_J_cm2: 2 cm_Ns_J: 2e-5 } } }
material { name: "bare" }
material { name: "neg" paper_fit { threshold_J_cm2: -1 a_J_cm2: 3 c: 2 atomic_mass_u: 27 peak { fluence_J_cm2: 6.5 cm_Ns_J: 2e-5 wavelength_nm: 1064 pulse_length_ns: 8 } } }
)");
  try {
    load_material_library(path);
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    EXPECT_THAT(msg, HasSubstr(path + ": material[a].paper_fit.peak_fluence_J_cm2 = 1 J/cm^2: must exceed threshold_J_cm2 = 1.5 J/cm^2"));
    EXPECT_THAT(msg, HasSubstr("material[a].name: duplicate material name 'a'"));
    EXPECT_THAT(msg, HasSubstr("material[a].tabulated.point[1].fluence_J_cm2 = 2 J/cm^2: fluence must be strictly increasing"));
    EXPECT_THAT(msg, HasSubstr("material[bare]: no coupling model"));
    EXPECT_THAT(msg, HasSubstr("material[neg].paper_fit.threshold_J_cm2 = -1 J/cm^2: allowed range (0, 10000] J/cm^2"));
    EXPECT_THAT(msg, HasSubstr("material[neg].paper_fit.c = 2: allowed range [0, 1]"));
    EXPECT_EQ(e.problems().size(), 6u) << msg;
  }
}

TEST(ScenarioMaterialLibrary, SyntaxErrorLocated) {
  test::TempDir dir;
  const auto path = dir.write("lib.pbtxt", "material {\n  name: \"x\"\n  irradiable: maybe\n}\n");
  const std::string msg = error_of([&] { load_material_library(path); });
  EXPECT_THAT(msg, HasSubstr(path + ":3:15: "));
  EXPECT_THAT(msg, HasSubstr("maybe"));
}

}  // namespace
}  // namespace despin::scenario
