// The measures on a real sequence (dance, 201 frames x 7061 vertices) from ../shared/data.
#include <gtest/gtest.h>

#include <random>

#include "famc/io.h"
#include "famc/metrics.h"
#include "test_data.h"

namespace famc {
namespace {

TEST(MetricsDance, SelfComparisonIsZeroAndDmaxIsBoundedByTheBox) {
  FAMC_REQUIRE_SHARED_SEQUENCE(dance, "dance");
  auto a = ReadAnimation(dance);
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  auto m = MeasureError(*a, *a);
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  EXPECT_EQ(m->kg, 0.0);
  EXPECT_EQ(m->sted, 0.0);
  EXPECT_EQ(m->max, 0.0);
  // d_max of frame 0 cannot exceed that frame's box diagonal, nor be below half of it.
  const double frame0_diagonal = FrameBoundingBoxDiagonal(*a, 0);
  EXPECT_LE(m->d_max, frame0_diagonal + 1e-9);
  EXPECT_GE(m->d_max, frame0_diagonal / 2);
  EXPECT_NEAR(m->bbox_diagonal, 4.067, 1e-3);  // PROVENANCE.md
}

TEST(MetricsDance, NoiseGivesPositiveMeasuresThatGrowWithTheNoise) {
  FAMC_REQUIRE_SHARED_SEQUENCE(dance, "dance");
  auto a = ReadAnimation(dance);
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  auto noisy = [&](float sigma) {
    Animation d = *a;
    std::mt19937 rng(11);
    std::normal_distribution<float> noise(0.0f, sigma);
    for (float& c : d.positions) c += noise(rng);
    return d;
  };
  auto small = MeasureError(*a, noisy(1e-4f));
  auto large = MeasureError(*a, noisy(1e-3f));
  ASSERT_TRUE(small.ok() && large.ok());
  EXPECT_GT(small->kg, 0.0);
  EXPECT_GT(small->sted_s, 0.0);
  EXPECT_GT(small->sted_t, 0.0);
  // Same noise pattern scaled by 10: KG (linear in the error) grows about 10-fold.
  EXPECT_NEAR(large->kg / small->kg, 10.0, 0.1);
  EXPECT_GT(large->sted, small->sted);
}

}  // namespace
}  // namespace famc
