// A reader of plain XCDR1 (the encoding of despin's @final types, docs/dds.md): the 4-byte
// encapsulation header (00 01 = little endian, 00 00 = big endian), then each field aligned to
// its own size counted from the end of that header. No DDS here: the derived channels decode
// the raw samples the recorder and console take (derived_channels.hpp).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>

namespace despin::foxglove {

class CdrReader {
 public:
  explicit CdrReader(std::span<const std::uint8_t> bytes) : b_(bytes) {
    if (b_.size() < 4 || b_[0] != 0 || b_[1] > 1)
      throw std::runtime_error("not XCDR1 (encapsulation header 00 00 or 00 01 expected)");
    swap_ = (b_[1] == 1) != (std::endian::native == std::endian::little);
    pos_ = 4;
  }

  template <class T>
  T get() {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
    align(sizeof(T));
    need(sizeof(T));
    T v;
    if (swap_ && sizeof(T) > 1) {
      std::uint8_t tmp[sizeof(T)];
      for (std::size_t i = 0; i < sizeof(T); ++i) tmp[i] = b_[pos_ + sizeof(T) - 1 - i];
      std::memcpy(&v, tmp, sizeof(T));
    } else {
      std::memcpy(&v, b_.data() + pos_, sizeof(T));
    }
    pos_ += sizeof(T);
    return v;
  }
  double f64() { return get<double>(); }
  std::uint64_t u64() { return get<std::uint64_t>(); }
  std::uint32_t u32() { return get<std::uint32_t>(); }
  std::int32_t i32() { return get<std::int32_t>(); }
  bool boolean() { return get<std::uint8_t>() != 0; }
  template <std::size_t N>
  void f64s(double (&out)[N]) {
    for (auto& v : out) v = f64();
  }
  // A string: uint32 length including the terminating NUL, then the bytes.
  std::string str() {
    const std::uint32_t n = u32();
    need(n);
    if (n == 0 || b_[pos_ + n - 1] != 0) throw std::runtime_error("CDR string without its NUL terminator");
    std::string s(reinterpret_cast<const char*>(b_.data() + pos_), n - 1);
    pos_ += n;
    return s;
  }
  void skip_f64(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) f64();
  }

 private:
  void align(std::size_t n) { pos_ = 4 + (pos_ - 4 + n - 1) / n * n; }
  void need(std::size_t n) const {
    if (pos_ > b_.size() || b_.size() - pos_ < n) throw std::runtime_error("CDR sample ends early");
  }
  std::span<const std::uint8_t> b_;
  std::size_t pos_ = 0;
  bool swap_ = false;
};

}  // namespace despin::foxglove
