// The derived Foxglove messages as JSON text (encoding "json", schemas of @foxglove/schemas:
// foxglove_schemas.hpp), built from despin's samples without DDS: what Foxglove's 3D and
// Log panels read (docs/console.md, "Derived channels").
//
// Frames: "N" (inertial) and "B" (the target's body, origin at its centre of mass). A
// foxglove.FrameTransform gives the pose of the child frame in the parent frame: a point p_B
// of the child maps to p_N = R p_B + t. That is exactly despin's q_BN (v_N = q_BN * v_B), so
// parent "N", child "B", translation 0, rotation = q_BN, written as Foxglove's x, y, z, w
// from despin's w, x, y, z.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace despin::foxglove {

using P3 = std::array<double, 3>;

// The target as the 3D view draws it: the mesh in B (origin at the centre of mass, as the
// cores place it), one material name per face, and where the laser is in N.
struct SceneMesh {
  std::vector<P3> vertices_B_m;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> face_material;           // index into material_names
  std::vector<std::string> material_names;
  P3 laser_position_N_m{0, 0, 0};
  double bounding_radius_m = 1;             // about the centre of mass
};

struct Rgba {
  double r, g, b, a;
};
// The colour of material i of n (a fixed palette, the same in every view: docs/console.md).
Rgba material_colour(std::size_t i);

std::string frame_transform_json(double t_s, const double (&q_BN_wxyz)[4]);

// Entity "target" (frame B, frame-locked, no lifetime): one triangle list per material with
// its colour; entity "laser" (frame N): a sphere at the laser's position.
std::string target_scene_json(double t_s, const SceneMesh& mesh);

struct PulseMarks {
  double t_s = 0;
  bool aimed = false;             // an AimCommand that fires (not hold fire) for this pulse
  P3 aim_point_B_m{0, 0, 0};
  P3 aim_dir_N{0, 0, 0};
  bool with_hits = true;            // include the "hits" entity (else the last one sent stands)
  std::vector<P3> recent_hits_B_m;  // aim points of the last pulses that hit, oldest first
};
// Entity "aim" (frame B): a sphere at the aim point; "beam" (frame N): the beam axis from the
// laser along aim_dir_N, past the target; "hits" (frame B): the recent hit points. A pulse
// held or not aimed sends aim and beam empty (so the last aim does not linger). "hits" is
// left out when !with_hits: Foxglove keeps an entity until one of the same id replaces it.
std::string pulse_scene_json(const PulseMarks& marks, const SceneMesh& mesh);

// foxglove.Log level values.
enum class LogLevel { Debug = 1, Info = 2, Warning = 3, Error = 4, Fatal = 5 };
std::string log_json(std::uint64_t time_utc_ns, LogLevel level, const std::string& message, const std::string& name);

}  // namespace despin::foxglove
