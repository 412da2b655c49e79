// ScenarioError and the problem list the loaders fill before deciding to throw.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace despin::scenario {

// Thrown when a scenario or material library cannot be loaded. what() lists every problem
// found, one per line: "file:line:col: ..." for syntax, "file: field.path = value unit:
// allowed range ..." for values.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// Closed or open numeric interval used by the range checks; prints as "(0, 1000]".
struct Interval {
  double lo;
  double hi;
  bool lo_open = false;
  bool hi_open = false;
  bool contains(double v) const;    // false for NaN
  std::string describe() const;     // "(0, 1000]", "[1, inf)"
};

inline Interval open_closed(double lo, double hi) { return {lo, hi, true, false}; }
inline Interval closed(double lo, double hi) { return {lo, hi, false, false}; }
Interval positive();       // (0, inf)
Interval non_negative();   // [0, inf)

// Collects problems for one source file; every message is prefixed with the file.
class Problems {
 public:
  explicit Problems(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  // "file: message"
  void add(const std::string& message);
  // "file:line:col: message" (1-based line and column)
  void add_at(int line, int column, const std::string& message);
  // Adds a problem already carrying its own prefix.
  void add_raw(std::string message) { list_.push_back(std::move(message)); }
  // "file: path = value unit: allowed range R unit" unless value lies in R. Non-finite values
  // are skipped here (the finiteness walk reports them once). The unit comes from the path.
  // `unset` adds "(unset)" to the message for a proto3 field left at 0.
  bool check_range(const std::string& path, double value, const Interval& range,
                   const std::string& hint = "");
  // "file: path = value unit: hint"
  void add_value(const std::string& path, double value, const std::string& hint);

  bool empty() const { return list_.empty(); }
  size_t size() const { return list_.size(); }
  const std::vector<std::string>& list() const { return list_; }
  void append(const Problems& other);
  [[noreturn]] void raise() const { throw ScenarioError(list_); }
  void raise_if_any() const {
    if (!list_.empty()) raise();
  }

 private:
  std::string file_;
  std::vector<std::string> list_;
};

// Formats a double the way messages show it (shortest round-trip form).
std::string format_number(double v);

}  // namespace despin::scenario
