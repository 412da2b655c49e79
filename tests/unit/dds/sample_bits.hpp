// Test support for test_dds and dds_echo_peer: samples whose doubles exercise every class
// of IEEE-754 bit pattern, and bitwise comparison of every double of a sample.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>

#include "despin.h"

namespace despin::dds::test {

// Successive doubles: signed zero, smallest subnormal, largest finite, infinities, a NaN
// with a payload, values that are not exactly representable in decimal, huge and tiny
// normals. Each is perturbed in its lowest mantissa bits by a counter so that no two
// fields of a sample hold the same bits.
class TrickyDoubles {
 public:
  explicit TrickyDoubles(std::uint64_t salt = 0) : k_(salt) {}
  double next() {
    static constexpr std::array<std::uint64_t, 10> kBase = {
        0x8000000000000000ULL,  // -0.0
        0x0000000000000001ULL,  // 2^-1074, smallest subnormal
        0x7fefffffffffffffULL,  // DBL_MAX
        0x7ff0000000000000ULL,  // +inf (kept exact: perturbing it would make a NaN, fine too)
        0x7ff8deadbeef1234ULL,  // quiet NaN with a payload
        0x3fd5555555555555ULL,  // 1/3
        0x400921fb54442d18ULL,  // pi
        0x44dfe185ca57c517ULL,  // 6.02214076e23
        0x8000000000000000ULL | 0x01a56e1fc2f8f359ULL,  // -1e-300
        0x3ff0000000000001ULL,  // 1 + 2^-52
    };
    const std::uint64_t bits = kBase[k_ % kBase.size()] ^ ((k_ / kBase.size()) & 0x7);
    ++k_;
    return std::bit_cast<double>(bits);
  }
  template <std::size_t N>
  std::array<double, N> array() {
    std::array<double, N> a{};
    for (double& x : a) x = next();
    return a;
  }

 private:
  std::uint64_t k_;
};

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
template <std::size_t N>
bool same_bits(const std::array<double, N>& a, const std::array<double, N>& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * N) == 0;
}

// A PulseResult whose every double comes from TrickyDoubles(salt).
inline PulseResult tricky_pulse(std::uint64_t seq, const std::string& target_id,
                                std::uint64_t salt) {
  TrickyDoubles d(salt);
  PulseResult p;
  p.seq(seq);
  p.t_s(d.next());
  p.target_id(target_id);
  p.delta_p_N_Ns(d.array<3>());
  p.delta_p_B_Ns(d.array<3>());
  p.delta_L_N_kgm2_s(d.array<3>());
  p.delta_L_B_kgm2_s(d.array<3>());
  p.energy_fired_J(d.next());
  p.energy_clipped_J(d.next());
  p.energy_on_target_J(d.next());
  p.energy_restricted_J(d.next());
  p.energy_missed_J(d.next());
  p.hits(-123456789);
  p.peak_fluence_J_cm2(d.next());
  p.mean_cm_Ns_J(d.next());
  p.held(true);
  return p;
}

// Every field of a and b, doubles compared bit by bit; returns the first mismatch or "".
inline std::string pulse_mismatch(const PulseResult& a, const PulseResult& b) {
  if (a.seq() != b.seq()) return "seq";
  if (!same_bits(a.t_s(), b.t_s())) return "t_s";
  if (a.target_id() != b.target_id()) return "target_id";
  if (!same_bits(a.delta_p_N_Ns(), b.delta_p_N_Ns())) return "delta_p_N_Ns";
  if (!same_bits(a.delta_p_B_Ns(), b.delta_p_B_Ns())) return "delta_p_B_Ns";
  if (!same_bits(a.delta_L_N_kgm2_s(), b.delta_L_N_kgm2_s())) return "delta_L_N_kgm2_s";
  if (!same_bits(a.delta_L_B_kgm2_s(), b.delta_L_B_kgm2_s())) return "delta_L_B_kgm2_s";
  if (!same_bits(a.energy_fired_J(), b.energy_fired_J())) return "energy_fired_J";
  if (!same_bits(a.energy_clipped_J(), b.energy_clipped_J())) return "energy_clipped_J";
  if (!same_bits(a.energy_on_target_J(), b.energy_on_target_J())) return "energy_on_target_J";
  if (!same_bits(a.energy_restricted_J(), b.energy_restricted_J())) return "energy_restricted_J";
  if (!same_bits(a.energy_missed_J(), b.energy_missed_J())) return "energy_missed_J";
  if (a.hits() != b.hits()) return "hits";
  if (!same_bits(a.peak_fluence_J_cm2(), b.peak_fluence_J_cm2())) return "peak_fluence_J_cm2";
  if (!same_bits(a.mean_cm_Ns_J(), b.mean_cm_Ns_J())) return "mean_cm_Ns_J";
  if (a.held() != b.held()) return "held";
  return "";
}

}  // namespace despin::dds::test
