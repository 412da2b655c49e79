// The forecast the twin keeps (cores/mission_forecaster.hpp): with a constant nominal
// response the time to capture is the |L| still to remove over k̂ · the nominal rate, its 1σ
// scales with σ_k / k̂, the energy with the fired power; nothing is claimed before a whole
// revolution, and a target already below the capture rate is captured now.
#include <gtest/gtest.h>

#include <cmath>

#include "mission/cores/mission_forecaster.hpp"

using namespace despin;

namespace {

// A flat spin about z_N at `rate`, |L| = izz · rate.
mission::TwinState spin(double rate, double izz, double t_s, uint64_t seq) {
  mission::TwinState s;
  s.seq = seq;
  s.t_s = t_s;
  s.omega_BN_B_rad_s = Vec3(0, 0, rate);
  s.L_N_kgm2_s = Vec3(0, 0, izz * rate);
  return s;
}

}  // namespace

TEST(MissionForecaster, ConstantResponseGivesTheLinearTimeItsSigmaAndEnergy) {
  const double f_rep = 50.0, izz = 460.0, rate = 0.8, capture = 4.0 * M_PI / 180.0;
  mission::MissionForecaster fc({capture, f_rep});
  const Vec3 dL(1e-6, 0.0, -2e-5);  // per pulse, nominal
  const double energy = 0.42;
  const auto n_rev = static_cast<uint64_t>(std::llround(2 * M_PI / rate * f_rep));
  uint64_t seq = 0;
  for (; seq + 1 < n_rev; ++seq) fc.add_pulse(spin(rate, izz, seq / f_rep, seq), dL, energy);
  EXPECT_FALSE(fc.forecast(spin(rate, izz, seq / f_rep, seq), 0.7, 0.01).valid);  // not a revolution yet
  for (; seq < 3 * n_rev; ++seq) fc.add_pulse(spin(rate, izz, seq / f_rep, seq), dL, energy);
  const mission::TwinState now = spin(rate, izz, seq / f_rep, seq);
  const double k = 0.7, sigma_k = 0.014;
  const mission::MissionForecastFigures f = fc.forecast(now, k, sigma_k);
  ASSERT_TRUE(f.valid);
  EXPECT_FALSE(f.captured);
  const double L = izz * rate, L_cap = izz * capture;
  const double r = k * dL.z() * f_rep;  // d|L|/dt
  EXPECT_NEAR(f.despin_rate_kgm2_s2, r, 1e-12 * std::abs(r));
  EXPECT_NEAR(f.capture_L_kgm2_s, L_cap, 1e-9 * L_cap);
  const double T = (L - L_cap) / -r;
  EXPECT_NEAR(f.time_to_capture_s, T, 1e-9 * T);
  EXPECT_NEAR(f.capture_time_s, now.t_s + T, 1e-9 * T);
  EXPECT_NEAR(f.capture_time_sigma_s, T * sigma_k / k, 1e-9 * T);
  EXPECT_NEAR(f.energy_to_capture_J, energy * f_rep * T, 1e-9 * energy * f_rep * T);
  EXPECT_NEAR(f.model_error, 0.0, 1e-12);  // the same response in both revolutions
  // Twice the coupling: half the time.
  EXPECT_NEAR(fc.forecast(now, 2 * k, sigma_k).time_to_capture_s, T / 2, 1e-9 * T);
}

TEST(MissionForecaster, ModelErrorIsTheChangeBetweenRevolutionsAndHeldPulsesCount) {
  const double f_rep = 50.0, izz = 460.0, rate = 0.8;
  mission::MissionForecaster fc({0.07, f_rep});
  const auto n_rev = static_cast<uint64_t>(std::llround(2 * M_PI / rate * f_rep));
  uint64_t seq = 0;
  for (; seq < n_rev; ++seq) fc.add_pulse(spin(rate, izz, seq / f_rep, seq), Vec3(0, 0, -2e-5), 0.42);
  for (; seq < 2 * n_rev; ++seq) fc.add_pulse(spin(rate, izz, seq / f_rep, seq), Vec3(0, 0, -2.2e-5), 0.42);
  const auto f = fc.forecast(spin(rate, izz, seq / f_rep, seq), 1.0, 0.0);
  EXPECT_NEAR(f.model_error, 0.2e-5 / 2.2e-5, 1e-12);
  EXPECT_EQ(f.capture_time_sigma_s, 0.0);
  // A revolution of held pulses: no de-spin, no capture predicted.
  for (uint64_t i = 0; i < n_rev; ++i, ++seq) fc.add_pulse(spin(rate, izz, seq / f_rep, seq), Vec3::Zero(), 0.0);
  EXPECT_FALSE(fc.forecast(spin(rate, izz, seq / f_rep, seq), 1.0, 0.0).valid);
  // Below the capture rate: captured now.
  const auto c = fc.forecast(spin(0.05, izz, 100.0, seq), 1.0, 0.0);
  EXPECT_TRUE(c.captured);
  EXPECT_TRUE(c.valid);
  EXPECT_EQ(c.capture_time_s, 100.0);
}
