#pragma once

#include <cstdint>
#include <memory>

#include "mcap/despin_schemas.hpp"
#include "mcap/writer.hpp"

namespace mcaptest {

using namespace despin::mcap;

// A CDR-like payload: encapsulation 00 01 00 00 then bytes that depend on (channel, i).
inline Bytes payload(std::uint16_t channel, std::uint32_t i, std::size_t size = 64) {
  Bytes b = {0x00, 0x01, 0x00, 0x00};
  for (std::size_t k = 4; k < size; ++k) b.push_back(static_cast<std::uint8_t>(channel * 31 + i * 7 + k));
  return b;
}

// Writes n messages alternating over the TwinState and PulseResult channels into memory.
inline Bytes write_file(std::uint32_t n, WriterOptions opt, std::uint16_t* channels = nullptr) {
  auto sink = std::make_unique<MemorySink>();
  MemorySink* mem = sink.get();
  Writer w(std::move(sink), opt);
  const auto s1 = w.add_schema(despin_schema("TwinState"));
  const auto s2 = w.add_schema(despin_schema("PulseResult"));
  const auto c1 = w.add_channel(despin_channel("TwinState", s1));
  const auto c2 = w.add_channel(despin_channel("PulseResult", s2));
  if (channels) { channels[0] = c1; channels[1] = c2; }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint16_t ch = (i % 2) ? c2 : c1;
    const Bytes p = payload(ch, i, 40 + i % 50);
    w.write(MessageRef{ch, i / 2, 1'000'000'000ull + i * 1000ull, 999'000'000ull + i * 1000ull, p});
  }
  w.close();
  return mem->bytes();
}

}  // namespace mcaptest
