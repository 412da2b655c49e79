#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "optimise/merit_expression.hpp"

namespace despin::optimise {
namespace {

MeritVariables sample() {
  MeritVariables v;
  v.Lx = 3.25e-6;
  v.Ly = -1.5e-6;
  v.Lz = -7.125e-6;
  v.L = 8.0e-6;
  v.E = 0.42;
  v.cos_i = 0.875;
  v.phi = 6.5;
  v.wx = 0.01;
  v.wy = -0.02;
  v.wz = 0.8267;
  return v;
}

TEST(MeritExpression, Fom1AndFom2EvaluateThePaperFormulas) {
  const MeritVariables v = sample();
  // Eqs. 12 and 13 written out; x^2 is x·x (correctly rounded), so equality is exact.
  EXPECT_EQ(MeritExpression(kFom1).evaluate(v), v.Lz + v.Lx * v.Lx + v.Ly * v.Ly);
  EXPECT_EQ(MeritExpression(kFom2).evaluate(v),
            1e-3 * v.Lz + 1e5 * (v.Lx * v.Lx + v.Ly * v.Ly));
}

TEST(MeritExpression, EveryVariableIsBoundToItsField) {
  const MeritVariables v = sample();
  const std::pair<const char*, double> cases[] = {
      {"Lx", v.Lx}, {"Ly", v.Ly},       {"Lz", v.Lz},   {"L", v.L},   {"E", v.E},
      {"cos_i", v.cos_i}, {"phi", v.phi}, {"wx", v.wx}, {"wy", v.wy}, {"wz", v.wz}};
  for (const auto& [name, value] : cases) {
    EXPECT_EQ(MeritExpression(name).evaluate(v), value) << name;
  }
  // Rate-aware merit, e.g. ΔL against the spin direction.
  EXPECT_EQ(MeritExpression("Lx*wx + Ly*wy + Lz*wz").evaluate(v),
            v.Lx * v.wx + v.Ly * v.wy + v.Lz * v.wz);
}

TEST(MeritExpression, EvaluateManyMatchesEvaluate) {
  MeritExpression e(kFom2);
  MeritVariables in[3] = {sample(), sample(), sample()};
  in[1].Lx = -2e-5;
  in[2].Lz = 4e-6;
  double out[3];
  e.evaluate_many(in, out, 3);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(out[k], e.evaluate(in[k]));
}

std::string error_of(const std::string& expr) {
  try {
    MeritExpression e(expr);
  } catch (const std::invalid_argument& x) {
    return x.what();
  }
  return "";
}

TEST(MeritExpression, BadSyntaxThrowsWithThePosition) {
  const std::string msg = error_of("Lz + * 2");
  ASSERT_FALSE(msg.empty());
  EXPECT_EQ(msg.rfind("merit expression: ", 0), 0u) << msg;
  EXPECT_NE(msg.find("at position 5:"), std::string::npos) << msg;
  // The caret sits under the '*' (5 spaces after the two-space indent).
  EXPECT_NE(msg.find("\n  Lz + * 2\n       ^"), std::string::npos) << msg;
}

TEST(MeritExpression, UnknownVariableThrowsNamingIt) {
  const std::string msg = error_of("foo + 1");
  ASSERT_FALSE(msg.empty());
  EXPECT_NE(msg.find("foo"), std::string::npos) << msg;
  EXPECT_NE(msg.find("at position 0:"), std::string::npos) << msg;
}

TEST(MeritExpression, EmptyAndMultiResultExpressionsAreRefused) {
  EXPECT_NE(error_of("  ").find("empty"), std::string::npos);
  EXPECT_NE(error_of("Lz, Lx").find("at position 2:"), std::string::npos);
  EXPECT_NE(error_of("(Lz").find("merit expression: "), std::string::npos);
}

TEST(MeritExpression, AssignmentsAreRefused) {
  // muParser would run "Lz = 1" as a statement and return the constant 1 on every pixel.
  EXPECT_EQ(error_of("Lz = 1"),
            "merit expression: assignment is not allowed (a merit is a formula of the variables) "
            "at position 3:\n  Lz = 1\n     ^");
  EXPECT_NE(error_of("Lx += 2").find("assignment is not allowed"), std::string::npos);
  EXPECT_NE(error_of("Lx += 2").find("at position 3:"), std::string::npos);
  // Comparisons are not assignments.
  EXPECT_EQ(error_of("(Lz <= 0) * Lz + (Lz >= 0) * 2 * Lz + (Lz == 0) + (Lz != 1)"), "");
}

TEST(MeritExpression, NanOrInfiniteMeritsAreRefusedAtConstruction) {
  // 0/0 on the all-zero point the optimiser evaluates when it decides to hold fire.
  EXPECT_EQ(error_of("Lz / L"),
            "merit expression: evaluates to nan at Lx=0, Ly=0, Lz=0, L=0, E=0, cos_i=0, phi=0, "
            "wx=-10, wy=-10, wz=-10 (tested at the low, zero and high end of each variable's "
            "range; a merit must be a finite number):\n  Lz / L");
  EXPECT_NE(error_of("sqrt(Lz)").find("evaluates to nan at Lx=-0.01, Ly=-0.01, Lz=-0.01"),
            std::string::npos) << error_of("sqrt(Lz)");
  EXPECT_NE(error_of("1 / E").find("evaluates to inf at"), std::string::npos);
  EXPECT_NE(error_of("exp(E)").find("evaluates to inf at"), std::string::npos);
  EXPECT_EQ(error_of("sqrt(-1)").rfind("merit expression: evaluates to nan at ", 0), 0u);
  // The paper's merits and bounded formulas pass.
  EXPECT_EQ(error_of(kFom1), "");
  EXPECT_EQ(error_of(kFom2), "");
  EXPECT_EQ(error_of("Lz / (L + 1e-12) - 1e-3 * E * cos_i"), "");
}

}  // namespace
}  // namespace despin::optimise
