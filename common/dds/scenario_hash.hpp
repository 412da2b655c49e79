// ScenarioAnnouncement::scenario_hash: 64-bit FNV-1a of the scenario text bytes, the same
// function that gives a loaded scenario its hash (scenario/fnv_hash.hpp). Not cryptographic:
// it detects a mismatched scenario, nothing more.
#pragma once

#include <cstdint>
#include <string_view>

#include "scenario/fnv_hash.hpp"

namespace despin::dds {

inline std::uint64_t scenario_hash(std::string_view text) { return scenario::fnv1a_64(text); }

}  // namespace despin::dds
