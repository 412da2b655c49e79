// Structural check of glTF 2 files before assimp reads them (see gltf_check.hpp). Ranges are
// the glTF 2.0 specification's; where assimp reads a value the specification leaves open
// (nesting depth, sparse accessors), the check refuses what assimp cannot read safely.
#include "geometry/gltf_check.hpp"

#include "geometry/gltf_source.hpp"

#include <nlohmann/json.hpp>

#include <set>
#include <stdexcept>
#include <vector>

namespace despin::geometry {
namespace {

using nlohmann::json;
using gltf::fail;

constexpr int kMaxDepth = 64;

struct Accessor {
  uint64_t count = 0;
  std::string type;
  uint64_t component = 0;
};

class Checker {
 public:
  Checker(const json& doc, const gltf::Container& c, std::string who)
      : doc_(doc), c_(c), who_(std::move(who)) {}

  void run() {
    const json& asset = member(doc_, "asset", "", json::value_t::object, true);
    const json& version = member(asset, "version", "asset", json::value_t::string, true);
    if (version.get<std::string>().rfind("2.", 0) != 0)
      fail(who_, "asset.version", "\"" + version.get<std::string>() + "\"; despin reads glTF 2.x only");
    buffers();
    buffer_views();
    accessors();
    meshes();
    nodes();
    animations_and_skins();
  }

 private:
  // doc[key] checked for its JSON type (required or optional; a null json when absent).
  const json& member(const json& obj, const char* key, const std::string& at, json::value_t type,
                     bool required) {
    static const json kAbsent;
    const std::string field = at.empty() ? key : at + "." + key;
    const auto it = obj.find(key);
    if (it == obj.end()) {
      if (required) fail(who_, field, "missing (required by glTF 2.0)");
      return kAbsent;
    }
    const bool ok = type == json::value_t::number_unsigned ? it->is_number_unsigned()
                    : type == json::value_t::number_float  ? it->is_number()
                                                           : it->type() == type;
    if (!ok) fail(who_, field, "has the wrong JSON type (" + std::string(it->type_name()) + ")");
    return *it;
  }
  const json& array(const json& obj, const char* key, const std::string& at = "") {
    return member(obj, key, at, json::value_t::array, false);
  }
  // An integer in [lo, hi]; `dflt` when absent and not required.
  uint64_t integer(const json& obj, const char* key, const std::string& at, uint64_t lo,
                   uint64_t hi, std::optional<uint64_t> dflt) {
    const std::string field = at + "." + key;
    if (obj.find(key) == obj.end() && dflt) return *dflt;
    const auto it = obj.find(key);
    if (it == obj.end()) fail(who_, field, "missing (required by glTF 2.0)");
    if (!it->is_number_unsigned() || it->get<uint64_t>() < lo || it->get<uint64_t>() > hi)
      fail(who_, field, "= " + it->dump() + "; allowed an integer in [" + std::to_string(lo) + ", " +
                            std::to_string(hi) + "]");
    return it->get<uint64_t>();
  }
  // An index into the top-level array `of` (which must then exist).
  uint64_t index(const json& value, const std::string& field, const char* of) {
    const uint64_t n = doc_.contains(of) && doc_[of].is_array() ? doc_[of].size() : 0;
    if (!value.is_number_unsigned() || value.get<uint64_t>() >= n)
      fail(who_, field, "= " + value.dump() + " is not an index into " + of + " (" +
                            std::to_string(n) + " entries; allowed [0, " + std::to_string(n) + "))");
    return value.get<uint64_t>();
  }
  std::string at(const char* name, size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

  void buffers() {
    const json& list = array(doc_, "buffers");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string f = at("buffers", i);
      if (!list[i].is_object()) fail(who_, f, "is not an object");
      const uint64_t length = integer(list[i], "byteLength", f, 1, uint64_t{1} << 32, std::nullopt);
      uint64_t holds = 0;
      const json& uri = member(list[i], "uri", f, json::value_t::string, false);
      if (!uri.is_null()) holds = gltf::uri_bytes(c_, uri.get<std::string>(), f + ".uri", who_);
      else if (i == 0 && c_.bin_chunk_bytes) holds = *c_.bin_chunk_bytes;
      else fail(who_, f, "has no uri and is not the buffer of a GLB BIN chunk");
      if (length > holds)
        fail(who_, f + ".byteLength", "= " + std::to_string(length) + " but its data holds " +
                                          std::to_string(holds) + " bytes; allowed [1, " +
                                          std::to_string(holds) + "]");
      buffer_bytes_.push_back(length);
    }
  }

  void buffer_views() {
    const json& list = array(doc_, "bufferViews");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string f = at("bufferViews", i);
      if (!list[i].is_object()) fail(who_, f, "is not an object");
      const uint64_t b = index(member(list[i], "buffer", f, json::value_t::number_unsigned, true),
                               f + ".buffer", "buffers");
      const uint64_t size = buffer_bytes_[b];
      const uint64_t offset = integer(list[i], "byteOffset", f, 0, size - 1, 0);
      const uint64_t length = integer(list[i], "byteLength", f, 1, size - offset, std::nullopt);
      const uint64_t stride = integer(list[i], "byteStride", f, 4, 252, 0);
      if (stride % 4 != 0)
        fail(who_, f + ".byteStride", "= " + std::to_string(stride) + "; allowed a multiple of 4 in [4, 252]");
      views_.push_back({length, stride, offset});
    }
  }

  void accessors() {
    static const std::vector<std::pair<std::string, uint64_t>> kTypes = {
        {"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}, {"MAT2", 4}, {"MAT3", 9}, {"MAT4", 16}};
    const json& list = array(doc_, "accessors");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string f = at("accessors", i);
      if (!list[i].is_object()) fail(who_, f, "is not an object");
      Accessor a;
      a.component = integer(list[i], "componentType", f, 5120, 5126, std::nullopt);
      if (a.component == 5124) fail(who_, f + ".componentType", "= 5124; allowed 5120-5123, 5125, 5126");
      const uint64_t bytes = a.component <= 5121 ? 1 : a.component <= 5123 ? 2 : 4;
      a.type = member(list[i], "type", f, json::value_t::string, true).get<std::string>();
      uint64_t components = 0;
      for (const auto& [name, n] : kTypes) components = a.type == name ? n : components;
      if (components == 0)
        fail(who_, f + ".type", "= \"" + a.type + "\"; allowed SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3, MAT4");
      // Matrix columns start on 4-byte boundaries (glTF 2.0, "Data Alignment").
      uint64_t element = components * bytes;
      if (a.type == "MAT2" && bytes == 1) element = 8;
      if (a.type == "MAT3" && bytes < 4) element = 3 * ((3 * bytes + 3) / 4 * 4);
      if (list[i].contains("sparse")) fail(who_, f + ".sparse", "sparse accessors are not supported");
      const json& view = member(list[i], "bufferView", f, json::value_t::number_unsigned, false);
      if (view.is_null()) fail(who_, f + ".bufferView", "missing (despin needs every accessor's data)");
      const View& v = views_[index(view, f + ".bufferView", "bufferViews")];
      const uint64_t offset = integer(list[i], "byteOffset", f, 0, v.length - 1, 0);
      if (offset % bytes != 0 || (v.offset + offset) % bytes != 0)
        fail(who_, f + ".byteOffset", "= " + std::to_string(offset) + " is not aligned to the " +
                                          std::to_string(bytes) + "-byte component");
      const uint64_t stride = v.stride != 0 ? v.stride : element;
      if (stride < element)
        fail(who_, f, "elements of " + std::to_string(element) + " bytes do not fit bufferView byteStride " +
                          std::to_string(stride));
      a.count = integer(list[i], "count", f, 1, v.length, std::nullopt);
      const uint64_t end = offset + (a.count - 1) * stride + element;
      if (end > v.length) {
        const uint64_t fit = v.length < offset + element ? 0 : (v.length - offset - element) / stride + 1;
        fail(who_, f + ".count", "= " + std::to_string(a.count) + ": its elements end at byte " +
                                     std::to_string(end) + " of a " + std::to_string(v.length) +
                                     "-byte bufferView; allowed [1, " + std::to_string(fit) + "]");
      }
      accessors_.push_back(a);
    }
  }

  const Accessor& accessor(const json& value, const std::string& field) {
    return accessors_[index(value, field, "accessors")];
  }

  void attributes(const json& attrs, const std::string& f, uint64_t vertices) {
    if (!attrs.is_object()) fail(who_, f, "is not an object");
    for (const auto& [name, value] : attrs.items())
      if (accessor(value, f + "." + name).count != vertices)
        fail(who_, f + "." + name, "accessor of " + std::to_string(accessors_[value.get<size_t>()].count) +
                                       " elements; allowed " + std::to_string(vertices) +
                                       " (the POSITION count)");
  }

  void meshes() {
    const json& list = array(doc_, "meshes");
    for (size_t m = 0; m < list.size(); ++m) {
      const std::string fm = at("meshes", m);
      if (!list[m].is_object()) fail(who_, fm, "is not an object");
      const json& prims = member(list[m], "primitives", fm, json::value_t::array, true);
      if (prims.empty()) fail(who_, fm + ".primitives", "is empty (glTF 2.0 needs at least one)");
      for (size_t p = 0; p < prims.size(); ++p) {
        const std::string f = fm + "." + at("primitives", p);
        if (!prims[p].is_object()) fail(who_, f, "is not an object");
        const json& attrs = member(prims[p], "attributes", f, json::value_t::object, true);
        if (!attrs.contains("POSITION"))
          fail(who_, f + ".attributes", "no POSITION (every primitive needs its vertex positions)");
        const Accessor& pos = accessor(attrs["POSITION"], f + ".attributes.POSITION");
        if (pos.type != "VEC3" || pos.component != 5126)
          fail(who_, f + ".attributes.POSITION", "accessor is " + pos.type + " of componentType " +
                                                     std::to_string(pos.component) + "; allowed VEC3 of 5126 (float)");
        attributes(attrs, f + ".attributes", pos.count);
        const json& targets = array(prims[p], "targets", f);
        for (size_t t = 0; t < targets.size(); ++t)
          attributes(targets[t], f + "." + at("targets", t), pos.count);
        uint64_t n = pos.count;
        if (prims[p].contains("indices")) {
          const Accessor& ix = accessor(prims[p]["indices"], f + ".indices");
          if (ix.type != "SCALAR" || (ix.component != 5121 && ix.component != 5123 && ix.component != 5125))
            fail(who_, f + ".indices", "accessor is " + ix.type + " of componentType " + std::to_string(ix.component) +
                                           "; allowed SCALAR of 5121, 5123 or 5125 (unsigned)");
          n = ix.count;
        }
        const uint64_t mode = integer(prims[p], "mode", f, 0, 6, 4);
        // Vertices each mode needs (glTF 2.0, "Meshes"): assimp 5.2 computes its face
        // count as n - 1 or n - 2 and allocates that, so a short strip wrapped around.
        static const uint64_t kMin[7] = {1, 2, 2, 2, 3, 3, 3};
        static const uint64_t kMultiple[7] = {1, 2, 1, 1, 3, 1, 1};
        static const char* const kName[7] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP",
                                             "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
        if (n < kMin[mode] || n % kMultiple[mode] != 0)
          fail(who_, f, "mode " + std::to_string(mode) + " (" + kName[mode] + ") with " +
                            std::to_string(n) + " vertices; allowed at least " + std::to_string(kMin[mode]) +
                            (kMultiple[mode] > 1 ? ", a multiple of " + std::to_string(kMultiple[mode]) : ""));
        if (prims[p].contains("material")) index(prims[p]["material"], f + ".material", "materials");
      }
    }
  }

  void fixed_array(const json& node, const char* key, const std::string& f, size_t n) {
    const json& a = array(node, key, f);
    if (a.is_null()) return;
    bool ok = a.size() == n;
    for (const json& x : a) ok = ok && x.is_number();
    if (!ok) fail(who_, f + "." + key, "allowed an array of " + std::to_string(n) + " numbers");
  }

  void nodes() {
    const json& list = array(doc_, "nodes");
    std::vector<int64_t> parent(list.size(), -1);
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string f = at("nodes", i);
      if (!list[i].is_object()) fail(who_, f, "is not an object");
      for (const char* ref : {"mesh", "camera", "skin"})
        if (list[i].contains(ref)) index(list[i][ref], f + "." + ref, ref == std::string("mesh") ? "meshes"
                                                                      : ref == std::string("skin") ? "skins" : "cameras");
      fixed_array(list[i], "matrix", f, 16);
      fixed_array(list[i], "translation", f, 3);
      fixed_array(list[i], "rotation", f, 4);
      fixed_array(list[i], "scale", f, 3);
      const json& children = array(list[i], "children", f);
      for (size_t k = 0; k < children.size(); ++k) {
        const uint64_t c = index(children[k], f + "." + at("children", k), "nodes");
        if (parent[c] != -1 || c == i)
          fail(who_, f + "." + at("children", k), "= " + std::to_string(c) + (c == i ? " is the node itself" :
                                                      " already has a parent") + " (the nodes must form trees)");
        parent[c] = static_cast<int64_t>(i);
      }
    }
    // With one parent each, a cycle is a walk up that never reaches a root.
    for (size_t i = 0; i < list.size(); ++i) {
      int64_t n = static_cast<int64_t>(i);
      for (size_t steps = 0; n != -1; ++steps, n = parent[static_cast<size_t>(n)])
        if (steps > list.size()) fail(who_, at("nodes", i), "is its own ancestor (the nodes must form trees)");
    }
    const json& scenes = array(doc_, "scenes");
    for (size_t s = 0; s < scenes.size(); ++s) {
      if (!scenes[s].is_object()) fail(who_, at("scenes", s), "is not an object");
      const json& roots = array(scenes[s], "nodes", at("scenes", s));
      for (size_t k = 0; k < roots.size(); ++k)
        if (parent[index(roots[k], at("scenes", s) + "." + at("nodes", k), "nodes")] != -1)
          fail(who_, at("scenes", s) + "." + at("nodes", k), "is not a root node");
    }
    if (doc_.contains("scene")) index(doc_["scene"], "scene", "scenes");
  }

  void animations_and_skins() {
    const json& skins = array(doc_, "skins");
    for (size_t s = 0; s < skins.size(); ++s) {
      const std::string f = at("skins", s);
      if (!skins[s].is_object()) fail(who_, f, "is not an object");
      const json& joints = member(skins[s], "joints", f, json::value_t::array, true);
      for (size_t k = 0; k < joints.size(); ++k) index(joints[k], f + "." + at("joints", k), "nodes");
      if (skins[s].contains("inverseBindMatrices")) {
        const Accessor& a = accessor(skins[s]["inverseBindMatrices"], f + ".inverseBindMatrices");
        if (a.type != "MAT4" || a.count < joints.size())
          fail(who_, f + ".inverseBindMatrices", "allowed a MAT4 accessor of at least " +
                                                     std::to_string(joints.size()) + " elements (one per joint)");
      }
    }
    const json& animations = array(doc_, "animations");
    for (size_t a = 0; a < animations.size(); ++a) {
      const std::string f = at("animations", a);
      if (!animations[a].is_object()) fail(who_, f, "is not an object");
      const json& samplers = member(animations[a], "samplers", f, json::value_t::array, true);
      for (size_t s = 0; s < samplers.size(); ++s) {
        const std::string fs = f + "." + at("samplers", s);
        if (!samplers[s].is_object()) fail(who_, fs, "is not an object");
        const uint64_t in = accessor(member(samplers[s], "input", fs, json::value_t::number_unsigned, true), fs + ".input").count;
        const uint64_t out = accessor(member(samplers[s], "output", fs, json::value_t::number_unsigned, true), fs + ".output").count;
        if (out % in != 0)
          fail(who_, fs + ".output", "accessor of " + std::to_string(out) + " elements; allowed a multiple of the input's " + std::to_string(in));
      }
      const json& channels = member(animations[a], "channels", f, json::value_t::array, true);
      for (size_t c = 0; c < channels.size(); ++c) {
        const std::string fc = f + "." + at("channels", c);
        if (!channels[c].is_object()) fail(who_, fc, "is not an object");
        const uint64_t s = integer(channels[c], "sampler", fc, 0, samplers.empty() ? 0 : samplers.size() - 1, std::nullopt);
        if (samplers.empty()) fail(who_, fc + ".sampler", "= " + std::to_string(s) + " but the animation has no samplers");
        const json& target = member(channels[c], "target", fc, json::value_t::object, true);
        if (target.contains("node")) index(target["node"], fc + ".target.node", "nodes");
      }
    }
  }

  struct View {
    uint64_t length, stride, offset;
  };
  const json& doc_;
  const gltf::Container& c_;
  const std::string who_;
  std::vector<uint64_t> buffer_bytes_;
  std::vector<View> views_;
  std::vector<Accessor> accessors_;
};

}  // namespace

bool is_gltf_path(const std::string& path) {
  std::string ext = path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
  for (char& ch : ext) ch = static_cast<char>(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
  return ext == ".gltf" || ext == ".glb";
}

void check_gltf_file(const std::string& path, const std::string& who) {
  const gltf::Container c = gltf::read_container(path, who);
  // One object per key (readers disagree on which of two equal keys counts) and bounded
  // nesting (assimp's JSON reader recurses once per level).
  std::vector<std::set<std::string>> keys;
  std::string problem;
  const json::parser_callback_t cb = [&](int depth, json::parse_event_t event, json& parsed) {
    if (depth > kMaxDepth && problem.empty())
      problem = "JSON nested deeper than " + std::to_string(kMaxDepth) + " levels";
    if (event == json::parse_event_t::object_start) keys.emplace_back();
    if (event == json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    if (event == json::parse_event_t::key && !keys.empty() &&
        !keys.back().insert(parsed.get<std::string>()).second && problem.empty())
      problem = "key \"" + parsed.get<std::string>() + "\" appears twice in one object";
    return problem.empty();
  };
  json doc;
  try {
    doc = json::parse(c.json, cb);
  } catch (const json::exception& e) {
    if (problem.empty()) {
      std::string what = e.what();
      if (const size_t close = what.find("] "); what.rfind("[json.exception", 0) == 0 && close != std::string::npos)
        what.erase(0, close + 2);
      throw std::runtime_error(who + ": cannot parse: not glTF JSON: " + what);
    }
  }
  if (!problem.empty()) gltf::fail(who, "", problem);
  if (!doc.is_object()) gltf::fail(who, "", "the JSON is not an object");
  Checker(doc, c, who).run();
}

}  // namespace despin::geometry
