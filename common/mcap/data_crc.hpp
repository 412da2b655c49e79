// The data-section CRC of an MCAP file: DataEnd.data_section_crc is the CRC-32 of every byte
// from the leading magic up to the DataEnd record. Chunk CRCs cover only chunk contents; this
// one also covers the Header, Schemas, Channels and loose records, so a reader that analyses
// a recording checks it (despin report, despin-replay), unless told --ignore-crc.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace despin::mcap {

enum class DataCrcState {
  kMatch,       // recorded and equal
  kMismatch,    // recorded and different: some byte of the data section is corrupt
  kNotRecorded, // DataEnd holds 0 (the writer did not compute it)
  kNoDataEnd,   // no intact DataEnd record (truncated file)
};

struct DataCrcCheck {
  DataCrcState state = DataCrcState::kNoDataEnd;
  std::uint32_t recorded = 0;
  std::uint32_t computed = 0;
  std::uint64_t data_end_offset = 0;
};

// Walks the records from the Header to DataEnd and compares the CRCs.
DataCrcCheck check_data_crc(std::span<const std::uint8_t> file);

// "match", "mismatch", "not recorded", "no DataEnd".
const char* to_string(DataCrcState s);

// Throws FormatError "<name>: DataEnd data_section_crc mismatch (recorded 0x…, computed 0x…):
// the data section is corrupt; --ignore-crc reads it anyway (forensics)" on a mismatch.
// A file without a DataEnd or without a recorded CRC passes here (the Reader refuses the
// former; the latter is allowed by the specification).
void require_data_crc(std::span<const std::uint8_t> file, const std::string& name);

}  // namespace despin::mcap
