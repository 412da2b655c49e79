// A small append-only JSON text builder for the derived Foxglove messages: numbers in their
// shortest round-trip form (std::to_chars), strings escaped per RFC 8259. The per-pulse
// messages are built with it instead of a DOM to keep the console's per-sample cost small.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

namespace despin::foxglove {

class JsonOut {
 public:
  JsonOut& raw(std::string_view s) {
    out_ += s;
    return *this;
  }
  JsonOut& key(std::string_view k) {
    comma();
    string_literal(k);
    out_ += ':';
    first_ = true;
    pending_value_ = true;
    return *this;
  }
  JsonOut& num(double v) {
    comma();
    if (!std::isfinite(v)) v = 0;  // JSON has no NaN/inf; the derived views never need them
    char buf[32];
    auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, p);
    return *this;
  }
  JsonOut& integer(std::int64_t v) {
    comma();
    out_ += std::to_string(v);
    return *this;
  }
  JsonOut& boolean(bool v) {
    comma();
    out_ += v ? "true" : "false";
    return *this;
  }
  JsonOut& str(std::string_view s) {
    comma();
    string_literal(s);
    return *this;
  }
  JsonOut& begin_object() { return open('{'); }
  JsonOut& end_object() { return close('}'); }
  JsonOut& begin_array() { return open('['); }
  JsonOut& end_array() { return close(']'); }
  // {"x":..,"y":..,"z":..}
  JsonOut& vec3(double x, double y, double z) {
    begin_object().key("x").num(x).key("y").num(y).key("z").num(z);
    return end_object();
  }
  // {"sec":..,"nsec":..} of a time in ns (negative: 0)
  JsonOut& time_ns(std::int64_t ns) {
    if (ns < 0) ns = 0;
    begin_object().key("sec").integer(ns / 1000000000).key("nsec").integer(ns % 1000000000);
    return end_object();
  }
  JsonOut& time_s(double t_s) { return time_ns(std::isfinite(t_s) ? static_cast<std::int64_t>(std::llround(t_s * 1e9)) : 0); }
  std::string take() { return std::move(out_); }
  const std::string& text() const { return out_; }
  void reserve(std::size_t n) { out_.reserve(n); }

 private:
  JsonOut& open(char c) {
    comma();
    out_ += c;
    first_ = true;
    return *this;
  }
  JsonOut& close(char c) {
    out_ += c;
    first_ = false;
    return *this;
  }
  void comma() {
    if (pending_value_) {
      pending_value_ = false;
      first_ = false;
      return;
    }
    if (!first_) out_ += ',';
    first_ = false;
  }
  void string_literal(std::string_view s) {
    out_ += '"';
    for (const char ch : s) {
      const auto c = static_cast<unsigned char>(ch);
      if (c == '"' || c == '\\') {
        out_ += '\\';
        out_ += ch;
      } else if (c < 0x20) {
        static const char* const kHex = "0123456789abcdef";
        out_ += "\\u00";
        out_ += kHex[c >> 4];
        out_ += kHex[c & 15];
      } else {
        out_ += ch;
      }
    }
    out_ += '"';
  }
  std::string out_;
  bool first_ = true;
  bool pending_value_ = false;
};

}  // namespace despin::foxglove
