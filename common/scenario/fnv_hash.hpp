// FNV-1a 64-bit hash (stable across platforms and runs), used for scenario identity: the
// loaded scenario's hash and the ScenarioAnnouncement's scenario_hash (common/dds).
// Header-only so the DDS helpers can use it without linking the scenario library.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace despin::scenario {

// Offset basis 14695981039346656037 (0xcbf29ce484222325), prime 1099511628211 (0x100000001b3);
// per byte: h ^= byte; h *= prime.
constexpr uint64_t fnv1a_64(std::string_view bytes) {
  uint64_t h = 14695981039346656037ULL;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string fnv1a_64_hex(std::string_view bytes);  // 16 lower-case hex digits

}  // namespace despin::scenario
