// Rebuilds a complete MCAP file from a damaged one (typically cut short by kill -9 or a
// full disk): walks the data section from the start, keeps every Schema and Channel and
// every Chunk that is complete with a matching CRC (and any loose Message), stops at the
// first record that runs past the end of the input, and writes a fresh file with
// indexes, statistics and summary. Never throws on damaged input past the Header; memory is
// bounded by the input size (chunk decompression grows with the real output, never with a
// header's claim). What no CRC vouches for is counted in unverified_records.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "mcap/data_crc.hpp"
#include "mcap/message_sink.hpp"
#include "mcap/writer.hpp"

namespace despin::mcap {

struct RecoverReport {
  std::uint64_t input_bytes = 0;
  std::uint64_t bytes_used = 0;         // input bytes up to the last intact record
  std::uint64_t chunks_kept = 0;
  std::uint64_t chunks_dropped = 0;     // complete in length but corrupt (CRC, zstd)
  std::uint64_t messages = 0;
  std::uint64_t messages_orphaned = 0;  // on a channel never defined: cannot be kept
  bool reached_data_end = false;        // input had an intact DataEnd: nothing lost
  std::string stop_reason;
  // The input's data-section CRC. Schema, Channel and Message records outside chunks (and
  // inside chunks without an uncompressed_crc) have no CRC of their own: unless the data CRC
  // matches they are kept but unverified, and the output is not complete.
  DataCrcState data_crc = DataCrcState::kNoDataEnd;
  std::uint64_t unverified_records = 0;
  bool complete() const { return reached_data_end && data_crc != DataCrcState::kMismatch && unverified_records == 0; }
};

// The output of recover always ends with one Metadata record of this name: the report's
// figures as strings (input_bytes, bytes_used, chunks_kept, chunks_dropped, messages,
// messages_orphaned, stop_reason, data_crc, unverified_records, complete) and "unverified",
// one line per record no CRC vouches for ("schema 1 despin::TwinState", "channel
// despin_TwinState", "message despin_TwinState sequence 5 log_time_ns 123"; empty when none;
// the list stops growing at 1 MiB, the count stays exact). A reader of the recovered file
// alone sees what it may not trust.
inline constexpr const char* kRecoverMetadataName = "despin.recover";
Metadata recover_metadata(const RecoverReport& rep, const std::string& unverified);

// Throws FormatError only when the input does not even start with the MCAP magic.
RecoverReport recover(std::span<const std::uint8_t> input, MessageSink& out);
RecoverReport recover_file(const std::string& in_path, const std::string& out_path, WriterOptions options = {});

}  // namespace despin::mcap
