// Sequence-length pre-check of MeritMap and the rejected-sample count (see safe_type.hpp).
#include "dds/safe_type.hpp"

#include <cstring>

namespace despin::dds::detail {
namespace {

// Reads XCDR1 (plain CDR) fields of a payload: alignment relative to the byte after the
// 4-byte encapsulation header, byte order from the header.
class CdrScan {
 public:
  explicit CdrScan(const eprosima::fastrtps::rtps::SerializedPayload_t& p)
      : data_(p.data), size_(p.length), ok_(p.length >= 4 && p.data != nullptr) {
    if (ok_) little_ = (p.data[1] & 1) != 0;
  }
  bool skip(std::uint32_t size, std::uint32_t align) {
    if (!ok_) return false;
    const std::uint32_t rel = pos_ - 4;
    pos_ += (align - rel % align) % align;
    if (pos_ > size_ || size > size_ - pos_) return ok_ = false;
    pos_ += size;
    return true;
  }
  bool u32(std::uint32_t& v) {
    const std::uint32_t at = pos_ + (4 - (pos_ - 4) % 4) % 4;
    if (!skip(4, 4)) return false;
    const std::uint8_t* b = data_ + at;
    v = little_ ? (b[0] | b[1] << 8 | b[2] << 16 | static_cast<std::uint32_t>(b[3]) << 24)
                : (b[3] | b[2] << 8 | b[1] << 16 | static_cast<std::uint32_t>(b[0]) << 24);
    return true;
  }
  // A sequence (or string) of `count` elements of `element` bytes each must fit.
  bool elements(std::uint32_t element) {
    std::uint32_t count = 0;
    if (!u32(count)) return false;
    if (count != 0 && static_cast<std::uint64_t>(count) * element > size_ - pos_) return ok_ = false;
    return skip(count * element, element);
  }

 private:
  const std::uint8_t* data_;
  std::uint32_t size_;
  std::uint32_t pos_ = 4;
  bool ok_;
  bool little_ = true;
};

}  // namespace

template <>
bool sequences_fit<::despin::MeritMap>(const eprosima::fastrtps::rtps::SerializedPayload_t& payload) {
  CdrScan c(payload);
  // seq (u64), t_s (f64), target_id (string), n (u32), pixel_pitch_rad (f64), merit, valid.
  return c.skip(8, 8) && c.skip(8, 8) && c.elements(1) && c.skip(4, 4) && c.skip(8, 8) &&
         c.elements(4) && c.elements(1);
}

std::atomic<std::uint64_t>& rejected_counter() {
  static std::atomic<std::uint64_t> n{0};
  return n;
}

void report_rejected(const char* type_name, const char* why) {
  if (rejected_counter().fetch_add(1) == 0)
    std::fprintf(stderr, "despin dds: dropped an undecodable %s sample (%s); further drops are only counted\n",
                 type_name, why);
}

}  // namespace despin::dds::detail
