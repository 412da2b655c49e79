// ScenarioAnnouncement::scenario_hash: 64-bit FNV-1a of the scenario text bytes.
#pragma once

#include <cstdint>
#include <string_view>

namespace despin::dds {

// FNV-1a, 64 bit: offset basis 0xcbf29ce484222325, prime 0x100000001b3 (per byte:
// h ^= byte; h *= prime). Not cryptographic: it detects a mismatched scenario, nothing more.
std::uint64_t scenario_hash(std::string_view text);

}  // namespace despin::dds
