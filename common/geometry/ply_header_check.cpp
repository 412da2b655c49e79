// PLY structure check before assimp (see ply_header_check.hpp).
#include "geometry/ply_header_check.hpp"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace despin::geometry {
namespace {

enum class Format { kAscii, kBinaryLittle, kBinaryBig };

struct Property {
  std::string name;
  int size = 0;             // bytes of the scalar (or of each list item)
  bool is_list = false;
  int count_size = 0;       // bytes of the list count
  bool count_signed = false;
  bool items_integral = false;
};

struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
};

// Byte size of a PLY scalar type name; 0 for an unknown name. `integral` is set for integers.
int type_size(const std::string& t, bool& integral, bool& is_signed) {
  struct T { const char* name; int size; bool integral; bool is_signed; };
  static const T kTypes[] = {
      {"char", 1, true, true},    {"uchar", 1, true, false},   {"int8", 1, true, true},
      {"uint8", 1, true, false},  {"short", 2, true, true},    {"ushort", 2, true, false},
      {"int16", 2, true, true},   {"uint16", 2, true, false},  {"int", 4, true, true},
      {"uint", 4, true, false},   {"int32", 4, true, true},    {"uint32", 4, true, false},
      {"float", 4, false, true},  {"float32", 4, false, true}, {"double", 8, false, true},
      {"float64", 8, false, true}};
  for (const T& k : kTypes)
    if (t == k.name) {
      integral = k.integral;
      is_signed = k.is_signed;
      return k.size;
    }
  return 0;
}

class PlyCheck {
 public:
  PlyCheck(const std::string& path, std::string data) : who_("mesh '" + path + "': PLY "), data_(std::move(data)) {}

  void run() {
    parse_header();
    if (format_ == Format::kAscii) walk_ascii();
    else walk_binary();
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw std::runtime_error(who_ + where + ": " + what);
  }
  std::string header_line() const { return "header line " + std::to_string(line_); }

  // The first byte of `line` from `from` that is a control byte other than a tab, or -1.
  static int control_byte(const std::string& line, size_t from) {
    for (size_t i = from; i < line.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(line[i]);
      if ((c < 0x20 && c != '\t') || c == 0x7f) return c;
    }
    return -1;
  }
  static std::string hex(int c) {
    static const char* digits = "0123456789abcdef";
    return std::string("0x") + digits[(c >> 4) & 0xf] + digits[c & 0xf];
  }

  static std::vector<std::string> words(const std::string& line) {
    std::istringstream s(line);
    return {std::istream_iterator<std::string>(s), std::istream_iterator<std::string>()};
  }

  static bool parse_count(const std::string& s, long long& out) {
    if (s.empty() || !std::isdigit(static_cast<unsigned char>(s[0]))) return false;
    errno = 0;
    char* end = nullptr;
    out = std::strtoll(s.c_str(), &end, 10);
    return *end == '\0' && errno == 0;
  }

  void parse_header() {
    size_t pos = 0;
    bool have_format = false;
    while (true) {
      const size_t nl = data_.find('\n', pos);
      if (nl == std::string::npos || nl + 1 > kMaxPlyHeaderBytes)
        fail("header", data_.size() < kMaxPlyHeaderBytes && nl == std::string::npos
                           ? "no end_header line (truncated file?)"
                           : "no end_header within the first " +
                                 std::to_string(kMaxPlyHeaderBytes) + " bytes");
      std::string line = data_.substr(pos, nl - pos);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      pos = nl + 1;
      ++line_;
      if (line.find('\0') != std::string::npos) fail(header_line(), "contains a NUL byte");
      // Our words() splits at any isspace byte, assimp only at spaces and tabs: a form feed
      // inside "property float y" made the two read different headers (found by fuzzing).
      if (const int c = control_byte(line, 0); c >= 0)
        fail(header_line(), "control byte " + hex(c) + " (a PLY header is text separated by spaces or tabs)");
      const auto w = words(line);
      if (line_ == 1) {
        if (w.size() != 1 || w[0] != "ply") fail(header_line(), "the file must start with 'ply'");
        continue;
      }
      if (w.empty()) fail(header_line(), "empty line in the header");
      const std::string& key = w[0];
      if (key == "comment" || key == "obj_info") continue;
      if (key == "format") {
        if (have_format || w.size() != 3 || w[2] != "1.0")
          fail(header_line(), "expected one 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
        if (w[1] == "ascii") format_ = Format::kAscii;
        else if (w[1] == "binary_little_endian") format_ = Format::kBinaryLittle;
        else if (w[1] == "binary_big_endian") format_ = Format::kBinaryBig;
        else fail(header_line(), "unknown format '" + w[1] + "'");
        have_format = true;
        continue;
      }
      if (!have_format) fail(header_line(), "'" + key + "' before the format line");
      if (key == "element") {
        long long n = 0;
        if (w.size() != 3 || !parse_count(w[2], n))
          fail(header_line(), "expected 'element <name> <count>' with a count >= 0");
        // Every element takes at least one byte (binary) or one token (ASCII) per property.
        if (n > static_cast<long long>(data_.size()))
          fail(header_line(), "element " + w[1] + " claims " + w[2] + " items in a file of " +
                                  std::to_string(data_.size()) + " bytes");
        elements_.push_back({w[1], n, {}});
        continue;
      }
      if (key == "property") {
        if (elements_.empty()) fail(header_line(), "property before any element");
        Property p;
        bool integral = false, is_signed = false;
        if (w.size() == 5 && w[1] == "list") {
          p.is_list = true;
          p.count_size = type_size(w[2], integral, p.count_signed);
          if (p.count_size == 0 || !integral)
            fail(header_line(), "list count type '" + w[2] + "' must be an integer type");
          p.size = type_size(w[3], integral, is_signed);
          if (p.size == 0) fail(header_line(), "unknown list item type '" + w[3] + "'");
          p.items_integral = integral;
          p.name = w[4];
        } else if (w.size() == 3) {
          p.size = type_size(w[1], integral, is_signed);
          if (p.size == 0) fail(header_line(), "unknown property type '" + w[1] + "'");
          p.name = w[2];
        } else {
          fail(header_line(), "expected 'property <type> <name>' or 'property list <count type> <item type> <name>'");
        }
        elements_.back().properties.push_back(p);
        continue;
      }
      if (key == "end_header") {
        if (w.size() != 1) fail(header_line(), "text after end_header");
        body_ = pos;
        break;
      }
      fail(header_line(), "unknown keyword '" + key + "'");
    }
    if (!have_format) fail("header", "no format line");
    for (const Element& e : elements_)
      if (e.count > 0 && e.properties.empty()) fail("header", "element " + e.name + " has no properties");
    const Element* v = find("vertex");
    const Element* f = find("face");
    if (v == nullptr || f == nullptr) fail("header", "needs a vertex and a face element");
    for (const char* axis : {"x", "y", "z"})
      if (std::none_of(v->properties.begin(), v->properties.end(),
                       [&](const Property& p) { return p.name == axis && !p.is_list; }))
        fail("header", std::string("vertex element has no scalar property ") + axis);
    if (std::none_of(f->properties.begin(), f->properties.end(), [&](const Property& p) {
          return is_index_list(*f, p);
        }))
      fail("header", "face element has no integer 'vertex_indices' list");
    vertex_count_ = v->count;
  }

  const Element* find(const std::string& name) const {
    for (const Element& e : elements_)
      if (e.name == name) return &e;
    return nullptr;
  }

  static bool is_index_list(const Element& e, const Property& p) {
    return e.name == "face" && p.is_list && p.items_integral &&
           (p.name == "vertex_indices" || p.name == "vertex_index");
  }

  void check_face(const Element& e, long long item, long long count) const {
    if (count < 3 || count > kMaxPlyFaceIndices)
      fail("element " + e.name + " " + std::to_string(item),
           std::to_string(count) + " vertex indices; allowed [3, " +
               std::to_string(kMaxPlyFaceIndices) + "]");
  }
  void check_index(const Element& e, long long item, long long index) const {
    if (index < 0 || index >= vertex_count_)
      fail("element " + e.name + " " + std::to_string(item),
           "vertex index " + std::to_string(index) + " out of range [0, " +
               std::to_string(vertex_count_) + ")");
  }

  // Reads an integer of `size` bytes at `at` in the file's byte order.
  long long read_int(size_t at, int size, bool is_signed) const {
    uint64_t u = 0;
    for (int k = 0; k < size; ++k) {
      const int shift = format_ == Format::kBinaryLittle ? 8 * k : 8 * (size - 1 - k);
      u |= static_cast<uint64_t>(static_cast<unsigned char>(data_[at + k])) << shift;
    }
    if (is_signed && size < 8 && (u >> (8 * size - 1)) != 0) return static_cast<long long>(u) - (1LL << (8 * size));
    return static_cast<long long>(u);
  }

  void walk_binary() const {
    size_t at = body_;
    // assimp 5.2 skips whitespace after end_header even in binary files, so a body starting
    // with such a byte is read shifted (found by fuzzing: it then aborts in Triangulate).
    if (at < data_.size() && std::isspace(static_cast<unsigned char>(data_[at])))
      fail("body", "starts with a whitespace byte after end_header, which assimp would skip "
                   "(misreading the binary data)");
    for (const Element& e : elements_) {
      for (long long i = 0; i < e.count; ++i) {
        for (const Property& p : e.properties) {
          auto need = [&](size_t bytes) {
            if (bytes > data_.size() - at)
              fail("element " + e.name + " " + std::to_string(i),
                   "ends past the end of the file (" + std::to_string(data_.size()) +
                       " bytes; truncated?)");
          };
          if (!p.is_list) {
            need(static_cast<size_t>(p.size));
            at += static_cast<size_t>(p.size);
            continue;
          }
          need(static_cast<size_t>(p.count_size));
          const long long n = read_int(at, p.count_size, p.count_signed);
          at += static_cast<size_t>(p.count_size);
          const bool faces = is_index_list(e, p);
          if (faces) check_face(e, i, n);
          else if (n < 0) fail("element " + e.name + " " + std::to_string(i), "negative list length");
          if (static_cast<unsigned long long>(n) > (data_.size() - at) / static_cast<size_t>(p.size))
            need(data_.size() - at + 1);
          for (long long k = 0; k < n; ++k) {
            if (faces) check_index(e, i, read_int(at, p.size, true));
            at += static_cast<size_t>(p.size);
          }
        }
      }
    }
    if (at != data_.size())
      fail("body", std::to_string(data_.size() - at) + " bytes after the last element (a binary "
                   "body must end where its elements end)");
  }

  void walk_ascii() const {
    // assimp reads an ASCII body as a C string: a NUL ends it early, and the truncated faces
    // then abort it (found by fuzzing: "0\0 0 0" passed as the number 0).
    if (const size_t nul = data_.find('\0', body_); nul != std::string::npos)
      fail("body", "NUL byte at offset " + std::to_string(nul) + " (an ASCII body is text)");
    // The same for the other control bytes assimp and istream split differently.
    for (size_t at = body_; at < data_.size(); ++at) {
      const unsigned char c = static_cast<unsigned char>(data_[at]);
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
        fail("body", "control byte " + hex(c) + " at offset " + std::to_string(at) +
                         " (an ASCII body is numbers separated by spaces, tabs and line ends)");
      // assimp ends a line at a lone CR, our line reader does not (found by fuzzing: "0 1 \r 0"
      // as a vertex shifted every later item and aborted assimp's post-processing).
      if (c == '\r' && (at + 1 == data_.size() || data_[at + 1] != '\n'))
        fail("body", "carriage return at offset " + std::to_string(at) +
                         " not followed by a line feed (a line ends with LF or CR LF)");
    }
    // assimp reads one item per line: a value left over on a line is dropped and the next
    // line read as the next item, so a face line can become a face of 0 indices that aborts
    // assimp's post-processing (found by fuzzing: "0 0 0 3" as a vertex). Each item must
    // therefore be exactly one line holding exactly its values.
    std::istringstream body(data_.substr(body_));
    std::istringstream in;  // the current item's line
    std::string line, token;
    auto start_item = [&](const Element& e, long long i) {
      if (!std::getline(body, line))
        fail("element " + e.name + " " + std::to_string(i), "the file ends before this item (truncated?)");
      if (!line.empty() && line.back() == '\r') line.pop_back();
      in.clear();
      in.str(line);
    };
    auto end_item = [&](const Element& e, long long i) {
      if (in >> token)
        fail("element " + e.name + " " + std::to_string(i),
             "'" + token + "' after the item's last value (an ASCII PLY item is exactly one line)");
    };
    auto next = [&](const Element& e, long long i) {
      if (!(in >> token))
        fail("element " + e.name + " " + std::to_string(i),
             body.eof() ? "the file ends before this item (truncated?)"
                        : "the line ends before the item's last value (an ASCII PLY item is exactly one line)");
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (*end != '\0' || errno == ERANGE)
        fail("element " + e.name + " " + std::to_string(i), "'" + token + "' is not a number");
      return v;
    };
    for (const Element& e : elements_) {
      for (long long i = 0; i < e.count; ++i) {
        start_item(e, i);
        for (const Property& p : e.properties) {
          if (!p.is_list) {
            next(e, i);
            continue;
          }
          const double n = next(e, i);
          const bool faces = is_index_list(e, p);
          // The range first: casting 4e61 to an integer is undefined (found by fuzzing).
          if (!(n >= 0 && n <= 1e9) || n != std::floor(n))
            fail("element " + e.name + " " + std::to_string(i), "list length '" + token + "' is not a count");
          // Digits only: assimp reads a list count as an unsigned decimal and stops at a sign or a
          // point, so "+3" was 3 to this check and something else to assimp, whose
          // triangulation then aborted (found by fuzzing in CI).
          if (token.find_first_not_of("0123456789") != std::string::npos)
            fail("element " + e.name + " " + std::to_string(i), "list length '" + token +
                 "' is not a count (digits only)");
          if (faces) check_face(e, i, static_cast<long long>(n));
          for (long long k = 0; k < static_cast<long long>(n); ++k) {
            const double v = next(e, i);
            if (faces) {
              if (!(std::fabs(v) < 9e15))  // beyond every count, and castable
                fail("element " + e.name + " " + std::to_string(i), "vertex index '" + token +
                     "' out of range [0, " + std::to_string(vertex_count_) + ")");
              if (v != std::floor(v) || token.find_first_not_of("0123456789", token[0] == '-' ? 1 : 0) != std::string::npos)
                fail("element " + e.name + " " + std::to_string(i), "vertex index '" + token +
                     "' is not an integer (an optional '-', then digits)");
              check_index(e, i, static_cast<long long>(v));
            }
          }
        }
        end_item(e, i);
      }
    }
  }

  std::string who_;
  std::string data_;
  Format format_ = Format::kAscii;
  std::vector<Element> elements_;
  size_t body_ = 0;
  int line_ = 0;
  long long vertex_count_ = 0;
};

}  // namespace

bool looks_like_ply(const std::string& path) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".ply") return true;
  std::ifstream in(path, std::ios::binary);
  char magic[3] = {0, 0, 0};
  in.read(magic, 3);
  return in.gcount() == 3 && std::memcmp(magic, "ply", 3) == 0;
}

void check_ply_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("mesh '" + path + "': cannot open");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  PlyCheck(path, std::move(data)).run();
}

}  // namespace despin::geometry
