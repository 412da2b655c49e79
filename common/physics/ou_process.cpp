// Ornstein–Uhlenbeck process with exact discretisation and counter-based normals.
#include "physics/ou_process.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "physics/units.hpp"

namespace despin::physics {
namespace {

// splitmix64 finaliser: a bijective 64-bit mix with full avalanche.
constexpr uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in the open interval (0, 1) from the top 53 bits.
inline double to_open_unit(uint64_t z) {
  return (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace

double counter_normal(uint64_t seed, uint64_t stream, uint64_t n) {
  // Chain the three keys through the mixer so every bit of each key reaches every output bit.
  uint64_t h = mix64(seed ^ 0x243f6a8885a308d3ULL);
  h = mix64(h ^ (stream * 0x9e3779b97f4a7c15ULL + 0x13198a2e03707344ULL));
  h = mix64(h ^ (n * 0xd1b54a32d192ed03ULL + 0xa4093822299f31d0ULL));
  const double u1 = to_open_unit(mix64(h ^ 0x082efa98ec4e6c89ULL));
  const double u2 = to_open_unit(mix64(h ^ 0x452821e638d01377ULL));
  // Box–Muller.
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * units::kPi * u2);
}

OuProcess::OuProcess(OuConfig cfg, uint64_t seed, uint64_t stream)
    : cfg_(cfg), seed_(seed), stream_(stream) {
  if (!std::isfinite(cfg_.sigma) || cfg_.sigma < 0.0)
    throw std::invalid_argument("physics/ou_process: OuConfig.sigma = " + num(cfg_.sigma) +
                                ", must be finite and >= 0");
  if (!std::isfinite(cfg_.tau_s) || cfg_.tau_s <= 0.0)
    throw std::invalid_argument("physics/ou_process: OuConfig.tau_s = " + num(cfg_.tau_s) +
                                " s, must be finite and > 0");
  if (!std::isfinite(cfg_.dt_s) || cfg_.dt_s <= 0.0)
    throw std::invalid_argument("physics/ou_process: OuConfig.dt_s = " + num(cfg_.dt_s) +
                                " s, must be finite and > 0");
  const double r = cfg_.dt_s / cfg_.tau_s;
  decay_ = std::exp(-r);
  drive_ = cfg_.sigma * std::sqrt(-std::expm1(-2.0 * r));  // σ √(1 − e^{−2Δt/τ})
}

double OuProcess::value_at_step(uint64_t n) {
  if (!started_ || n < n_) {
    n_ = 0;
    x_ = cfg_.sigma * counter_normal(seed_, stream_, 0);  // stationary start
    started_ = true;
  }
  while (n_ < n) {
    ++n_;
    x_ = decay_ * x_ + drive_ * counter_normal(seed_, stream_, n_);
  }
  return x_;
}

double OuProcess::value_at_time(double t_s) {
  if (!std::isfinite(t_s) || t_s < 0.0)
    throw std::invalid_argument("physics/ou_process: value_at_time: t_s = " + num(t_s) +
                                " s, must be finite and >= 0");
  return value_at_step(static_cast<uint64_t>(std::floor(t_s / cfg_.dt_s + 1e-9)));
}

}  // namespace despin::physics
