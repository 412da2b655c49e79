#include "dds/scenario_hash.hpp"

namespace despin::dds {

std::uint64_t scenario_hash(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace despin::dds
