// ScenarioError, Interval and Problems.
#include "scenario/scenario_error.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "scenario/field_units.hpp"

namespace despin::scenario {
namespace {

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) {
    if (!s.empty()) s += '\n';
    s += l;
  }
  return s;
}

std::string with_unit(const std::string& number, const std::string& unit) {
  return unit.empty() ? number : number + " " + unit;
}

}  // namespace

ScenarioError::ScenarioError(std::vector<std::string> problems)
    : std::runtime_error(join_lines(problems)), problems_(std::move(problems)) {}

bool Interval::contains(double v) const {
  if (std::isnan(v)) return false;
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string Interval::describe() const {
  return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
         (hi_open ? ")" : "]");
}

Interval positive() {
  return {0.0, std::numeric_limits<double>::infinity(), true, true};
}
Interval non_negative() {
  return {0.0, std::numeric_limits<double>::infinity(), false, true};
}

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  // Whole numbers print in full (1000000, not 1e+06) so ranges read like the docs.
  if (v == std::floor(v) && std::abs(v) < 1e16) {
    return std::to_string(static_cast<long long>(v));
  }
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void Problems::add(const std::string& message) { list_.push_back(file_ + ": " + message); }

void Problems::add_at(int line, int column, const std::string& message) {
  list_.push_back(file_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                  message);
}

bool Problems::check_range(const std::string& path, double value, const Interval& range,
                           const std::string& hint) {
  if (!std::isfinite(value)) return false;  // reported by the finiteness walk
  if (range.contains(value)) return true;
  const std::string unit = unit_of_path(path);
  std::string msg = path + " = " + with_unit(format_number(value), unit) +
                    ": allowed range " + with_unit(range.describe(), unit);
  if (!hint.empty()) msg += " (" + hint + ")";
  add(msg);
  return false;
}

void Problems::add_value(const std::string& path, double value, const std::string& hint) {
  add(path + " = " + with_unit(format_number(value), unit_of_path(path)) + ": " + hint);
}

void Problems::append(const Problems& other) {
  list_.insert(list_.end(), other.list_.begin(), other.list_.end());
}

}  // namespace despin::scenario
