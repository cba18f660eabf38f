// famc/rd_curve.h: Pareto fronts, the paper's Table 2 measure and the Bjøntegaard delta rate.
#include "famc/rd_curve.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace famc {
namespace {

// A convex, decreasing KG-like curve.
std::vector<RdCurvePoint> CurveA() {
  return {{1.0, 0.9}, {1.5, 0.5}, {2.0, 0.3}, {3.0, 0.15}, {4.0, 0.1}};
}

std::vector<RdCurvePoint> ScaledDistortion(std::vector<RdCurvePoint> c, double factor) {
  for (RdCurvePoint& p : c) p.distortion *= factor;
  return c;
}
std::vector<RdCurvePoint> ScaledRate(std::vector<RdCurvePoint> c, double factor) {
  for (RdCurvePoint& p : c) p.rate *= factor;
  return c;
}

TEST(ParetoFront, KeepsOnlyUndominatedPointsSortedByRate) {
  const std::vector<RdCurvePoint> sweep = {{3, 0.2},   {1, 1.0}, {2, 0.5},
                                           {2.5, 0.6}, {2, 0.4}, {4, 0.2}};
  const std::vector<RdCurvePoint> front = ParetoFront(sweep);
  ASSERT_EQ(front.size(), 3u);
  EXPECT_EQ(front[0].rate, 1);
  EXPECT_EQ(front[1].rate, 2);
  EXPECT_EQ(front[1].distortion, 0.4);  // the better of the two points at rate 2
  EXPECT_EQ(front[2].rate, 3);          // (4, 0.2) is no better than (3, 0.2)
}

TEST(ParetoFront, EmptyInputGivesEmptyFront) { EXPECT_TRUE(ParetoFront({}).empty()); }

// A point with two distortion measures and an id, like famc::RdPoint.
struct Measured {
  int id = 0;
  double rate = 0, kg = 0, sted = 0;
};

std::vector<int> Ids(const std::vector<Measured>& front) {
  std::vector<int> ids;
  for (const Measured& m : front) ids.push_back(m.id);
  return ids;
}

TEST(ParetoFront, TheMeasureIsAParameter) {
  const std::vector<Measured> points = {{0, 1, 0.9, 0.2}, {1, 2, 0.5, 0.3}, {2, 3, 0.4, 0.1}};
  EXPECT_EQ(Ids(ParetoFront(points, &Measured::rate, &Measured::kg)), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(Ids(ParetoFront(points, &Measured::rate, &Measured::sted)), (std::vector<int>{0, 2}));
  // Any callable works too, e.g. a derived measure.
  const auto front =
      ParetoFront(points, &Measured::rate, [](const Measured& m) { return m.kg + m.sted; });
  EXPECT_EQ(Ids(front), (std::vector<int>{0, 1, 2}));
}

TEST(ParetoFront, UnsortedInputGivesTheSameFront) {
  std::vector<Measured> points = {
      {0, 4, 0.1, 0}, {1, 1, 0.9, 0}, {2, 3, 0.2, 0}, {3, 2, 0.5, 0}, {4, 2.5, 0.6, 0}};
  const std::vector<int> expected = {1, 3, 2, 0};
  std::sort(points.begin(), points.end(),
            [](const Measured& a, const Measured& b) { return a.id < b.id; });
  do {
    EXPECT_EQ(Ids(ParetoFront(points, &Measured::rate, &Measured::kg)), expected);
  } while (std::next_permutation(points.begin(), points.end(),
                                 [](const Measured& a, const Measured& b) { return a.id < b.id; }));
}

TEST(ParetoFront, EqualRatesKeepOnlyTheLowestDistortion) {
  const std::vector<Measured> points = {{0, 2, 0.5, 0}, {1, 2, 0.3, 0}, {2, 2, 0.4, 0}};
  EXPECT_EQ(Ids(ParetoFront(points, &Measured::rate, &Measured::kg)), (std::vector<int>{1}));
}

TEST(ParetoFront, EqualDistortionAtAHigherRateIsDominated) {
  const std::vector<Measured> points = {{0, 3, 0.2, 0}, {1, 1, 0.2, 0}, {2, 2, 0.2, 0}};
  EXPECT_EQ(Ids(ParetoFront(points, &Measured::rate, &Measured::kg)), (std::vector<int>{1}));
}

TEST(ParetoFront, OfExactDuplicatesTheFirstInInputOrderIsKept) {
  const std::vector<Measured> points = {{7, 1, 0.5, 0}, {3, 1, 0.5, 0}, {5, 1, 0.5, 0}};
  EXPECT_EQ(Ids(ParetoFront(points, &Measured::rate, &Measured::kg)), (std::vector<int>{7}));
}

TEST(ParetoFront, NaNInfiniteAndNegativeValuesAreSkipped) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Measured> points = {{0, 1, nan, 0},   {1, nan, 0.1, 0},  {2, 2, 0.5, 0},
                                        {3, 3, -1, 0},  // -1: not measured
                                        {4, 0.5, inf, 0}, {5, inf, 0.01, 0}, {6, 4, 0.2, 0}};
  EXPECT_EQ(Ids(ParetoFront(points, &Measured::rate, &Measured::kg)), (std::vector<int>{2, 6}));
  // A point at distortion 0 or rate 0 is a real measurement and stays.
  const std::vector<Measured> exact = {{0, 0, 1, 0}, {1, 5, 0, 0}};
  EXPECT_EQ(Ids(ParetoFront(exact, &Measured::rate, &Measured::kg)), (std::vector<int>{0, 1}));
}

TEST(ParetoFrontIndices, IndexTheInput) {
  const std::vector<double> rates = {3, 1, 2}, distortions = {0.1, 0.5, 0.3};
  EXPECT_EQ(ParetoFrontIndices(rates, distortions), (std::vector<size_t>{1, 2, 0}));
  EXPECT_TRUE(ParetoFrontIndices({}, {}).empty());
}

TEST(RdCompare, IdenticalCurvesGiveZero) {
  auto gap = MeanRelativeDistortionGap(CurveA(), CurveA());
  ASSERT_TRUE(gap.ok()) << gap.status().ToString();
  EXPECT_NEAR(*gap, 0.0, 1e-12);
}

// (D - D/2) / D = 1/2 everywhere.
TEST(RdCompare, HalvedDistortionGivesFiftyPercent) {
  auto gap = MeanRelativeDistortionGap(CurveA(), ScaledDistortion(CurveA(), 0.5));
  ASSERT_TRUE(gap.ok()) << gap.status().ToString();
  EXPECT_NEAR(*gap, 50.0, 1e-9);
}

// (D - 2D) / D = -1: a worse curve b gives a negative value.
TEST(RdCompare, DoubledDistortionGivesMinusHundredPercent) {
  auto gap = MeanRelativeDistortionGap(CurveA(), ScaledDistortion(CurveA(), 2.0));
  ASSERT_TRUE(gap.ok());
  EXPECT_NEAR(*gap, -100.0, 1e-9);
}

// a: (1, 4) - (3, 2), so D_a = 5 - R; b: (2, 1) - (4, 1), D_b = 1. Shared interval [2, 3]:
// mean of 1 - 1/(5 - R) = 1 - ln(3/2) = 0.5945348918918356.
TEST(RdCompare, HandComputedPartialOverlap) {
  const std::vector<RdCurvePoint> a = {{3, 2}, {1, 4}};  // unsorted on purpose
  const std::vector<RdCurvePoint> b = {{2, 1}, {4, 1}};
  auto gap = MeanRelativeDistortionGap(a, b);
  ASSERT_TRUE(gap.ok()) << gap.status().ToString();
  EXPECT_NEAR(*gap, 59.45348918918356, 1e-8);
}

TEST(RdCompare, NonOverlappingCurvesAreAnError) {
  const std::vector<RdCurvePoint> a = {{1, 2}, {2, 1}};
  const std::vector<RdCurvePoint> b = {{3, 2}, {4, 1}};
  auto gap = MeanRelativeDistortionGap(a, b);
  ASSERT_FALSE(gap.ok());
  EXPECT_NE(gap.status().message().find("do not overlap"), std::string::npos);
}

TEST(RdCompare, SinglePointCurveIsAnError) {
  const std::vector<RdCurvePoint> one = {{1, 2}};
  auto gap = MeanRelativeDistortionGap(CurveA(), one);
  ASSERT_FALSE(gap.ok());
  EXPECT_NE(gap.status().message().find("curve b"), std::string::npos) << gap.status().message();
}

TEST(RdCompare, NonPositiveDistortionIsAnError) {
  const std::vector<RdCurvePoint> bad = {{1, 2}, {2, 0}};
  EXPECT_FALSE(MeanRelativeDistortionGap(bad, CurveA()).ok());
  EXPECT_FALSE(BjontegaardDeltaRate(bad, CurveA()).ok());
}

TEST(RdCompare, DuplicateRateIsAnError) {
  const std::vector<RdCurvePoint> duplicate = {{1, 2}, {1, 1}, {2, 0.5}};
  auto gap = MeanRelativeDistortionGap(duplicate, CurveA());
  ASSERT_FALSE(gap.ok());
  EXPECT_NE(gap.status().message().find("rate"), std::string::npos);
}

// ln(0.8 R) = ln R + ln 0.8, so the fits differ by ln 0.8 and exp(ln 0.8) - 1 = -20 %.
TEST(BjontegaardDeltaRate, RateScaledByPointEightGivesMinusTwentyPercentCubic) {
  auto bd = BjontegaardDeltaRate(CurveA(), ScaledRate(CurveA(), 0.8));
  ASSERT_TRUE(bd.ok()) << bd.status().ToString();
  EXPECT_NEAR(*bd, -20.0, 1e-9);
}

TEST(BjontegaardDeltaRate, RateScaledByPointEightGivesMinusTwentyPercentLinear) {
  const std::vector<RdCurvePoint> a = {{1.0, 0.9}, {2.0, 0.3}, {4.0, 0.1}};  // 3 points: piecewise
  auto bd = BjontegaardDeltaRate(a, ScaledRate(a, 0.8));
  ASSERT_TRUE(bd.ok()) << bd.status().ToString();
  EXPECT_NEAR(*bd, -20.0, 1e-9);
}

TEST(BjontegaardDeltaRate, ReverseComparisonGivesPlusTwentyFivePercent) {
  auto bd = BjontegaardDeltaRate(ScaledRate(CurveA(), 0.8), CurveA());
  ASSERT_TRUE(bd.ok());
  EXPECT_NEAR(*bd, 25.0, 1e-9);
}

// Two-point curves (piecewise linear). a: ln R linear in q from (q=1, 0) to (q=2, ln 4); b covers
// q in [1.5, 3] with ln R = ln 2 (constant up to 1e-12). Over the shared [1.5, 2], a averages
// 0.75 ln 4, so BD = exp(ln 2 - 0.75 ln 4) - 1 = 2 / 4^0.75 - 1 = -0.29289321881345254.
TEST(BjontegaardDeltaRate, HandComputedPartialOverlap) {
  const std::vector<RdCurvePoint> a = {{1.0, 0.1}, {4.0, 0.01}};
  const std::vector<RdCurvePoint> b = {{2.0, std::pow(10.0, -1.5)}, {2.0 + 1e-12, 0.001}};
  auto bd = BjontegaardDeltaRate(a, b);
  ASSERT_TRUE(bd.ok()) << bd.status().ToString();
  EXPECT_NEAR(*bd, -29.289321881345254, 1e-6);
}

TEST(BjontegaardDeltaRate, NonOverlappingQualityIsAnError) {
  const std::vector<RdCurvePoint> a = {{1, 1.0}, {2, 0.5}};
  const std::vector<RdCurvePoint> b = {{1, 0.1}, {2, 0.05}};
  auto bd = BjontegaardDeltaRate(a, b);
  ASSERT_FALSE(bd.ok());
  EXPECT_NE(bd.status().message().find("do not overlap"), std::string::npos);
}

}  // namespace
}  // namespace famc
