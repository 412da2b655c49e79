// Units read from field-name suffixes.
#include "scenario/field_units.hpp"

#include <array>
#include <string_view>
#include <utility>

namespace despin::scenario {
namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

std::string unit_of_field(const std::string& field_name) {
  // Longest suffixes first so "_J_cm2" wins over "_J" and "_rad_s" over "_s".
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 18> kSuffixes{{
      {"_kg_m3", "kg/m^3"},
      {"_J_cm2", "J/cm^2"},
      {"_rad_s", "rad/s"},
      {"_deg_s", "deg/s"},
      {"_Ns_J", "N s/J"},
      {"_kgm2", "kg m^2"},
      {"_urad", "urad"},
      {"_deg", "deg"},
      {"_hz", "Hz"},
      {"_nm", "nm"},
      {"_ns", "ns"},
      {"_mm", "mm"},
      {"_kg", "kg"},
      {"_J", "J"},
      {"_m", "m"},
      {"_s", "s"},
      {"_u", "u"},
      {"_B", ""},  // a frame, not a unit: stops the search
  }};
  for (const auto& [suffix, unit] : kSuffixes)
    if (ends_with(field_name, suffix)) return std::string(unit);
  return "";
}

std::string unit_of_path(const std::string& path) {
  size_t end = path.size();
  while (end > 0) {
    const size_t dot = path.rfind('.', end - 1);
    const size_t begin = dot == std::string::npos ? 0 : dot + 1;
    std::string name = path.substr(begin, end - begin);
    if (const size_t br = name.find('['); br != std::string::npos) name.resize(br);
    if (ends_with(name, "_B")) return "";
    const std::string unit = unit_of_field(name);
    if (!unit.empty()) return unit;
    if (dot == std::string::npos) break;
    end = dot;
  }
  return "";
}

}  // namespace despin::scenario
