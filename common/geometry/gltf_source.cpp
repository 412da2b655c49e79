// Reading a .gltf / .glb container and sizing its buffers' sources (see gltf_source.hpp).
#include "geometry/gltf_source.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace despin::geometry::gltf {
namespace {

constexpr uint64_t kMaxFileBytes = uint64_t{256} << 20;
constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A; // "JSON"
constexpr uint32_t kBinChunk = 0x004E4942;  // "BIN\0"

uint32_t le32(const std::string& b, size_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<size_t>(i)]);
  return v;
}

bool ends_with_lower(const std::string& path, const std::string& ext) {
  if (path.size() < ext.size()) return false;
  for (size_t i = 0; i < ext.size(); ++i) {
    const char c = path[path.size() - ext.size() + i];
    if ((c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c) != ext[i]) return false;
  }
  return true;
}

int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+' || c == '/') return 62;
  return -1;
}

}  // namespace

void fail(const std::string& who, const std::string& field, const std::string& what) {
  throw std::runtime_error(who + ": glTF " + (field.empty() ? "" : field + ": ") + what);
}

Container read_container(const std::string& path, const std::string& who) {
  Container c;
  c.directory = std::filesystem::path(path).parent_path().string();
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) fail(who, "", "cannot read the file size: " + ec.message());
  if (size > kMaxFileBytes)
    fail(who, "", "file of " + std::to_string(size) + " bytes; allowed at most " +
                      std::to_string(kMaxFileBytes) + " (256 MiB)");
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!ends_with_lower(path, ".glb")) {
    c.json = std::move(bytes);
    return c;
  }
  const std::string n = std::to_string(bytes.size());
  if (bytes.size() < 20) fail(who, "GLB header", "file of " + n + " bytes; needs at least 20");
  if (le32(bytes, 0) != kGlbMagic) fail(who, "GLB header", "magic is not \"glTF\"");
  if (le32(bytes, 4) != 2)
    fail(who, "GLB header", "version " + std::to_string(le32(bytes, 4)) + "; allowed 2");
  if (le32(bytes, 8) != bytes.size())
    fail(who, "GLB header", "length " + std::to_string(le32(bytes, 8)) + " but the file has " + n +
                                " bytes");
  const uint64_t json_bytes = le32(bytes, 12);
  if (le32(bytes, 16) != kJsonChunk) fail(who, "GLB chunk 0", "type is not JSON");
  if (20 + json_bytes > bytes.size())
    fail(who, "GLB chunk 0", "length " + std::to_string(json_bytes) + " runs past the end of the " +
                                 n + "-byte file");
  c.json = bytes.substr(20, json_bytes);
  const uint64_t next = 20 + json_bytes;
  if (next == bytes.size()) return c;
  if (next + 8 > bytes.size())
    fail(who, "GLB chunk 1", "header cut off at the end of the " + n + "-byte file");
  const uint64_t bin_bytes = le32(bytes, next);
  if (le32(bytes, next + 4) != kBinChunk) fail(who, "GLB chunk 1", "type is not BIN");
  if (next + 8 + bin_bytes != bytes.size())
    fail(who, "GLB chunk 1", "length " + std::to_string(bin_bytes) + " but " +
                                 std::to_string(bytes.size() - next - 8) + " bytes follow its header");
  c.bin_chunk_bytes = bin_bytes;
  return c;
}

uint64_t uri_bytes(const Container& c, const std::string& uri, const std::string& field,
                   const std::string& who) {
  if (uri.rfind("data:", 0) == 0) {
    const size_t comma = uri.find(',');
    const std::string marker = ";base64";
    if (comma == std::string::npos || comma < marker.size() ||
        uri.compare(comma - marker.size(), marker.size(), marker) != 0)
      fail(who, field, "a data URI must be \"data:<type>;base64,<data>\"");
    const size_t n = uri.size() - comma - 1;
    size_t padding = 0;
    for (size_t i = comma + 1; i < uri.size(); ++i) {
      const char ch = uri[i];
      if (ch == '=' && i + 2 >= uri.size() && n % 4 == 0) {
        ++padding;
        continue;
      }
      if (base64_value(ch) < 0 || padding > 0)
        fail(who, field, "byte " + std::to_string(i) + " of the data URI is not base64");
    }
    if (n % 4 != 0)
      fail(who, field, "base64 data of " + std::to_string(n) + " characters; must be a multiple of 4");
    return n / 4 * 3 - padding;
  }
  if (uri.empty() || uri.find('\0') != std::string::npos || uri.find(':') != std::string::npos)
    fail(who, field, "\"" + uri + "\" is neither a base64 data URI nor a relative file name");
  const std::filesystem::path p = std::filesystem::path(c.directory) / uri;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec))
    fail(who, field, "'" + p.string() + "' is not a regular file");
  return std::filesystem::file_size(p, ec);
}

}  // namespace despin::geometry::gltf
