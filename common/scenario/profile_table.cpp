// Tabulated beam profile CSV reader.
#include "scenario/profile_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "scenario/text_file.hpp"

namespace despin::scenario {
namespace {

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

bool load_profile_table(const std::string& path, double half_extent,
                        physics::TabulatedProfile& out, Problems& problems) {
  Problems local(path);
  std::string text;
  if (!read_text_file(path, text, local)) {
    problems.append(local);
    return false;
  }
  physics::TabulatedProfile table;
  table.half_extent = half_extent;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  double sum = 0.0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    int count = 0;
    size_t begin = 0;
    while (true) {
      const size_t comma = line.find(',', begin);
      const std::string cell =
          trim(line.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
      const int column = static_cast<int>(begin) + 1;
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || end != cell.c_str() + cell.size() || errno == ERANGE) {
        local.add_at(line_no, column, "'" + cell + "' is not a number");
      } else if (!std::isfinite(v) || v < 0.0) {
        local.add_at(line_no, column,
                     "relative fluence " + format_number(v) + " must be finite and >= 0");
      } else {
        table.values.push_back(v);
        sum += v;
      }
      ++count;
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
    if (table.ny == 0) {
      table.nx = count;
    } else if (count != table.nx) {
      local.add_at(line_no, 1,
                   "row has " + std::to_string(count) + " values, the first row has " +
                       std::to_string(table.nx));
    }
    ++table.ny;
  }
  if (local.empty()) {
    if (table.nx < 2 || table.ny < 2)
      local.add("grid is " + std::to_string(table.nx) + " x " + std::to_string(table.ny) +
                ", at least 2 x 2 values needed");
    else if (!(sum > 0.0))
      local.add("every value is 0; the profile carries no energy");
  }
  problems.append(local);
  if (!local.empty()) return false;
  out = std::move(table);
  return true;
}

}  // namespace despin::scenario
