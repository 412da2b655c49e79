#include "optimise/merit_expression.hpp"

#include <muParser.h>

#include <cmath>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace despin::optimise {

// The parser binds its variables by address, so parser and storage live together on the
// heap: moving a MeritExpression moves the pointer and the bindings stay valid.
struct MeritExpression::State {
  mu::Parser parser;
  MeritVariables vars;
  std::mutex mutex;
};

namespace {

std::string error_text(const std::string& expr, const std::string& reason, int pos) {
  std::string msg = reason;
  while (!msg.empty() && (msg.back() == '.' || msg.back() == ' ')) msg.pop_back();
  const int p = pos < 0 ? 0 : pos;
  // muParser's messages already end in "at position N": say it once.
  const std::string tail = " at position " + std::to_string(p);
  if (msg.size() > tail.size() && msg.compare(msg.size() - tail.size(), tail.size(), tail) == 0)
    msg.resize(msg.size() - tail.size());
  return "merit expression: " + msg + " at position " + std::to_string(p) + ":\n  " + expr +
         "\n  " + std::string(static_cast<size_t>(p), ' ') + "^";
}

// Position of an assignment operator ('=', '+=', ... but not '==', '<=', '>=', '!='), or -1.
// muParser runs "Lz = 1" as a statement that overwrites the variable and yields a constant.
int assignment_position(const std::string& expr) {
  for (size_t i = 0; i < expr.size(); ++i) {
    if (expr[i] != '=') continue;
    if (i + 1 < expr.size() && expr[i + 1] == '=') {
      ++i;  // '=='
      continue;
    }
    if (i > 0 && (expr[i - 1] == '<' || expr[i - 1] == '>' || expr[i - 1] == '!')) continue;
    const bool compound = i > 0 && std::string("+-*/").find(expr[i - 1]) != std::string::npos;
    return static_cast<int>(compound ? i - 1 : i);
  }
  return -1;
}

std::string num(double v) { return format_merit_number(v); }
std::string describe(const MeritVariables& v) { return describe_merit_variables(v); }

}  // namespace

std::string format_merit_number(double v) {
  if (std::isnan(v)) return "nan";  // not "-nan"
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string describe_merit_variables(const MeritVariables& v) {
  return "Lx=" + num(v.Lx) + ", Ly=" + num(v.Ly) + ", Lz=" + num(v.Lz) + ", L=" + num(v.L) +
         ", E=" + num(v.E) + ", cos_i=" + num(v.cos_i) + ", phi=" + num(v.phi) + ", wx=" +
         num(v.wx) + ", wy=" + num(v.wy) + ", wz=" + num(v.wz);
}

namespace {

// Calls fn on every combination of each variable's low, zero and high test value
// (merit_expression.hpp) until fn returns false; no allocation (a constructor runs it).
template <class Fn>
void for_each_test_point(Fn&& fn) {
  const double l = kMeritTestRange.L_max_kgm2_s, w = kMeritTestRange.omega_max_rad_s;
  const double signed_l[] = {-l, 0.0, l}, signed_w[] = {-w, 0.0, w};
  const double e[] = {0.0, kMeritTestRange.E_max_J}, c[] = {0.0, 1.0};
  const double f[] = {0.0, kMeritTestRange.phi_max_J_cm2};
  for (double lx : signed_l)
    for (double ly : signed_l)
      for (double lz : signed_l)
        for (double ee : e)
          for (double cc : c)
            for (double ff : f)
              for (double wx : signed_w)
                for (double wy : signed_w)
                  for (double wz : signed_w) {
                    const double L = std::sqrt(lx * lx + ly * ly + lz * lz);
                    if (!fn(MeritVariables{lx, ly, lz, L, ee, cc, ff, wx, wy, wz})) return;
                  }
}

}  // namespace

MeritExpression::MeritExpression(const std::string& expr)
    : text_(expr), state_(std::make_unique<State>()) {
  if (expr.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw std::invalid_argument(error_text(expr, "expression is empty", 0));
  }
  if (const int at = assignment_position(expr); at >= 0) {
    throw std::invalid_argument(error_text(
        expr, "assignment is not allowed (a merit is a formula of the variables)", at));
  }
  mu::Parser& p = state_->parser;
  MeritVariables& v = state_->vars;
  try {
    p.DefineVar("Lx", &v.Lx);
    p.DefineVar("Ly", &v.Ly);
    p.DefineVar("Lz", &v.Lz);
    p.DefineVar("L", &v.L);
    p.DefineVar("E", &v.E);
    p.DefineVar("cos_i", &v.cos_i);
    p.DefineVar("phi", &v.phi);
    p.DefineVar("wx", &v.wx);
    p.DefineVar("wy", &v.wy);
    p.DefineVar("wz", &v.wz);
    p.SetExpr(expr);
    // Dummy values force the parse now, so errors surface at construction.
    v = MeritVariables{1e-6, 1e-6, 1e-6, 1.7e-6, 0.4, 0.9, 5.0, 0.1, 0.1, 0.1};
    p.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument(error_text(expr, e.GetMsg(), e.GetPos()));
  }
  if (p.GetNumResults() != 1) {
    const size_t comma = expr.find(',');
    throw std::invalid_argument(error_text(
        expr, "expected one result, got " + std::to_string(p.GetNumResults()),
        comma == std::string::npos ? 0 : static_cast<int>(comma)));
  }
  // A NaN or infinite merit holds fire silently, so it is refused here, where check and run
  // both construct the expression.
  bool found = false;  // a point where the merit is not finite
  MeritVariables bad;
  double bad_merit = 0.0;
  try {
    std::lock_guard<std::mutex> lock(state_->mutex);
    for_each_test_point([&](const MeritVariables& point) {
      state_->vars = point;
      const double m = p.Eval();
      if (std::isfinite(m)) return true;
      found = true;
      bad = point;
      bad_merit = m;
      return false;
    });
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument(error_text(expr, e.GetMsg(), e.GetPos()));
  }
  if (found) {
    throw std::invalid_argument("merit expression: evaluates to " + num(bad_merit) + " at " +
                                describe(bad) + " (tested at the low, zero and high end of "
                                "each variable's range; a merit must be a finite number):\n  " + expr);
  }
}

void MeritExpression::require_finite(double m, const MeritVariables& v,
                                     const std::string& where) const {
  if (std::isfinite(m)) return;
  throw std::runtime_error("merit expression: evaluates to " + num(m) + " at " + describe(v) +
                           " (" + where + "; the load-time test covers only the low, zero and "
                           "high end of each variable's range, and a merit must be a finite "
                           "number wherever a pulse can land):\n  " + text_);
}

MeritExpression::~MeritExpression() = default;
MeritExpression::MeritExpression(MeritExpression&&) noexcept = default;
MeritExpression& MeritExpression::operator=(MeritExpression&&) noexcept = default;

double MeritExpression::evaluate(const MeritVariables& v) const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->vars = v;
  return state_->parser.Eval();
}

void MeritExpression::evaluate_many(const MeritVariables* in, double* out,
                                    std::size_t count) const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  for (std::size_t k = 0; k < count; ++k) {
    state_->vars = in[k];
    out[k] = state_->parser.Eval();
  }
}

}  // namespace despin::optimise
