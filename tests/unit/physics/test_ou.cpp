// OU jitter: exact discretisation statistics and order-independent, counter-based draws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "expect_throw.hpp"
#include "physics/ou_process.hpp"

namespace despin::physics {
namespace {

constexpr int kSamples = 200000;

std::vector<double> run(OuProcess& p, int n) {
  std::vector<double> x(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) x[static_cast<size_t>(i)] = p.value_at_step(static_cast<uint64_t>(i));
  return x;
}

double mean(const std::vector<double>& x) {
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double corr(const std::vector<double>& a, const std::vector<double>& b, size_t lag = 0) {
  const size_t n = a.size() - lag;
  double ma = 0, mb = 0;
  for (size_t i = 0; i < n; ++i) { ma += a[i]; mb += b[i + lag]; }
  ma /= n; mb /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < n; ++i) {
    const double da = a[i] - ma, db = b[i + lag] - mb;
    sab += da * db; saa += da * da; sbb += db * db;
  }
  return sab / std::sqrt(saa * sbb);
}

TEST(CounterNormal, IsStandardNormal) {
  std::vector<double> z(kSamples);
  for (int i = 0; i < kSamples; ++i) z[static_cast<size_t>(i)] = counter_normal(7, 3, static_cast<uint64_t>(i));
  const double m = mean(z);
  double var = 0.0;
  int within_1sigma = 0;
  for (double v : z) { var += (v - m) * (v - m); within_1sigma += std::abs(v) < 1.0; }
  var /= kSamples;
  // Sampling std: mean 0.0022, variance 0.0032, P(|z|<1) 0.0010.
  EXPECT_NEAR(m, 0.0, 0.01);
  EXPECT_NEAR(var, 1.0, 0.015);
  EXPECT_NEAR(static_cast<double>(within_1sigma) / kSamples, 0.682689, 0.005);
  // Pure function of its keys.
  EXPECT_EQ(counter_normal(7, 3, 12345), counter_normal(7, 3, 12345));
  EXPECT_NE(counter_normal(7, 3, 12345), counter_normal(8, 3, 12345));
  EXPECT_NE(counter_normal(7, 3, 12345), counter_normal(7, 4, 12345));
}

// τ = 0.1 s, Δt = 0.02 s: ρ = e^{−0.2} = 0.8187, ~2e4 effective samples, so the RMS has a
// ~0.7 % sampling error and the lag-1 autocorrelation ~0.0013.
TEST(OuProcess, StationaryRmsAndAutocorrelation) {
  const OuConfig cfg{.sigma = 75e-6, .tau_s = 0.1, .dt_s = 0.02};
  OuProcess p(cfg, 42, 0);
  const std::vector<double> x = run(p, kSamples);
  double ss = 0.0;
  for (double v : x) ss += v * v;
  const double rms = std::sqrt(ss / kSamples);
  EXPECT_NEAR(rms / cfg.sigma, 1.0, 0.03);
  EXPECT_NEAR(corr(x, x, 1), std::exp(-cfg.dt_s / cfg.tau_s), 0.01);
  EXPECT_NEAR(corr(x, x, 5), std::exp(-5 * cfg.dt_s / cfg.tau_s), 0.02);
}

TEST(OuProcess, ValueIsIndependentOfQueryOrder) {
  const OuConfig cfg{.sigma = 1.0, .tau_s = 0.5, .dt_s = 0.02};
  const int n = 1000;
  OuProcess forward(cfg, 99, 5);
  const std::vector<double> ref = run(forward, n);

  OuProcess reversed(cfg, 99, 5);
  for (int i = n - 1; i >= 0; --i)
    EXPECT_EQ(reversed.value_at_step(static_cast<uint64_t>(i)), ref[static_cast<size_t>(i)]);

  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(1234));
  OuProcess shuffled(cfg, 99, 5);
  for (int i : order)
    EXPECT_EQ(shuffled.value_at_step(static_cast<uint64_t>(i)), ref[static_cast<size_t>(i)]);

  // Time lookup: t = k Δt maps to step k even with binary round-off in k·Δt.
  OuProcess timed(cfg, 99, 5);
  EXPECT_EQ(timed.value_at_time(0.0), ref[0]);
  EXPECT_EQ(timed.value_at_time(37 * 0.02), ref[37]);
  EXPECT_EQ(timed.value_at_time(999 * 0.02), ref[999]);
}

TEST(OuProcess, StreamsAreUncorrelated) {
  const OuConfig cfg{.sigma = 1.0, .tau_s = 0.1, .dt_s = 0.02};
  OuProcess a(cfg, 42, 0), b(cfg, 42, 1), c(cfg, 43, 0);
  const std::vector<double> xa = run(a, kSamples), xb = run(b, kSamples), xc = run(c, kSamples);
  // Sampling std of the cross-correlation of two such processes ≈ 0.005.
  EXPECT_LT(std::abs(corr(xa, xb)), 0.02);
  EXPECT_LT(std::abs(corr(xa, xc)), 0.02);
}

TEST(OuProcess, ZeroSigmaIsExactlyZero) {
  OuProcess p(OuConfig{.sigma = 0.0, .tau_s = 1.0, .dt_s = 0.02}, 1, 2);
  for (uint64_t i = 0; i < 100; ++i) EXPECT_EQ(p.value_at_step(i), 0.0);
}

TEST(OuProcess, RejectsBadConfig) {
  DESPIN_EXPECT_THROW_MSG(OuProcess(OuConfig{.sigma = -1.0}, 0, 0), std::invalid_argument, "sigma");
  DESPIN_EXPECT_THROW_MSG(OuProcess(OuConfig{.sigma = 1.0, .tau_s = 0.0}, 0, 0),
                          std::invalid_argument, "tau_s");
  DESPIN_EXPECT_THROW_MSG(OuProcess(OuConfig{.sigma = 1.0, .tau_s = 1.0, .dt_s = -0.1}, 0, 0),
                          std::invalid_argument, "dt_s");
}

}  // namespace
}  // namespace despin::physics
