// FNV-1a 64 (offset basis 14695981039346656037, prime 1099511628211).
#include "scenario/fnv_hash.hpp"

namespace despin::scenario {

uint64_t fnv1a_64(std::string_view bytes) {
  uint64_t h = 14695981039346656037ULL;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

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
