// The kEdgebreakerVertexOrder key-frame variant (order_context_coding.h, version 2 of the vertex
// coder): the input's vertex order always, the input's triangle list only when asked, and
// otherwise the same triangles with their orientation in Draco's order.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "bitstream/byte_io.h"
#include "bitstream/crc32.h"
#include "keyframe/keyframe_codec.h"
#include "keyframe_test_meshes.h"

namespace famc {
namespace {

using testing::EncodeOrDie;
using testing::GridMesh;
using testing::TestMesh;

KeyFrameOptions VertexOrderOnly(bool keep_triangle_order) {
  KeyFrameOptions options;
  options.try_symbol_order = false;
  options.try_context_order = false;
  options.keep_triangle_order = keep_triangle_order;
  return options;
}

// Each triangle rotated to start at its smallest index (orientation kept), the list sorted.
std::vector<Triangle> CanonicalSet(std::vector<Triangle> triangles) {
  for (Triangle& t : triangles) {
    const auto smallest = std::min_element(t.begin(), t.end());
    std::rotate(t.begin(), smallest, t.end());
  }
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

// Decodes and checks the vertex order: every position within Draco's quantisation step of the
// input's vertex at the same index.
DecodedKeyFrame DecodeWithVertexOrderKept(const TestMesh& m, const KeyFrameEncoding& encoded) {
  auto decoded = DecodeKeyFrame(encoded.bytes);
  EXPECT_TRUE(decoded.ok()) << decoded.status().ToString();
  if (!decoded.ok()) return {};
  EXPECT_EQ(decoded->vertex_count, m.vertex_count);
  EXPECT_FALSE(decoded->codec_order);
  EXPECT_EQ(decoded->positions, encoded.decoded_positions);
  EXPECT_EQ(decoded->positions.size(), m.positions.size());
  for (size_t i = 0; i < m.positions.size() && i < decoded->positions.size(); ++i)
    EXPECT_NEAR(decoded->positions[i], m.positions[i], 1e-3) << "coordinate " << i;
  return std::move(decoded).value();
}

TEST(KeyFrameVertexOrder, KeepsTheVertexOrderAndTheTriangleSet) {
  const TestMesh m = GridMesh(24, 18, 11);
  const KeyFrameEncoding encoded = EncodeOrDie(m, VertexOrderOnly(false));
  ASSERT_EQ(encoded.variant, KeyFrameVariant::kEdgebreakerVertexOrder);
  const DecodedKeyFrame decoded = DecodeWithVertexOrderKept(m, encoded);
  EXPECT_NE(decoded.triangles, m.triangles);  // a shuffled list: Draco's order differs
  EXPECT_EQ(CanonicalSet(decoded.triangles), CanonicalSet(m.triangles));
  EXPECT_EQ(decoded.triangles, encoded.coded_triangles);
  EXPECT_TRUE(encoded.input_of_coded.empty());
  EXPECT_EQ(encoded.sizes.order_triangle_bytes, 0);
  EXPECT_GT(encoded.sizes.order_vertex_bytes, 0);
}

TEST(KeyFrameVertexOrder, KeepsTheTriangleListWhenAsked) {
  const TestMesh m = GridMesh(24, 18, 11);
  const KeyFrameEncoding encoded = EncodeOrDie(m, VertexOrderOnly(true));
  ASSERT_EQ(encoded.variant, KeyFrameVariant::kEdgebreakerVertexOrder);
  EXPECT_EQ(DecodeWithVertexOrderKept(m, encoded).triangles, m.triangles);
  EXPECT_TRUE(encoded.coded_triangles.empty());
  EXPECT_GT(encoded.sizes.order_triangle_bytes, 0);
}

TEST(KeyFrameVertexOrder, DroppingTheTriangleOrderMakesTheChunkSmaller) {
  for (const unsigned seed : {0u, 7u}) {
    const TestMesh m = GridMesh(30, 20, seed);
    const KeyFrameEncoding kept = EncodeOrDie(m, VertexOrderOnly(true));
    const KeyFrameEncoding dropped = EncodeOrDie(m, VertexOrderOnly(false));
    EXPECT_LT(dropped.sizes.total_bytes, kept.sizes.total_bytes) << "seed " << seed;
    EXPECT_EQ(dropped.sizes.order_vertex_bytes, kept.sizes.order_vertex_bytes) << "seed " << seed;
  }
}

TEST(KeyFrameVertexOrder, CoherentVertexOrderCostsFarLessThanARandomOne) {
  const KeyFrameEncoding coherent = EncodeOrDie(GridMesh(24, 18), VertexOrderOnly(false));
  const KeyFrameEncoding random = EncodeOrDie(GridMesh(24, 18, 3), VertexOrderOnly(false));
  ASSERT_EQ(coherent.variant, KeyFrameVariant::kEdgebreakerVertexOrder);
  EXPECT_LT(coherent.sizes.order_vertex_bytes * 3, random.sizes.order_vertex_bytes);
}

TEST(KeyFrameVertexOrder, IsTheDefaultChoiceWithoutTheTriangleOrder) {
  KeyFrameOptions options;
  options.keep_triangle_order = false;
  const KeyFrameEncoding encoded = EncodeOrDie(GridMesh(30, 20, 5), options);
  EXPECT_EQ(encoded.variant, KeyFrameVariant::kEdgebreakerVertexOrder);
}

TEST(KeyFrameVertexOrder, SplitVerticesRoundTrip) {
  const TestMesh m = testing::SplitVertexMesh();
  for (const bool keep : {false, true}) {
    const KeyFrameEncoding encoded = EncodeOrDie(m, VertexOrderOnly(keep));
    ASSERT_EQ(encoded.variant, KeyFrameVariant::kEdgebreakerVertexOrder) << keep;
    const DecodedKeyFrame decoded = DecodeWithVertexOrderKept(m, encoded);
    if (keep)
      EXPECT_EQ(decoded.triangles, m.triangles);
    else
      EXPECT_EQ(CanonicalSet(decoded.triangles), CanonicalSet(m.triangles));
  }
}

// The chunk with its order block edited by edit(block, offset of the flags byte), the CRC
// repaired.
template <class Edit>
std::vector<uint8_t> WithOrderBlock(const KeyFrameEncoding& encoded, Edit edit) {
  ByteReader r(encoded.bytes);
  const uint8_t variant = *r.GetU8();
  const uint64_t v = *r.GetVarint(), t = *r.GetVarint();
  const uint64_t draco_size = *r.GetVarint();
  const uint32_t draco_crc = *r.GetU32();
  const std::vector<uint8_t> draco(encoded.bytes.begin() + r.offset(),
                                   encoded.bytes.begin() + r.offset() + draco_size);
  (void)r.GetBytes(draco_size);
  const uint64_t order_size = *r.GetVarint();
  (void)r.GetU32();
  std::vector<uint8_t> order(encoded.bytes.begin() + r.offset(),
                             encoded.bytes.begin() + r.offset() + order_size);
  ByteReader point_count(order);
  (void)point_count.GetVarint();
  edit(order, point_count.offset());
  ByteWriter w;
  w.PutU8(variant);
  w.PutVarint(v);
  w.PutVarint(t);
  w.PutVarint(draco.size());
  w.PutU32(draco_crc);
  w.PutBytes(draco);
  w.PutVarint(order.size());
  w.PutU32(Crc32(order));
  w.PutBytes(order);
  return w.Take();
}

template <class Change>
std::vector<uint8_t> WithOrderFlags(const KeyFrameEncoding& encoded, Change change) {
  return WithOrderBlock(encoded, [&](std::vector<uint8_t>& block, size_t flags) {
    block[flags] = change(block[flags]);
  });
}

TEST(KeyFrameVertexOrder, RejectsUnknownOrderFlags) {
  const KeyFrameEncoding encoded = EncodeOrDie(GridMesh(8, 6, 2), VertexOrderOnly(false));
  ASSERT_EQ(encoded.variant, KeyFrameVariant::kEdgebreakerVertexOrder);
  auto same = [](uint8_t f) { return f; };
  ASSERT_TRUE(DecodeKeyFrame(WithOrderFlags(encoded, same)).ok());  // the rebuild itself is fine
  auto unknown_bit = [](uint8_t f) { return static_cast<uint8_t>(f | 0x10); };
  auto top_bit = [](uint8_t f) { return static_cast<uint8_t>(f | 0x80); };
  for (const auto& damaged :
       {WithOrderFlags(encoded, unknown_bit), WithOrderFlags(encoded, top_bit)}) {
    auto decoded = DecodeKeyFrame(damaged);
    ASSERT_FALSE(decoded.ok());
    EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData);
    EXPECT_NE(decoded.status().message().find("order flags"), std::string::npos)
        << decoded.status().message();
  }
}

TEST(KeyFrameVertexOrder, RejectsANonFiniteLabelGradient) {
  const KeyFrameEncoding encoded = EncodeOrDie(GridMesh(8, 6, 2), VertexOrderOnly(false));
  ASSERT_EQ(encoded.variant, KeyFrameVariant::kEdgebreakerVertexOrder);
  for (const float bad :
       {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), 1e30f}) {
    // Escape base 3 with a gradient of (bad, 0, 0) inserted after the flags.
    auto damaged = WithOrderBlock(encoded, [&](std::vector<uint8_t>& block, size_t flags) {
      if ((block[flags] & 0x0c) == 0x0c)
        block.erase(block.begin() + flags + 1, block.begin() + flags + 13);
      block[flags] |= 0x0c;
      ByteWriter g;
      g.PutU32(std::bit_cast<uint32_t>(bad));
      g.PutU32(0);
      g.PutU32(0);
      const std::vector<uint8_t> bytes = g.Take();
      block.insert(block.begin() + flags + 1, bytes.begin(), bytes.end());
    });
    auto decoded = DecodeKeyFrame(damaged);
    ASSERT_FALSE(decoded.ok()) << bad;
    EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData);
    EXPECT_NE(decoded.status().message().find("gradient"), std::string::npos)
        << decoded.status().message();
  }
}

TEST(KeyFrameVertexOrder, RejectsATriangleStreamTheFlagsDoNotAnnounce) {
  // The triangle-order bit cleared on a chunk that carries the stream: bytes left over.
  const KeyFrameEncoding encoded = EncodeOrDie(GridMesh(8, 6, 2), VertexOrderOnly(true));
  ASSERT_EQ(encoded.variant, KeyFrameVariant::kEdgebreakerVertexOrder);
  auto decoded = DecodeKeyFrame(
      WithOrderFlags(encoded, [](uint8_t f) { return static_cast<uint8_t>(f & ~1); }));
  ASSERT_FALSE(decoded.ok());
  EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData);
}

}  // namespace
}  // namespace famc
