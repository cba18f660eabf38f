// The kEdgebreakerCleaned key-frame variant (mesh_leftovers.h): a mesh with unused vertices and
// triangles that repeat an index keeps edgebreaker and the mesh position predictor for its
// clean part, and decodes to the input exactly (the unused positions bit for bit).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "bitstream/byte_io.h"
#include "famc/vertex_order.h"
#include "keyframe/keyframe_codec.h"
#include "keyframe/mesh_leftovers.h"
#include "keyframe_test_meshes.h"

namespace famc {
namespace {

using testing::EncodeOrDie;
using testing::GridMesh;
using testing::TestMesh;

// A shuffled grid with three stray vertices (one first, one inside, one last) and two collapsed
// triangles in its list.
TestMesh MeshWithLeftovers() {
  TestMesh m = GridMesh(20, 14, 6);
  auto insert_vertex = [&](int32_t at, float x) {
    for (Triangle& t : m.triangles)
      for (int32_t& v : t)
        if (v >= at) ++v;
    m.positions.insert(m.positions.begin() + at * 3, {x, 7.25f, -3.5f});
    ++m.vertex_count;
  };
  insert_vertex(0, 100.f);
  insert_vertex(m.vertex_count / 2, -0.123456f);
  insert_vertex(m.vertex_count, 1e-7f);
  m.triangles.insert(m.triangles.begin() + 5, Triangle{3, 3, 9});
  m.triangles.push_back({m.triangles[40][0], m.triangles[40][1], m.triangles[40][0]});
  return m;
}

KeyFrameOptions Triangles(bool keep) {
  KeyFrameOptions options;
  options.keep_triangle_order = keep;
  return options;
}

void ExpectPositions(const TestMesh& m, const KeyFrameEncoding& encoded,
                     const DecodedKeyFrame& decoded) {
  ASSERT_EQ(decoded.vertex_count, m.vertex_count);
  EXPECT_EQ(decoded.positions, encoded.decoded_positions);
  std::vector<uint8_t> used(m.vertex_count, 0);
  for (const Triangle& t : m.triangles)
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
      for (const int32_t v : t) used[v] = 1;
  ASSERT_EQ(std::count(used.begin(), used.end(), 0), 3);
  for (int32_t stray = 0; stray < m.vertex_count; ++stray)
    if (!used[stray])
      for (int k = 0; k < 3; ++k)  // exact, not quantised
        EXPECT_EQ(decoded.positions[stray * 3 + k], m.positions[stray * 3 + k]) << stray;
  for (size_t i = 0; i < m.positions.size(); ++i)
    EXPECT_NEAR(decoded.positions[i], m.positions[i], 0.01) << "coordinate " << i;
}

TEST(KeyFrameLeftovers, KeepsEdgebreakerAndTheExactTriangleList) {
  const TestMesh m = MeshWithLeftovers();
  const KeyFrameEncoding encoded = EncodeOrDie(m, Triangles(true));
  ASSERT_EQ(encoded.variant, KeyFrameVariant::kEdgebreakerCleaned);
  auto decoded = DecodeKeyFrame(encoded.bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded->triangles, m.triangles);
  ExpectPositions(m, encoded, *decoded);
}

TEST(KeyFrameLeftovers, WithTheCodecsTriangleOrderKeepsTheSet) {
  const TestMesh m = MeshWithLeftovers();
  const KeyFrameEncoding encoded = EncodeOrDie(m, Triangles(false));
  ASSERT_EQ(encoded.variant, KeyFrameVariant::kEdgebreakerCleaned);
  auto decoded = DecodeKeyFrame(encoded.bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_TRUE(SameTriangleSet(decoded->triangles, m.triangles));
  EXPECT_EQ(decoded->triangles, encoded.coded_triangles);
  ExpectPositions(m, encoded, *decoded);
}

TEST(KeyFrameLeftovers, IsFarSmallerThanTheSequentialFallback) {
  const KeyFrameEncoding encoded = EncodeOrDie(MeshWithLeftovers(), Triangles(false));
  ASSERT_GT(encoded.sizes.sequential_total_bytes, 0);
  EXPECT_LT(encoded.sizes.total_bytes * 3, encoded.sizes.sequential_total_bytes * 2);
}

TEST(KeyFrameLeftovers, PartsCountTheLeftoversApart) {
  const KeyFrameEncoding encoded = EncodeOrDie(MeshWithLeftovers(), Triangles(false));
  auto parts = PeekKeyFrameParts(encoded.bytes);
  ASSERT_TRUE(parts.ok()) << parts.status().ToString();
  EXPECT_EQ(parts->variant, KeyFrameVariant::kEdgebreakerCleaned);
  EXPECT_GE(parts->leftover_bytes, 3 * 12);  // three exact positions at least
  EXPECT_TRUE(parts->codec_triangle_order);
  // Framing is the variant, two counts and three block headers (size varint + CRC): the
  // leftovers are not in it.
  EXPECT_GT(parts->framing_bytes, 0);
  EXPECT_LT(parts->framing_bytes, 32);
}

TEST(KeyFrameLeftovers, EveryTruncationIsAnError) {
  const KeyFrameEncoding encoded = EncodeOrDie(MeshWithLeftovers(), Triangles(true));
  for (size_t length = 0; length < encoded.bytes.size(); length += 7) {
    auto decoded = DecodeKeyFrame(std::span(encoded.bytes).first(length));
    ASSERT_FALSE(decoded.ok()) << "length " << length;
    EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData) << length;
  }
}

// Decoding a hand-made block for a chunk of 10 vertices and 8 triangles.
StatusOr<MeshLeftovers> Decode(const ByteWriter& w) {
  ByteWriter copy = w;
  const std::vector<uint8_t> bytes = copy.Take();
  return DecodeLeftovers(bytes, 10, 8);
}

ByteWriter OneUnusedVertex(uint64_t gap, float x) {
  ByteWriter w;
  w.PutVarint(1);
  w.PutVarint(gap);
  w.PutF32(x);
  w.PutF32(0);
  w.PutF32(0);
  return w;
}

TEST(KeyFrameLeftovers, RejectsMalformedBlocks) {
  ByteWriter good = OneUnusedVertex(4, 1.f);
  good.PutVarint(1);
  good.PutVarint(3);
  good.PutVarint(2), good.PutVarint(2), good.PutVarint(5);
  auto ok = Decode(good);
  ASSERT_TRUE(ok.ok()) << ok.status().ToString();
  EXPECT_EQ(ok->unused, std::vector<int32_t>{3});
  EXPECT_EQ(ok->degenerate_at, std::vector<int64_t>{2});

  ByteWriter zero_gap = OneUnusedVertex(0, 1.f);
  zero_gap.PutVarint(0);
  ByteWriter past_the_end = OneUnusedVertex(11, 1.f);
  past_the_end.PutVarint(0);
  ByteWriter not_finite = OneUnusedVertex(2, std::numeric_limits<float>::quiet_NaN());
  not_finite.PutVarint(0);
  ByteWriter not_degenerate = OneUnusedVertex(2, 1.f);
  not_degenerate.PutVarint(1);
  not_degenerate.PutVarint(1);
  not_degenerate.PutVarint(1), not_degenerate.PutVarint(2), not_degenerate.PutVarint(3);
  ByteWriter vertex_out_of_range = OneUnusedVertex(2, 1.f);
  vertex_out_of_range.PutVarint(1);
  vertex_out_of_range.PutVarint(1);
  vertex_out_of_range.PutVarint(10), vertex_out_of_range.PutVarint(10),
      vertex_out_of_range.PutVarint(1);
  ByteWriter every_vertex_unused;
  every_vertex_unused.PutVarint(10);
  ByteWriter trailing = OneUnusedVertex(2, 1.f);
  trailing.PutVarint(0);
  trailing.PutU8(0);
  for (const ByteWriter* bad : {&zero_gap, &past_the_end, &not_finite, &not_degenerate,
                                &vertex_out_of_range, &every_vertex_unused, &trailing}) {
    auto decoded = Decode(*bad);
    ASSERT_FALSE(decoded.ok());
    EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData);
    EXPECT_FALSE(decoded.status().message().empty());
  }
}

}  // namespace
}  // namespace famc
