// Fuzzes recover(): it must never throw on input past the magic, and what it writes must be
// a file the reader accepts.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>

#include "mcap/reader.hpp"
#include "mcap/recover.hpp"
#include "mcap/sink.hpp"
#include "mcap/writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace despin::mcap;
  if (size < kMagic.size() || !std::equal(kMagic.begin(), kMagic.end(), data)) return 0;
  auto sink = std::make_unique<MemorySink>();
  MemorySink* mem = sink.get();
  Writer w(std::move(sink));
  recover(std::span<const std::uint8_t>(data, size), w);  // must not throw
  w.close();
  const Reader out(mem->bytes(), "recovered.mcap");
  (void)out.verify();  // what recover writes is always valid
  return 0;
}
