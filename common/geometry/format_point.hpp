// A point in error messages: "(x, y, z)" with 9 significant digits.
#pragma once

#include <sstream>
#include <string>

#include "physics/units.hpp"

namespace despin::geometry {

inline std::string format_point(const Vec3& p) {
  std::ostringstream s;
  s.precision(9);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

}  // namespace despin::geometry
