// First-hit queries of a batch of mesh-frame rays against an Embree scene, with the Embree
// call styles the tracer can use. Every style returns the same kind of answer; which one is
// fastest is measured in bench/trace.
//
// Precision: Embree works in float. Each ray is started at the entry of the scene's bounding
// sphere (shifted along itself in double) so the float origin sits close to the target, and
// the returned distance is refined in double against the plane of the hit triangle.
#pragma once

#include <embree3/rtcore.h>

#include <span>

#include "geometry/target_mesh.hpp"

namespace despin::trace {

enum class RayQuery {
  kSingle,    // rtcIntersect1 per ray
  kPacket4,   // rtcIntersect4 packets with valid masks
  kPacket8,   // rtcIntersect8
  kPacket16,  // rtcIntersect16
  kStream,    // rtcIntersect1M over the whole batch
};

const char* to_string(RayQuery q);

// For ray i (origin + t·dir, dir unit, t > 0): face_out[i] = index of the first triangle hit
// (Embree primID of geometry 0) or −1, t_out[i] = distance to it in metres (double, refined
// on the triangle's plane). All spans have the same length.
void first_hits(RTCScene scene, const geometry::TargetMesh& mesh, double bounding_radius_m,
                RayQuery query, std::span<const Vec3> origins_B_m, std::span<const Vec3> dirs_B,
                std::span<int> face_out, std::span<double> t_out);

}  // namespace despin::trace
