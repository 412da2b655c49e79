#include "foxglove/foxglove_messages.hpp"

#include <cmath>
#include <map>

#include "foxglove/json_out.hpp"

namespace despin::foxglove {
namespace {

void colour(JsonOut& j, const Rgba& c) {
  j.begin_object().key("r").num(c.r).key("g").num(c.g).key("b").num(c.b).key("a").num(c.a).end_object();
}

void identity_pose(JsonOut& j, const P3& position = {0, 0, 0}) {
  j.begin_object().key("position").vec3(position[0], position[1], position[2]);
  j.key("orientation").begin_object().key("x").num(0).key("y").num(0).key("z").num(0).key("w").num(1).end_object();
  j.end_object();
}

// Opens an entity and writes its header; the caller writes the primitive arrays it has, then
// close_entity writes the rest empty (the schema requires every array).
void open_entity(JsonOut& j, double t_s, const char* frame, const char* id, bool frame_locked) {
  j.begin_object().key("timestamp").time_s(t_s).key("frame_id").str(frame).key("id").str(id);
  j.key("lifetime").time_ns(0).key("frame_locked").boolean(frame_locked).key("metadata").begin_array().end_array();
}

void close_entity(JsonOut& j, std::initializer_list<const char*> written) {
  for (const char* k : {"arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"}) {
    bool done = false;
    for (const char* w : written) done |= std::string_view(w) == k;
    if (!done) j.key(k).begin_array().end_array();
  }
  j.end_object();
}

void sphere(JsonOut& j, const P3& at, double size_m, const Rgba& c) {
  j.begin_object().key("pose");
  identity_pose(j, at);
  j.key("size").vec3(size_m, size_m, size_m).key("color");
  colour(j, c);
  j.end_object();
}

const Rgba kAim{1.0, 0.15, 0.1, 1.0};
const Rgba kBeam{0.2, 1.0, 0.3, 0.9};
const Rgba kHit{1.0, 0.85, 0.1, 0.9};
const Rgba kLaser{0.3, 0.8, 1.0, 1.0};

}  // namespace

Rgba material_colour(std::size_t i) {
  static const Rgba kPalette[] = {{0.75, 0.75, 0.78, 1}, {0.85, 0.62, 0.2, 1}, {0.2, 0.35, 0.8, 1},
                                  {0.55, 0.3, 0.65, 1},   {0.3, 0.6, 0.35, 1},  {0.8, 0.3, 0.3, 1},
                                  {0.45, 0.45, 0.45, 1},  {0.9, 0.9, 0.55, 1}};
  return kPalette[i % (sizeof kPalette / sizeof kPalette[0])];
}

std::string frame_transform_json(double t_s, const double (&q)[4]) {
  JsonOut j;
  j.reserve(200);
  j.begin_object().key("timestamp").time_s(t_s).key("parent_frame_id").str("N").key("child_frame_id").str("B");
  j.key("translation").vec3(0, 0, 0);
  j.key("rotation").begin_object().key("x").num(q[1]).key("y").num(q[2]).key("z").num(q[3]).key("w").num(q[0]).end_object();
  j.end_object();
  return j.take();
}

std::string target_scene_json(double t_s, const SceneMesh& mesh) {
  JsonOut j;
  j.reserve(64 * mesh.triangles.size() + 1024);
  j.begin_object().key("deletions").begin_array().end_array().key("entities").begin_array();
  open_entity(j, t_s, "B", "target", true);
  j.key("triangles").begin_array();
  for (std::size_t m = 0; m < mesh.material_names.size(); ++m) {
    // This material's faces, with its own vertex numbering (only the vertices it uses).
    std::map<int, int> local;
    std::vector<int> indices;
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
      if (mesh.face_material[f] != static_cast<int>(m)) continue;
      for (int v : mesh.triangles[f]) {
        auto [it, fresh] = local.emplace(v, static_cast<int>(local.size()));
        indices.push_back(it->second);
      }
    }
    if (indices.empty()) continue;
    std::vector<int> order(local.size());
    for (const auto& [global, l] : local) order[static_cast<std::size_t>(l)] = global;
    j.begin_object().key("pose");
    identity_pose(j);
    j.key("points").begin_array();
    for (int g : order) {
      const P3& p = mesh.vertices_B_m[static_cast<std::size_t>(g)];
      j.vec3(p[0], p[1], p[2]);
    }
    j.end_array().key("color");
    colour(j, material_colour(m));
    j.key("colors").begin_array().end_array().key("indices").begin_array();
    for (int i : indices) j.integer(i);
    j.end_array().end_object();
  }
  j.end_array();
  close_entity(j, {"triangles"});
  open_entity(j, t_s, "N", "laser", false);
  j.key("spheres").begin_array();
  sphere(j, mesh.laser_position_N_m, 0.5, kLaser);
  j.end_array();
  close_entity(j, {"spheres"});
  j.end_array().end_object();
  return j.take();
}

std::string pulse_scene_json(const PulseMarks& m, const SceneMesh& mesh) {
  JsonOut j;
  j.reserve(256 + 200 * m.recent_hits_B_m.size());
  const double mark_m = std::max(0.01, 0.04 * mesh.bounding_radius_m);
  j.begin_object().key("deletions").begin_array().end_array().key("entities").begin_array();
  open_entity(j, m.t_s, "B", "aim", false);
  j.key("spheres").begin_array();
  if (m.aimed) sphere(j, m.aim_point_B_m, mark_m, kAim);
  j.end_array();
  close_entity(j, {"spheres"});

  open_entity(j, m.t_s, "N", "beam", false);
  j.key("lines").begin_array();
  if (m.aimed) {
    const P3& l = mesh.laser_position_N_m;
    const double reach = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]) + 2 * mesh.bounding_radius_m;
    j.begin_object().key("type").integer(0).key("pose");
    identity_pose(j);
    j.key("thickness").num(2).key("scale_invariant").boolean(true).key("points").begin_array();
    j.vec3(l[0], l[1], l[2]);
    j.vec3(l[0] + reach * m.aim_dir_N[0], l[1] + reach * m.aim_dir_N[1], l[2] + reach * m.aim_dir_N[2]);
    j.end_array().key("color");
    colour(j, kBeam);
    j.key("colors").begin_array().end_array().key("indices").begin_array().end_array().end_object();
  }
  j.end_array();
  close_entity(j, {"lines"});

  if (m.with_hits) {
    open_entity(j, m.t_s, "B", "hits", true);
    j.key("spheres").begin_array();
    for (const P3& h : m.recent_hits_B_m) sphere(j, h, 0.5 * mark_m, kHit);
    j.end_array();
    close_entity(j, {"spheres"});
  }
  j.end_array().end_object();
  return j.take();
}

std::string log_json(std::uint64_t time_utc_ns, LogLevel level, const std::string& message, const std::string& name) {
  JsonOut j;
  j.begin_object().key("timestamp").time_ns(static_cast<std::int64_t>(time_utc_ns)).key("level").integer(static_cast<int>(level));
  j.key("message").str(message).key("name").str(name).key("file").str("").key("line").integer(0).end_object();
  return j.take();
}

}  // namespace despin::foxglove
