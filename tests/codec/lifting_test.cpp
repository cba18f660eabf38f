// Lifting wavelet along time (residuals/lifting.h): perfect reconstruction for every length,
// exact on constant and linear signals where 5/3 lifting should be, and a band layout that
// matches the levels.
#include "residuals/lifting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace famc {
namespace {

TEST(Lifting, ReconstructsEveryLengthPerfectly) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int n = 1; n <= 70; ++n) {
    std::vector<double> x(n), y, scratch(n);
    for (double& v : x) v = noise(rng);
    y = x;
    ForwardLifting(y, scratch);
    InverseLifting(y, scratch);
    for (int t = 0; t < n; ++t) ASSERT_NEAR(y[t], x[t], 1e-12) << "length " << n << " t " << t;
  }
}

TEST(Lifting, ConstantSignalHasOnlyLowBandCoefficients) {
  for (int n : {2, 7, 32, 33}) {
    std::vector<double> x(n, 3.25), scratch(n);
    ForwardLifting(x, scratch);
    for (int k = 0; k < n; ++k)
      if (LiftingBandOf(k, n) > 0) EXPECT_NEAR(x[k], 0.0, 1e-12) << "length " << n << " k " << k;
  }
}

TEST(Lifting, LinearRampOfOddLengthHasAZeroFinestHighBand) {
  const int n = 31;
  std::vector<double> x(n), scratch(n);
  for (int t = 0; t < n; ++t) x[t] = 0.5 + 0.2 * t;
  ForwardLifting(x, scratch);
  const int finest = LiftingLevels(n);
  int checked = 0;
  for (int k = 0; k < n; ++k)
    if (LiftingBandOf(k, n) == finest) {
      EXPECT_NEAR(x[k], 0.0, 1e-12) << "k " << k;
      ++checked;
    }
  EXPECT_EQ(checked, n / 2);
}

TEST(Lifting, ScaledBandsKeepTheEnergyOfNoiseRoughly) {
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0.0, 1.0);
  const int n = 64;
  double in = 0, out = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> x(n), scratch(n);
    for (double& v : x) {
      v = noise(rng);
      in += v * v;
    }
    ForwardLifting(x, scratch);
    for (double v : x) out += v * v;
  }
  EXPECT_GT(out / in, 0.7);
  EXPECT_LT(out / in, 1.4);
}

TEST(Lifting, BandsAreOrderedCoarseToFine) {
  for (int n : {1, 2, 5, 16, 33, 256, 300}) {
    int previous = 0, low = 0;
    for (int k = 0; k < n; ++k) {
      const int band = LiftingBandOf(k, n);
      EXPECT_GE(band, previous) << "length " << n;
      EXPECT_LE(band, LiftingLevels(n));
      previous = band;
      if (band == 0) ++low;
    }
    int m = n;
    for (int level = 0; level < LiftingLevels(n); ++level) m = (m + 1) / 2;
    EXPECT_EQ(low, m) << "length " << n;
  }
  EXPECT_EQ(LiftingLevels(1), 0);
  EXPECT_EQ(LiftingLevels(2), 1);
  EXPECT_EQ(LiftingLevels(1 << 12), 8) << "at most 8 levels";
}

}  // namespace
}  // namespace famc
