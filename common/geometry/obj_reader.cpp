// despin's OBJ reader (see mesh_source.hpp and docs/mesh-format.md "OBJ"). assimp 5.2's OBJ
// importer allocates and fills a 16 MiB line buffer for every file (34 ms per input under
// ASan) and skips lines it does not understand (a `v` line of 5 numbers is dropped, and every
// later face then points at other vertices). This reader is strict: every line is a statement
// it knows, with the values the OBJ format gives it, or the file is refused naming the line.
// Numbers are converted by assimp's own fast_atoreal_move (its public <assimp/fast_atof.h>),
// the function assimp's OBJ importer uses, so every vertex is the same float as before:
// tinyobjloader (evaluated) parses to different floats in 1-2 % of the shipped vertices and
// turns unparseable numbers into 0.
#include "geometry/mesh_source.hpp"

#include <assimp/fast_atof.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string_view>

namespace despin::geometry {
namespace {

// What assimp's number functions throw for text that is no number (their exception type is a
// template parameter; assimp's own needs a constructor libassimp does not export).
struct NotANumber : std::runtime_error {
  template <typename... Parts>
  explicit NotANumber(Parts&&...) : std::runtime_error("not a number") {}
};

struct Statement {
  size_t line = 0;
  std::vector<std::string_view> words;  // keyword first
};

class ObjParser {
 public:
  ObjParser(std::string who) : who_(std::move(who)) {}

  [[noreturn]] void fail(size_t line, const std::string& what) const {
    throw std::runtime_error(who_ + ": OBJ line " + std::to_string(line) + ": " + what);
  }

  float number(std::string_view w, size_t line) const {
    const std::string s(w);
    float out = 0.0f;
    const char* end = nullptr;
    try {
      end = Assimp::fast_atoreal_move<float, NotANumber>(s.c_str(), out);
    } catch (const NotANumber&) {
      end = nullptr;
    }
    if (end != s.c_str() + s.size()) fail(line, "'" + s + "' is not a number");
    return out;
  }

  void vertex(const Statement& st) {
    const size_t n = st.words.size() - 1;
    if (n != 3 && n != 4 && n != 6)
      fail(st.line, "v with " + std::to_string(n) + " values; allowed 3 (x y z), 4 (x y z w) or 6 "
                    "(x y z r g b)");
    float p[4] = {0, 0, 0, 1};
    for (size_t i = 1; i <= n; ++i) {
      const float x = number(st.words[i], st.line);
      if (i <= 4) p[i - 1] = x;
    }
    if (n == 4) {
      if (p[3] == 0.0f) fail(st.line, "v with w = 0 (homogeneous coordinates divide by w)");
      for (int k = 0; k < 3; ++k) p[k] = p[k] / p[3];
    }
    vertices_.emplace_back(p[0], p[1], p[2]);
  }

  // One vertex reference "i", "i/t", "i//n" or "i/t/n": the position index, 0-based.
  int64_t reference(std::string_view w, size_t line) const {
    const size_t slash = w.find('/');
    const std::string_view v = w.substr(0, slash);
    int64_t i = 0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), i);
    const int64_t n = static_cast<int64_t>(vertices_.size());
    if (ec != std::errc() || ptr != v.data() + v.size() || i == 0)
      fail(line, "vertex reference '" + std::string(w) + "' is not a non-zero integer");
    for (std::string_view rest = slash == std::string_view::npos ? "" : w.substr(slash + 1);
         !rest.empty();) {
      const size_t next = rest.find('/');
      const std::string_view part = rest.substr(0, next);
      int64_t k = 0;
      const auto [p2, e2] = std::from_chars(part.data(), part.data() + part.size(), k);
      if (!part.empty() && (e2 != std::errc() || p2 != part.data() + part.size()))
        fail(line, "vertex reference '" + std::string(w) + "' is not i, i/t, i//n or i/t/n");
      rest = next == std::string_view::npos ? "" : rest.substr(next + 1);
    }
    if (i < 0) {  // relative to the vertices read so far
      if (-i > n)
        fail(line, "vertex reference " + std::to_string(i) + " before the first vertex; allowed [-" +
                       std::to_string(n) + ", -1] here");
      return n + i;
    }
    return i - 1;  // checked against the final vertex count at the end
  }

  void face(const Statement& st) {
    if (st.words.size() < 4)
      fail(st.line, "f with " + std::to_string(st.words.size() - 1) + " vertices; allowed at least 3");
    std::vector<int64_t> refs;
    for (size_t i = 1; i < st.words.size(); ++i) refs.push_back(reference(st.words[i], st.line));
    if (!open_) start_sub_mesh();
    faces_.push_back({st.line, std::move(refs), subs_.size() - 1});
  }

  void start_sub_mesh() {
    subs_.emplace_back();
    subs_.back().material = material_;
    subs_.back().name = !group_.empty() ? group_ : !material_.empty() ? material_ : "defaultobject";
    open_ = true;
  }

  static std::string rest_of(const Statement& st) {
    if (st.words.size() < 2) return "";
    const char* b = st.words[1].data();
    const char* e = st.words.back().data() + st.words.back().size();
    return std::string(b, e);
  }

  void statement(const Statement& st) {
    const std::string_view k = st.words[0];
    if (k == "v") vertex(st);
    else if (k == "f") face(st);
    else if (k == "vt" || k == "vn" || k == "vp") {
      for (size_t i = 1; i < st.words.size(); ++i) (void)number(st.words[i], st.line);
    } else if (k == "usemtl" || k == "o" || k == "g") {
      const std::string name = rest_of(st);
      if (k == "usemtl" && name.empty()) fail(st.line, "usemtl without a material name");
      if (k == "usemtl" && name == material_) return;
      (k == "usemtl" ? material_ : group_) = name;
      open_ = false;  // the next face starts a new sub-mesh
    } else if (k != "mtllib" && k != "s" && k != "l" && k != "p") {
      // mtllib: materials are resolved by the names usemtl gives (the .mtl's values are not
      // used); s (smoothing), l and p (lines, points: not surfaces) are read past.
      fail(st.line, "unknown statement '" + std::string(k) + "' (allowed: v, vt, vn, vp, f, l, p, "
                    "o, g, s, usemtl, mtllib, # comments)");
    }
  }

  std::vector<SourceSubMesh> finish() {
    const int64_t n = static_cast<int64_t>(vertices_.size());
    std::vector<std::map<int64_t, unsigned>> local(subs_.size());
    for (const Face& f : faces_) {
      SourceSubMesh& s = subs_[f.sub];
      std::vector<unsigned> ix;
      for (const int64_t r : f.refs) {
        if (r >= n)
          fail(f.line, "vertex reference " + std::to_string(r + 1) + " past the last vertex; allowed [1, " +
                           std::to_string(n) + "]");
        const auto [it, added] = local[f.sub].try_emplace(r, static_cast<unsigned>(s.positions.size()));
        if (added) s.positions.push_back(vertices_[static_cast<size_t>(r)]);
        ix.push_back(it->second);
      }
      if (ix.size() > 3 && !convex(s, ix))
        fail(f.line, "a face of " + std::to_string(ix.size()) + " vertices that is not convex (split "
                     "it into triangles)");
      for (size_t k = 1; k + 1 < ix.size(); ++k) s.triangles.push_back({ix[0], ix[k], ix[k + 1]});
    }
    return std::move(subs_);
  }

  std::vector<Vec3> vertices_;

 private:
  // Convex: every corner turns the same way about the polygon's (Newell) normal, so the fan
  // from its first vertex covers it exactly.
  static bool convex(const SourceSubMesh& s, const std::vector<unsigned>& ix) {
    Vec3 normal = Vec3::Zero();
    for (size_t i = 0; i < ix.size(); ++i)
      normal += s.positions[ix[i]].cross(s.positions[ix[(i + 1) % ix.size()]]);
    for (size_t i = 0; i < ix.size(); ++i) {
      const Vec3& a = s.positions[ix[i]];
      const Vec3& b = s.positions[ix[(i + 1) % ix.size()]];
      const Vec3& c = s.positions[ix[(i + 2) % ix.size()]];
      if ((b - a).cross(c - b).dot(normal) < 0.0) return false;
    }
    return true;
  }
  struct Face {
    size_t line;
    std::vector<int64_t> refs;
    size_t sub;
  };
  std::string who_;
  std::vector<SourceSubMesh> subs_;
  bool open_ = false;  // faces go to subs_.back()
  std::vector<Face> faces_;
  std::string material_, group_;
};

}  // namespace

std::vector<SourceSubMesh> read_obj(const std::string& path, const std::string& who) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw std::runtime_error(who + ": cannot read the file");
  ObjParser parser(who);
  size_t begin = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;  // a UTF-8 byte order mark
  for (size_t line = 1; begin < text.size(); ++line) {
    size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string_view l(text.data() + begin, end - begin);
    begin = end + 1;
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    for (const char ch : l.substr(0, l.find('#'))) {
      const unsigned char c = static_cast<unsigned char>(ch);
      if ((c < 0x20 && c != '\t') || c == 0x7f)
        parser.fail(line, "control byte 0x" + std::string{"0123456789abcdef"[c >> 4], "0123456789abcdef"[c & 15]} +
                              " (an OBJ line is text separated by spaces or tabs)");
    }
    Statement st{line, {}};
    for (size_t i = 0; i < l.size();) {
      const unsigned char c = static_cast<unsigned char>(l[i]);
      if (c == '#') break;
      if (c == ' ' || c == '\t') {
        ++i;
        continue;
      }
      if (c == '\\' && l.find_first_not_of(" \t", i + 1) == std::string_view::npos)
        parser.fail(line, "a line continued with '\\' (not supported: join the lines)");
      const size_t j = std::min(l.find_first_of(" \t#", i), l.size());
      st.words.push_back(l.substr(i, j - i));
      i = j;
    }
    if (!st.words.empty()) parser.statement(st);
  }
  return parser.finish();
}

}  // namespace despin::geometry
