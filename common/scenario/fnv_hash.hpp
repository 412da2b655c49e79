// FNV-1a 64-bit hash (stable across platforms and runs), used for scenario identity.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace despin::scenario {

uint64_t fnv1a_64(std::string_view bytes);
std::string fnv1a_64_hex(std::string_view bytes);  // 16 lower-case hex digits

}  // namespace despin::scenario
