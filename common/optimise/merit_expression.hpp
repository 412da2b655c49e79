// Merit expressions (paper §4.2, Eqs. 9, 12, 13): a user formula over the per-pulse results a
// pulse aimed at one spot would produce, parsed by muParser. Lower merit = better aim.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace despin::optimise {

// Variables a merit expression may use. Units are SI, per pulse.
struct MeritVariables {
  double Lx = 0.0, Ly = 0.0, Lz = 0.0;  // ΔL_B, body frame [kg m²/s]
  double L = 0.0;                       // |ΔL_B| [kg m²/s]
  double E = 0.0;                       // energy on target [J]
  double cos_i = 0.0;                   // cosine of the incidence angle
  double phi = 0.0;                     // surface fluence Φ_S [J/cm²]
  double wx = 0.0, wy = 0.0, wz = 0.0;  // current body rates ω_BN_B [rad/s]
};

// The paper's figures of merit, Eqs. 12 and 13. The paper does not state the units of its
// L terms. With SI per-pulse ΔL (|ΔL| ~ 1e-6..1e-5 kg m²/s for 0.42 J at c_m ~ 2e-5 N s/J
// on a metre-sized target), FOM_1's square terms are ~1e-10 against L_z ~ 1e-6, so FOM_1 is
// in effect "minimise L_z", and FOM_2's 1e5·(L_x² + L_y²) outweighs its 1e-3·L_z unless
// |L_x|, |L_y| ≲ 1e-4·√|L_z|: it strongly penalises transverse impulse. That reproduces the
// paper's relative weighting qualitatively (§5.2), not its absolute numbers.
inline constexpr const char* kFom1 = "Lz + Lx^2 + Ly^2";
inline constexpr const char* kFom2 = "1e-3*Lz + 1e5*(Lx^2 + Ly^2)";

// Where a merit expression is test-evaluated at construction: every combination of each
// variable at its low, zero and high end. Per-pulse values of a real run lie well inside
// (|ΔL| ~ 1e-5 kg m²/s, E ≤ the 1000 J pulse-energy limit, Φ_S ~ 10 J/cm²). The optimiser
// itself evaluates the all-zero point when it decides whether to hold fire.
struct MeritTestRange {
  double L_max_kgm2_s = 1e-2;     // Lx, Ly, Lz in [-L_max, L_max]; L = |(Lx, Ly, Lz)|
  double E_max_J = 1000.0;        // E in [0, E_max]
  double phi_max_J_cm2 = 1e4;     // phi in [0, phi_max]; cos_i in [0, 1]
  double omega_max_rad_s = 10.0;  // wx, wy, wz in [-omega_max, omega_max]
};
inline constexpr MeritTestRange kMeritTestRange{};

// "nan", "inf", "-inf" or the number as printed by a default ostream (6 significant digits).
std::string format_merit_number(double v);
// "Lx=..., Ly=..., Lz=..., L=..., E=..., cos_i=..., phi=..., wx=..., wy=..., wz=..." for messages.
std::string describe_merit_variables(const MeritVariables& v);

class MeritExpression {
 public:
  // Parses `expr` (muParser syntax: + - * / ^, sin, cos, sqrt, abs, min, max, ...; the
  // variables above and the constants _pi, _e). Throws std::invalid_argument
  // "merit expression: <reason> at position N:\n  <expr>\n  <caret>" for bad syntax, an
  // unknown variable, an empty expression, an assignment ('=', '+=', ...) or more than one
  // comma-separated result, and "merit expression: evaluates to nan at Lx=..., ..." when
  // the expression is NaN or infinite anywhere on the kMeritTestRange grid.
  explicit MeritExpression(const std::string& expr);
  ~MeritExpression();
  MeritExpression(MeritExpression&&) noexcept;
  MeritExpression& operator=(MeritExpression&&) noexcept;
  MeritExpression(const MeritExpression&) = delete;
  MeritExpression& operator=(const MeritExpression&) = delete;

  // Thread-safe (an internal mutex serialises the parser); the result depends only on `v`.
  double evaluate(const MeritVariables& v) const;
  // out[k] = evaluate(in[k]) for k < count, under one lock, in index order.
  void evaluate_many(const MeritVariables* in, double* out, std::size_t count) const;
  const std::string& text() const { return text_; }
  // Throws std::runtime_error "merit expression: evaluates to <m> at <variables> (<where>; the
  // load-time test covers only ...):\n  <expr>" unless m is finite: at run time a merit that
  // is not a number is an error, never a masked pixel (docs/scenario-format.md).
  void require_finite(double m, const MeritVariables& v, const std::string& where) const;

 private:
  struct State;
  std::string text_;
  std::unique_ptr<State> state_;
};

}  // namespace despin::optimise
