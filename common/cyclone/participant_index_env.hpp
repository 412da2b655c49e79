// DESPIN_PARTICIPANT_INDEX_MAX: the participant indices a ground (Cyclone DDS) process probes on
// its peers' ports and may take itself, 0..N instead of the loopback profile's 0..30. Each probed
// port gets every announcement of the participant (discovery_nudger.hpp), most of them closed
// ports; `despin run` sets it from the run's size (docs/dds.md, "Ground discovery"). Header only
// and DDS-free: the supervisor (Fast DDS) sets what Cyclone reads.
#pragma once

namespace despin::ground {

inline constexpr const char* kParticipantIndexMaxEnv = "DESPIN_PARTICIPANT_INDEX_MAX";
// Index 62 on domain 232 has the last RTPS user port: 7400 + 250 d + 11 + 2 i = 65535.
inline constexpr int kParticipantIndexMaxLimit = 62;

}  // namespace despin::ground
