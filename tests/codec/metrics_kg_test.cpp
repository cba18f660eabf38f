// KG, RMS/max displacement, per-frame errors and input checks of famc/metrics.h.
#include <gtest/gtest.h>

#include <cmath>

#include "famc/metrics.h"

namespace famc {
namespace {

// A 2 x 2 square (two triangles) in frame 0, translated by (1, 0, 0) in frame 1.
Animation TwoFrameSquare() {
  Animation a;
  a.vertex_count = 4;
  a.frame_count = 2;
  a.triangles = {{0, 1, 2}, {0, 2, 3}};
  a.positions = {0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0,   // frame 0
                 1, 0, 0, 3, 0, 0, 3, 2, 0, 1, 2, 0};  // frame 1
  return a;
}

// Hand-made decoding error: vertex 0 off by (0.5, 0, 0) in frame 0, vertex 2 off by (0, 0, 1)
// in frame 1.
Animation TwoFrameSquareDecoded() {
  Animation d = TwoFrameSquare();
  d.position(0, 0)[0] += 0.5f;
  d.position(1, 2)[2] += 1.0f;
  return d;
}

TEST(MetricsKg, IdenticalAnimationsGiveZeroErrors) {
  const Animation a = TwoFrameSquare();
  auto m = MeasureError(a, a);
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  EXPECT_EQ(m->kg, 0.0);
  EXPECT_EQ(m->rms, 0.0);
  EXPECT_EQ(m->max, 0.0);
}

// Centroids (1,1,0) and (2,1,0): each vertex is sqrt(2) from its frame's centroid, so
// ||A - E(A)||² = 8 vertex-frames x 2 = 16; ||A - Â||² = 0.25 + 1 = 1.25;
// KG = 100 sqrt(1.25 / 16) = 100 sqrt(5) / 8 = 27.95084971874737.
TEST(MetricsKg, HandComputedFourVertexExample) {
  auto m = MeasureError(TwoFrameSquare(), TwoFrameSquareDecoded());
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  EXPECT_NEAR(m->kg, 27.95084971874737, 1e-9);
}

// Bounding box over both frames: [0,3] x [0,2] x [0,0], diagonal sqrt(13) = 3.605551275463989.
// RMS = sqrt(1.25 / 8) / sqrt(13) = 0.10963225241337866; max = 1 / sqrt(13) = 0.2773500981126146.
TEST(MetricsKg, RmsAndMaxAreRelativeToBoundingBoxDiagonal) {
  auto m = MeasureError(TwoFrameSquare(), TwoFrameSquareDecoded());
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  EXPECT_NEAR(m->bbox_diagonal, 3.605551275463989, 1e-12);
  EXPECT_NEAR(m->rms, 0.10963225241337866, 1e-12);
  EXPECT_NEAR(m->max, 0.2773500981126146, 1e-12);
}

// Frame 0: 100 sqrt(0.25 / 8) = 17.67766952966369; frame 1: 100 sqrt(1 / 8) = 35.35533905932738.
TEST(MetricsKg, PerFrameValuesByHand) {
  auto frames = ComputeFrameErrors(TwoFrameSquare(), TwoFrameSquareDecoded());
  ASSERT_TRUE(frames.ok()) << frames.status().ToString();
  ASSERT_EQ(frames->size(), 2u);
  EXPECT_NEAR((*frames)[0].kg, 17.67766952966369, 1e-9);
  EXPECT_NEAR((*frames)[1].kg, 35.35533905932738, 1e-9);
  const double diagonal = std::sqrt(13.0);
  EXPECT_NEAR((*frames)[0].max, 0.5 / diagonal, 1e-12);
  EXPECT_NEAR((*frames)[1].max, 1.0 / diagonal, 1e-12);
  EXPECT_NEAR((*frames)[0].rms, std::sqrt(0.25 / 4) / diagonal, 1e-12);
  EXPECT_NEAR((*frames)[1].rms, std::sqrt(1.0 / 4) / diagonal, 1e-12);
}

TEST(MetricsKg, DisplacementMapHoldsRelativeVertexErrors) {
  auto maps = ComputeVertexErrorMaps(TwoFrameSquare(), TwoFrameSquareDecoded());
  ASSERT_TRUE(maps.ok()) << maps.status().ToString();
  ASSERT_EQ(maps->displacement.size(), 8u);
  const double diagonal = std::sqrt(13.0);
  EXPECT_NEAR(maps->At(maps->displacement, 0, 0), 0.5 / diagonal, 1e-7);
  EXPECT_NEAR(maps->At(maps->displacement, 1, 2), 1.0 / diagonal, 1e-7);
  EXPECT_EQ(maps->At(maps->displacement, 0, 1), 0.0f);
  EXPECT_EQ(maps->At(maps->displacement, 1, 0), 0.0f);
}

TEST(MetricsKg, KgGrowsLinearlyWithTheError) {
  Animation twice = TwoFrameSquare();
  twice.position(0, 0)[0] += 1.0f;
  twice.position(1, 2)[2] += 2.0f;
  auto once = MeasureError(TwoFrameSquare(), TwoFrameSquareDecoded());
  auto doubled = MeasureError(TwoFrameSquare(), twice);
  ASSERT_TRUE(once.ok() && doubled.ok());
  EXPECT_NEAR(doubled->kg, 2.0 * once->kg, 1e-9);
}

TEST(MetricsKg, VertexCountMismatchIsAnError) {
  Animation other = TwoFrameSquare();
  other.vertex_count = 3;
  other.triangles = {{0, 1, 2}};
  other.positions.resize(2 * 3 * 3);
  auto m = MeasureError(TwoFrameSquare(), other);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(m.status().message().find("vertex count"), std::string::npos) << m.status().message();
}

TEST(MetricsKg, FrameCountMismatchIsAnError) {
  const Animation one = SubAnimation(TwoFrameSquare(), 0, 1);
  auto m = MeasureError(TwoFrameSquare(), one);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("frame count"), std::string::npos) << m.status().message();
}

TEST(MetricsKg, ConnectivityMismatchIsAnError) {
  Animation other = TwoFrameSquare();
  other.triangles = {{0, 1, 3}, {1, 2, 3}};
  auto m = MeasureError(TwoFrameSquare(), other);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("triangle 0"), std::string::npos) << m.status().message();
}

TEST(MetricsKg, InvalidDecodedAnimationIsAnError) {
  Animation broken = TwoFrameSquare();
  broken.positions[5] = std::nanf("");
  auto m = MeasureError(TwoFrameSquare(), broken);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("decoded"), std::string::npos) << m.status().message();
  EXPECT_NE(m.status().message().find("non-finite"), std::string::npos) << m.status().message();
}

TEST(MetricsKg, EmptyAnimationIsAnError) {
  Animation empty;
  auto m = MeasureError(empty, empty);
  EXPECT_FALSE(m.ok());
}

TEST(MetricsKg, CollapsedOriginalIsAnError) {
  Animation point = TwoFrameSquare();
  std::fill(point.positions.begin(), point.positions.end(), 1.0f);
  auto m = MeasureError(point, point);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().code(), StatusCode::kInvalidArgument);
}

TEST(MetricsKg, OutOfRangeOptionsAreAnError) {
  MeasureOptions options;
  options.sted_dt = 0;
  auto m = MeasureError(TwoFrameSquare(), TwoFrameSquare(), options);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("sted_dt"), std::string::npos);
  options = {};
  options.sted_speed_window = 0;
  EXPECT_FALSE(MeasureError(TwoFrameSquare(), TwoFrameSquare(), options).ok());
}

TEST(MetricsKg, BitsPerFrameVertex) {
  EXPECT_DOUBLE_EQ(BitsPerFrameVertex(1000, 100, 10), 8.0);
  EXPECT_DOUBLE_EQ(BitsPerFrameVertex(3, 2, 3), 4.0);
  EXPECT_EQ(BitsPerFrameVertex(10, 0, 3), 0.0);
}

}  // namespace
}  // namespace famc
