#include "optimise/merit_expression.hpp"

#include <muParser.h>

#include <mutex>
#include <stdexcept>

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
  return "merit expression: " + msg + " at position " + std::to_string(p) + ":\n  " + expr +
         "\n  " + std::string(static_cast<size_t>(p), ' ') + "^";
}

}  // namespace

MeritExpression::MeritExpression(const std::string& expr)
    : text_(expr), state_(std::make_unique<State>()) {
  if (expr.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw std::invalid_argument(error_text(expr, "expression is empty", 0));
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
