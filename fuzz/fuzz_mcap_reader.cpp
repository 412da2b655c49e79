// Fuzzes the MCAP reader as despin report and despin-replay use it: open, data CRC, verify,
// every message. Any input must end in FormatError (or a readable file).
#include <cstddef>
#include <cstdint>

#include "mcap/data_crc.hpp"
#include "mcap/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace despin::mcap;
  try {
    const Reader r(Bytes(data, data + size), "fuzz.mcap");
    require_data_crc(r.bytes(), "fuzz.mcap");
    std::uint64_t n = 0;
    r.for_each_message([&](const Channel&, const Message& m) { n += m.data.size(); });
    for (const auto& [id, c] : r.channels()) (void)r.messages_by_index(id);
    (void)r.verify();
  } catch (const FormatError&) {
  }
  return 0;
}
