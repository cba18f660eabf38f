// PointSetDiameter (STED's d_max) and the mesh edge tables it is used with.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "famc/metrics.h"

namespace famc {
namespace {

double BruteForceDiameter(const std::vector<float>& xyz) {
  double best = 0;
  for (size_t i = 0; i < xyz.size(); i += 3)
    for (size_t j = i + 3; j < xyz.size(); j += 3) {
      double s = 0;
      for (int a = 0; a < 3; ++a) {
        const double d = static_cast<double>(xyz[i + a]) - xyz[j + a];
        s += d * d;
      }
      best = std::max(best, s);
    }
  return std::sqrt(best);
}

TEST(MetricsDiameter, FewerThanTwoPointsGiveZero) {
  EXPECT_EQ(PointSetDiameter({}), 0.0);
  const std::vector<float> one = {1, 2, 3};
  EXPECT_EQ(PointSetDiameter(one), 0.0);
}

TEST(MetricsDiameter, TwoPoints) {
  const std::vector<float> two = {0, 0, 0, 3, 4, 12};
  EXPECT_DOUBLE_EQ(PointSetDiameter(two), 13.0);
}

// Corners of a 2 x 3 x 6 box plus interior points: the diameter is the space diagonal, 7.
TEST(MetricsDiameter, BoxCornersGiveTheSpaceDiagonal) {
  std::vector<float> points = {1, 1, 1, 0.5f, 2, 3};
  for (int i = 0; i < 8; ++i) {
    points.push_back((i & 1) ? 2.0f : 0.0f);
    points.push_back((i & 2) ? 3.0f : 0.0f);
    points.push_back((i & 4) ? 6.0f : 0.0f);
  }
  EXPECT_DOUBLE_EQ(PointSetDiameter(points), 7.0);
}

// The longest pair is not along a bounding-box diagonal: a regular tetrahedron with edge 2.
TEST(MetricsDiameter, TetrahedronEdge) {
  const std::vector<float> points = {1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1};
  EXPECT_NEAR(PointSetDiameter(points), std::sqrt(8.0), 1e-12);
}

TEST(MetricsDiameter, MatchesBruteForceOnRandomClouds) {
  std::mt19937 rng(42);
  std::normal_distribution<float> gauss(0.0f, 1.0f);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<float> xyz(3 * (50 + 37 * trial));
    for (size_t i = 0; i < xyz.size(); ++i) xyz[i] = gauss(rng) * (i % 3 == 0 ? 3.0f : 1.0f);
    EXPECT_DOUBLE_EQ(PointSetDiameter(xyz), BruteForceDiameter(xyz)) << "trial " << trial;
  }
}

// Points on a sphere are the pruning's worst case; the result must still be exact.
TEST(MetricsDiameter, MatchesBruteForceOnASphere) {
  std::mt19937 rng(3);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<float> xyz;
  for (int i = 0; i < 800; ++i) {
    double p[3] = {gauss(rng), gauss(rng), gauss(rng)};
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (double c : p) xyz.push_back(static_cast<float>(c / n));
  }
  EXPECT_DOUBLE_EQ(PointSetDiameter(xyz), BruteForceDiameter(xyz));
}

}  // namespace
}  // namespace famc
