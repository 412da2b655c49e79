#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "optimise/map_filters.hpp"

namespace despin::optimise {
namespace {

std::vector<uint8_t> square_mask(int n, int u0, int v0, int side) {
  std::vector<uint8_t> m(static_cast<size_t>(n * n), 0);
  for (int v = v0; v < v0 + side; ++v)
    for (int u = u0; u < u0 + side; ++u) m[static_cast<size_t>(v * n + u)] = 1;
  return m;
}

TEST(MapFilters, ErosionByRadiusRShrinksASquareByRPerSide) {
  // The elliptical kernel of radius r reaches (±r, 0) and (0, ±r), so a 21-px square keeps
  // exactly its 11×11 core.
  const int n = 40;
  const std::vector<uint8_t> e = erode_mask(square_mask(n, 10, 8, 21), n, 5);
  int count = 0;
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      const bool inside = u >= 15 && u <= 25 && v >= 13 && v <= 23;
      EXPECT_EQ(e[static_cast<size_t>(v * n + u)] != 0, inside) << u << "," << v;
      count += e[static_cast<size_t>(v * n + u)];
    }
  EXPECT_EQ(count, 121);
}

TEST(MapFilters, ErodedPixelsAreFartherThanRFromEveryInvalidPixel) {
  // A ring-shaped mask: every survivor must have all pixels within distance r valid.
  const int n = 48, r = 5;
  std::vector<uint8_t> m(static_cast<size_t>(n * n), 0);
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      const double d = std::hypot(u - 23.5, v - 23.5);
      m[static_cast<size_t>(v * n + u)] = d > 6.0 && d < 22.0;
    }
  const std::vector<uint8_t> e = erode_mask(m, n, r);
  int survivors = 0;
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      if (!e[static_cast<size_t>(v * n + u)]) continue;
      ++survivors;
      for (int dv = -r; dv <= r; ++dv)
        for (int du = -r; du <= r; ++du)
          if (du * du + dv * dv <= r * r) {
            ASSERT_TRUE(m[static_cast<size_t>((v + dv) * n + u + du)]) << u << "," << v;
          }
    }
  EXPECT_GT(survivors, 100);
}

TEST(MapFilters, RadiusInPixelsRoundsUpButToleratesRoundOff) {
  EXPECT_EQ(radius_in_pixels(5.0 * 0.1 * (1.0 - 1e-12), 0.1), 5);
  EXPECT_EQ(radius_in_pixels(0.41, 0.1), 5);
  EXPECT_EQ(radius_in_pixels(0.0, 0.1), 0);
  EXPECT_THROW(radius_in_pixels(1.0, 0.0), std::invalid_argument);
}

TEST(MapFilters, NormalisedLowPassIgnoresInvalidPixels) {
  // Normalised convolution reproduces a constant exactly and a linear ramp wherever the
  // (symmetric) kernel's support lies inside the valid region; garbage in invalid pixels
  // (NaN, huge values) never leaks in.
  const int n = 64;
  std::vector<uint8_t> valid(static_cast<size_t>(n * n), 1);
  std::vector<float> flat(valid.size(), 2.5f), ramp(valid.size());
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      const size_t k = static_cast<size_t>(v * n + u);
      ramp[k] = static_cast<float>(0.25 * u - 0.5 * v);
      if (u < 8 || (u + v) % 7 == 0) {
        valid[k] = 0;
        flat[k] = std::numeric_limits<float>::quiet_NaN();
        ramp[k] = 1e30f;
      }
    }
  const double sigma = 2.0;
  const std::vector<float> f = lowpass_merit(flat, valid, n, sigma);
  for (size_t k = 0; k < f.size(); ++k) {
    if (valid[k]) {
      EXPECT_NEAR(f[k], 2.5f, 1e-6) << k;
    } else {
      EXPECT_TRUE(std::isnan(f[k]));
    }
  }
  // Fully valid image: ramp preserved away from the border (4σ support inside).
  std::vector<uint8_t> all(valid.size(), 1);
  std::vector<float> clean(valid.size());
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) clean[static_cast<size_t>(v * n + u)] = static_cast<float>(0.25 * u - 0.5 * v);
  const std::vector<float> g = lowpass_merit(clean, all, n, sigma);
  for (int v = 10; v < n - 10; ++v)
    for (int u = 10; u < n - 10; ++u)
      EXPECT_NEAR(g[static_cast<size_t>(v * n + u)], 0.25 * u - 0.5 * v, 1e-4);
}

TEST(MapFilters, CandidatesAreTheBestSeparatedPixels) {
  const int n = 10;
  std::vector<float> merit(100);
  for (int k = 0; k < 100; ++k) merit[static_cast<size_t>(k)] = static_cast<float>(k % 17);
  std::vector<uint8_t> mask(100, 1);
  mask[0] = 0;  // merit 0, but not aimable
  const std::vector<int> c = select_candidates(merit, mask, n, 6, 2);
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c[0], 17);  // lowest merit (0) among aimable pixels, lowest index first
  for (size_t i = 0; i < c.size(); ++i) {
    if (i > 0) {
      EXPECT_LE(merit[static_cast<size_t>(c[i - 1])], merit[static_cast<size_t>(c[i])]);
    }
    for (size_t j = 0; j < i; ++j)
      EXPECT_GE(std::max(std::abs(c[i] % n - c[j] % n), std::abs(c[i] / n - c[j] / n)), 2);
  }
}

}  // namespace
}  // namespace despin::optimise
