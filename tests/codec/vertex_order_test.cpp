// `vertex_order = codec` (famc/vertex_order.h): the key frame is Draco's stream alone, the
// decoder returns the codec's order, the encoder reports the map, and AlignToOriginal recovers it
// from the original, so comparisons against the original stay correct.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "famc/decoder.h"
#include "famc/encoder.h"
#include "famc/metrics.h"
#include "famc/vertex_order.h"
#include "keyframe/keyframe_codec.h"
#include "keyframe_test_meshes.h"
#include "synthetic.h"

namespace famc {
namespace {

using testing::EncodeOrDie;
using testing::GridMesh;

KeyFrameOptions CodecOrder(int bits = 14) {
  KeyFrameOptions options;
  options.codec_order = true;
  options.position_bits = bits;
  return options;
}

TEST(VertexOrder, CodecOrderKeyFrameIsDracoAloneWithAPermutation) {
  const testing::TestMesh m = GridMesh(20, 15, 7);
  const KeyFrameEncoding codec = EncodeOrDie(m, CodecOrder());
  ASSERT_EQ(codec.variant, KeyFrameVariant::kCodecOrder);
  EXPECT_EQ(codec.sizes.order_vertex_bytes + codec.sizes.permutation_bytes, 0);
  EXPECT_LE(codec.sizes.total_bytes, codec.sizes.draco_bytes + 16);  // framing only
  std::vector<int32_t> sorted = codec.input_of_coded;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int32_t> identity(m.vertex_count);
  std::iota(identity.begin(), identity.end(), 0);
  EXPECT_EQ(sorted, identity);
  auto decoded = DecodeKeyFrame(codec.bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_TRUE(decoded->codec_order);
  EXPECT_EQ(decoded->triangles, codec.coded_triangles);
  EXPECT_EQ(decoded->positions, codec.decoded_positions);
}

TEST(VertexOrder, CodecOrderDoesNotDependOnThePositionBits) {
  const testing::TestMesh m = GridMesh(16, 12, 3);
  const KeyFrameEncoding a = EncodeOrDie(m, CodecOrder(8));
  const KeyFrameEncoding b = EncodeOrDie(m, CodecOrder(20));
  EXPECT_EQ(a.input_of_coded, b.input_of_coded);
  EXPECT_EQ(a.coded_triangles, b.coded_triangles);
}

TEST(VertexOrder, SplitVerticesKeepTheOrder) {
  testing::TestMesh m = GridMesh(10, 10, 4);
  m.vertex_count += 1;
  m.positions.insert(m.positions.end(), {0.5f, 0.5f, 1.f});
  m.triangles.push_back({m.triangles[20][0], m.triangles[20][1], m.vertex_count - 1});
  const KeyFrameEncoding encoded = EncodeOrDie(m, CodecOrder());
  EXPECT_NE(encoded.variant, KeyFrameVariant::kCodecOrder);
  EXPECT_TRUE(encoded.input_of_coded.empty());
}

TEST(VertexOrder, CodecOrderStreamDecodesToTheReconstructionRenumbered) {
  const Animation input = testing::WavySheet(10, 8, false);
  EncoderOptions options;
  options.vertex_order = VertexOrder::kCodec;
  options.target_clusters = 4;
  auto encoded = EncodeAnimation(input, options);
  ASSERT_TRUE(encoded.ok()) << encoded.status().ToString();
  ASSERT_EQ(encoded->input_of_coded.size(), static_cast<size_t>(input.vertex_count));
  EXPECT_EQ(encoded->reconstruction.triangles, input.triangles);
  auto decoded = Decode(encoded->bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded->info.key_frame.vertex_order, VertexOrder::kCodec);
  EXPECT_NE(decoded->animation.triangles, input.triangles);
  const Animation back = ToInputOrder(decoded->animation, encoded->input_of_coded, input.triangles);
  EXPECT_EQ(back.positions, encoded->reconstruction.positions);
  EXPECT_EQ(ToInputOrder(decoded->partition, encoded->input_of_coded), encoded->partition);
  // What eval does: recompute the map from the original alone.
  auto aligned = AlignToOriginal(input, decoded->animation);
  ASSERT_TRUE(aligned.ok()) << aligned.status().ToString();
  EXPECT_EQ(aligned->positions, encoded->reconstruction.positions);
  EXPECT_EQ(aligned->triangles, input.triangles);
}

TEST(VertexOrder, KeepOrderStreamSaysSoAndAlignsAsItIs) {
  const Animation input = testing::WavySheet(10, 8, false);
  EncoderOptions options;
  options.target_clusters = 4;
  options.triangle_order = TriangleOrder::kKeep;
  auto encoded = EncodeAnimation(input, options);
  ASSERT_TRUE(encoded.ok()) << encoded.status().ToString();
  EXPECT_TRUE(encoded->input_of_coded.empty());
  auto decoded = Decode(encoded->bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded->info.key_frame.vertex_order, VertexOrder::kKeep);
  EXPECT_EQ(decoded->info.key_frame.triangle_order, TriangleOrder::kKeep);
  EXPECT_EQ(decoded->animation.triangles, input.triangles);
  auto aligned = AlignToOriginal(input, decoded->animation);
  ASSERT_TRUE(aligned.ok());
  EXPECT_EQ(aligned->positions, decoded->animation.positions);
}

// The default: vertices in the input's order, the triangles in Draco's. The encoder's
// reconstruction has the decoder's positions and the input's list, and both measure against
// the original (the same triangles in another order).
TEST(VertexOrder, DefaultKeepsTheVerticesAndLetsTheCodecOrderTheTriangles) {
  Animation input = testing::WavySheet(10, 8, false);
  std::reverse(input.triangles.begin(), input.triangles.end());  // surely not Draco's order
  EncoderOptions options;
  options.target_clusters = 4;
  auto encoded = EncodeAnimation(input, options);
  ASSERT_TRUE(encoded.ok()) << encoded.status().ToString();
  EXPECT_TRUE(encoded->input_of_coded.empty());
  auto decoded = Decode(encoded->bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded->info.key_frame.variant,
            static_cast<int>(KeyFrameVariant::kEdgebreakerVertexOrder));
  EXPECT_EQ(decoded->info.key_frame.vertex_order, VertexOrder::kKeep);
  EXPECT_EQ(decoded->info.key_frame.triangle_order, TriangleOrder::kCodec);
  EXPECT_EQ(decoded->info.key_frame.order_triangle_bytes, 0u);
  EXPECT_NE(decoded->animation.triangles, input.triangles);
  EXPECT_TRUE(SameTriangleSet(decoded->animation.triangles, input.triangles));
  EXPECT_EQ(encoded->reconstruction.triangles, input.triangles);
  EXPECT_EQ(decoded->animation.positions, encoded->reconstruction.positions);
  auto measured = AnalyzeError(input, decoded->animation, {}, false, false);
  ASSERT_TRUE(measured.ok()) << measured.status().ToString();
  auto reference = AnalyzeError(input, encoded->reconstruction, {}, false, false);
  ASSERT_TRUE(reference.ok()) << reference.status().ToString();
  EXPECT_EQ(measured->measures.kg, reference->measures.kg);
  EXPECT_EQ(measured->measures.sted, reference->measures.sted);
  EXPECT_EQ(decoded->partition, encoded->partition);
  auto aligned = AlignToOriginal(input, decoded->animation);
  ASSERT_TRUE(aligned.ok()) << aligned.status().ToString();
  EXPECT_EQ(aligned->triangles, input.triangles);
  EXPECT_EQ(aligned->positions, decoded->animation.positions);
}

TEST(VertexOrder, SameTriangleSetIgnoresOrderAndRotationButNotOrientation) {
  const std::vector<Triangle> a = {{0, 1, 2}, {2, 1, 3}};
  EXPECT_TRUE(SameTriangleSet(a, std::vector<Triangle>{{1, 3, 2}, {1, 2, 0}}));
  EXPECT_FALSE(SameTriangleSet(a, std::vector<Triangle>{{0, 2, 1}, {2, 1, 3}}));  // flipped
  EXPECT_FALSE(SameTriangleSet(a, std::vector<Triangle>{{0, 1, 2}}));
}

TEST(VertexOrder, AlignRefusesAnUnrelatedConnectivity) {
  const Animation input = testing::WavySheet(6, 3, false);
  Animation other = input;
  std::swap(other.triangles[0][1], other.triangles[1][2]);
  EXPECT_EQ(AlignToOriginal(input, other).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace famc
