#include "scenario/fnv_hash.hpp"

namespace despin::scenario {

std::string fnv1a_64_hex(std::string_view bytes) {
  static constexpr char kHex[] = "0123456789abcdef";
  uint64_t h = fnv1a_64(bytes);
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i) {
    s[static_cast<size_t>(i)] = kHex[h & 0xF];
    h >>= 4;
  }
  return s;
}

}  // namespace despin::scenario
