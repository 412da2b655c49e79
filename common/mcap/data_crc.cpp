// Data-section CRC (see data_crc.hpp).
#include "mcap/data_crc.hpp"

#include <cstdio>

#include "mcap/records.hpp"

namespace despin::mcap {
namespace {

std::string hex(std::uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08x", v);
  return b;
}

}  // namespace

DataCrcCheck check_data_crc(std::span<const std::uint8_t> file) {
  DataCrcCheck c;
  if (file.size() < kMagic.size()) return c;
  std::size_t p = kMagic.size();
  RecordView rec{};
  while (true) {
    const std::size_t at = p;
    if (!next_record(file, p, rec) || rec.op == Op::Footer) return c;
    if (rec.op != Op::DataEnd) continue;
    c.data_end_offset = at;
    try {
      c.recorded = decode_data_end(rec.content);
    } catch (const FormatError&) {
      return c;  // a DataEnd too short to hold its CRC is no DataEnd
    }
    c.computed = crc32(file.subspan(0, at));
    c.state = c.recorded == 0 ? DataCrcState::kNotRecorded
              : c.recorded == c.computed ? DataCrcState::kMatch
                                         : DataCrcState::kMismatch;
    return c;
  }
}

const char* to_string(DataCrcState s) {
  switch (s) {
    case DataCrcState::kMatch: return "match";
    case DataCrcState::kMismatch: return "mismatch";
    case DataCrcState::kNotRecorded: return "not recorded";
    case DataCrcState::kNoDataEnd: return "no DataEnd";
  }
  return "?";
}

void require_data_crc(std::span<const std::uint8_t> file, const std::string& name) {
  const DataCrcCheck c = check_data_crc(file);
  if (c.state != DataCrcState::kMismatch) return;
  throw FormatError(name + ": DataEnd data_section_crc mismatch at offset " +
                    std::to_string(c.data_end_offset) + " (recorded " + hex(c.recorded) +
                    ", computed " + hex(c.computed) +
                    "): the data section is corrupt; --ignore-crc reads it anyway (forensics)");
}

}  // namespace despin::mcap
