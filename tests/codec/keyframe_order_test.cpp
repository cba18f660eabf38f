// The kEdgebreakerContext key-frame variant (keyframe/order_context_coding.h): exact vertex
// order, triangle order and corner rotation on random and coherent orders, its choice when it
// is the smaller edgebreaker chunk, and split vertices.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "keyframe/keyframe_codec.h"
#include "keyframe_test_meshes.h"

namespace famc {
namespace {

using testing::EncodeOrDie;
using testing::GridMesh;
using testing::TestMesh;

// Variant 4 (keyframe_vertex_order_test.cpp) off: the two older order codings alone.
KeyFrameOptions ContextOnly() {
  KeyFrameOptions options;
  options.try_symbol_order = false;
  options.try_vertex_order = false;
  return options;
}

KeyFrameOptions SymbolsOnly() {
  KeyFrameOptions options;
  options.try_context_order = false;
  options.try_vertex_order = false;
  return options;
}

KeyFrameOptions SymbolsAndContext() {
  KeyFrameOptions options;
  options.try_vertex_order = false;
  return options;
}

void ExpectOrderKept(const TestMesh& m, const KeyFrameEncoding& encoded) {
  auto decoded = DecodeKeyFrame(encoded.bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded->vertex_count, m.vertex_count);
  EXPECT_EQ(decoded->triangles, m.triangles);
  EXPECT_EQ(decoded->positions, encoded.decoded_positions);
}

TEST(KeyFrameContextOrder, RandomOrderRoundTripsExactly) {
  const TestMesh m = GridMesh(24, 18, 11);
  const KeyFrameEncoding encoded = EncodeOrDie(m, ContextOnly());
  ASSERT_EQ(encoded.variant, KeyFrameVariant::kEdgebreakerContext);
  ExpectOrderKept(m, encoded);
}

TEST(KeyFrameContextOrder, CoherentOrderRoundTripsExactly) {
  const TestMesh m = GridMesh(24, 18);
  const KeyFrameEncoding encoded = EncodeOrDie(m, ContextOnly());
  ASSERT_EQ(encoded.variant, KeyFrameVariant::kEdgebreakerContext);
  ExpectOrderKept(m, encoded);
}

TEST(KeyFrameContextOrder, CoherentOrderCostsFarLessThanARandomOne) {
  const KeyFrameEncoding coherent = EncodeOrDie(GridMesh(24, 18), ContextOnly());
  const KeyFrameEncoding random = EncodeOrDie(GridMesh(24, 18, 3), ContextOnly());
  EXPECT_LT(coherent.sizes.permutation_bytes * 3, random.sizes.permutation_bytes);
  EXPECT_EQ(coherent.sizes.permutation_bytes,
            coherent.sizes.order_vertex_bytes + coherent.sizes.order_triangle_bytes);
}

TEST(KeyFrameContextOrder, RotatedCornersAndReversedTrianglesRoundTrip) {
  TestMesh m = GridMesh(16, 12);
  std::mt19937 rng(5);
  for (Triangle& t : m.triangles) std::rotate(t.begin(), t.begin() + rng() % 3, t.end());
  std::reverse(m.triangles.begin(), m.triangles.end());
  ExpectOrderKept(m, EncodeOrDie(m, ContextOnly()));
}

TEST(KeyFrameContextOrder, ChosenWhenSmallerThanTheSymbolCodedOrder) {
  const TestMesh m = GridMesh(30, 20);
  const KeyFrameEncoding symbols = EncodeOrDie(m, SymbolsOnly());
  const KeyFrameEncoding both = EncodeOrDie(m, SymbolsAndContext());
  ASSERT_EQ(symbols.variant, KeyFrameVariant::kEdgebreaker);
  EXPECT_EQ(both.variant, KeyFrameVariant::kEdgebreakerContext);
  EXPECT_LT(both.sizes.total_bytes, symbols.sizes.total_bytes);
  EXPECT_EQ(both.sizes.context_total_bytes, both.sizes.total_bytes);
}

TEST(KeyFrameContextOrder, SplitVerticesRoundTripExactly) {
  const TestMesh m = testing::SplitVertexMesh();
  const KeyFrameEncoding encoded = EncodeOrDie(m, ContextOnly());
  ASSERT_EQ(encoded.variant, KeyFrameVariant::kEdgebreakerContext);
  ExpectOrderKept(m, encoded);
}

}  // namespace
}  // namespace famc
