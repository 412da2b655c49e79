// Chunk decompression (declared in reader.hpp). Memory follows what zstd actually produces,
// never what a chunk header claims: a corrupt uncompressed_size of 8 GiB in a 177 KB file
// costs nothing, and no claim beyond zstd's own ceiling is believed at all.
#include <zstd.h>

#include <algorithm>
#include <memory>

#include "mcap/reader.hpp"

namespace despin::mcap {
namespace {

// A zstd block of at most 128 KiB takes at least 4 bytes (an RLE block), so no frame expands
// more than 32768-fold; a frame header adds at most 18 bytes.
constexpr std::uint64_t kZstdMaxExpansion = 32768;

Bytes zstd_decompress(const ChunkHeader& chunk, const std::string& at) {
  const std::uint64_t claim = chunk.uncompressed_size;
  if (claim / kZstdMaxExpansion > chunk.records.size())
    throw FormatError(at + ": uncompressed_size " + std::to_string(claim) + " for " +
                      std::to_string(chunk.records.size()) +
                      " compressed bytes is beyond zstd's 32768:1 ceiling (corrupt header)");
  std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> ctx(ZSTD_createDCtx(), ZSTD_freeDCtx);
  if (!ctx) throw FormatError(at + ": zstd: cannot create a decompression context");
  ZSTD_inBuffer in{chunk.records.data(), chunk.records.size(), 0};
  Bytes out(static_cast<std::size_t>(std::min<std::uint64_t>(claim, std::uint64_t{1} << 20)));
  std::size_t produced = 0;
  std::uint8_t overflow = 0;  // one byte past the claim, to detect a longer output
  while (true) {
    const bool full = produced == out.size();
    if (full && out.size() < claim)
      out.resize(static_cast<std::size_t>(std::min<std::uint64_t>(claim, 2 * out.size())));
    ZSTD_outBuffer o = produced < out.size() ? ZSTD_outBuffer{out.data() + produced, out.size() - produced, 0}
                                             : ZSTD_outBuffer{&overflow, 1, 0};
    const bool probing = produced == out.size();
    const std::size_t in_before = in.pos;
    const std::size_t r = ZSTD_decompressStream(ctx.get(), &o, &in);
    if (ZSTD_isError(r)) throw FormatError(at + ": zstd: " + ZSTD_getErrorName(r));
    if (probing && o.pos > 0)
      throw FormatError(at + ": records decompress to more than uncompressed_size " + std::to_string(claim));
    if (!probing) produced += o.pos;
    if (r == 0 && in.pos == in.size) break;  // last frame complete, input consumed
    if (r != 0 && o.pos == 0 && in.pos == in_before)
      throw FormatError(at + ": zstd: truncated frame (" + std::to_string(produced) + " of " +
                        std::to_string(claim) + " bytes decompressed)");
  }
  out.resize(produced);
  return out;
}

}  // namespace

Bytes decompress_chunk(const ChunkHeader& chunk, std::uint64_t file_offset) {
  const std::string at = "Chunk at offset " + std::to_string(file_offset);
  Bytes out;
  if (chunk.compression.empty()) {
    out.assign(chunk.records.begin(), chunk.records.end());
  } else if (chunk.compression == "zstd") {
    out = zstd_decompress(chunk, at);
  } else {
    throw FormatError(at + ": compression \"" + chunk.compression + "\" not supported (zstd or none)");
  }
  if (out.size() != chunk.uncompressed_size)
    throw FormatError(at + ": uncompressed_size field " + std::to_string(chunk.uncompressed_size) + ", records hold " +
                      std::to_string(out.size()) + " bytes");
  if (chunk.uncompressed_crc != 0 && crc32(out) != chunk.uncompressed_crc)
    throw FormatError(at + ": uncompressed_crc mismatch");
  return out;
}

}  // namespace despin::mcap
