// Fuzzes the merit expression: parse, assignment check, test evaluation on the range grid.
// Any input must give an expression or std::invalid_argument.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "optimise/merit_expression.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;  // a merit expression is a line, not a file
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const despin::optimise::MeritExpression e(text);
    despin::optimise::MeritVariables v;
    (void)e.evaluate(v);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
