// The key-frame chunk on damaged input: every truncation, flipped and random bytes, a corrupted
// Draco block behind a repaired CRC, counts above the limits, overlong or over-64-bit varints and
// an unknown variant give a clean error (or, for damage a CRC cannot see, a self-consistent mesh).
#include <gtest/gtest.h>

#include <random>
#include <span>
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

// A decode of damaged bytes must fail cleanly or give a self-consistent mesh.
void ExpectErrorOrValidMesh(std::span<const uint8_t> bytes) {
  auto decoded = DecodeKeyFrame(bytes);
  if (!decoded.ok()) {
    EXPECT_FALSE(decoded.status().message().empty());
    return;
  }
  EXPECT_EQ(decoded->positions.size(), static_cast<size_t>(decoded->vertex_count) * 3);
  for (const Triangle& t : decoded->triangles) {
    for (int32_t i : t) {
      EXPECT_GE(i, 0);
      EXPECT_LT(i, decoded->vertex_count);
    }
  }
}

// Options that make the encoder write `variant` (on a grid, where every variant applies).
KeyFrameOptions OptionsFor(KeyFrameVariant variant) {
  KeyFrameOptions options;
  options.try_edgebreaker = variant != KeyFrameVariant::kSequential;
  options.try_symbol_order = variant == KeyFrameVariant::kEdgebreaker;
  options.try_context_order = variant == KeyFrameVariant::kEdgebreakerContext;
  options.try_vertex_order = variant == KeyFrameVariant::kEdgebreakerVertexOrder;
  options.keep_triangle_order = variant != KeyFrameVariant::kEdgebreakerVertexOrder;
  options.codec_order = variant == KeyFrameVariant::kCodecOrder;
  return options;
}

class KeyFrameCorruption : public ::testing::TestWithParam<KeyFrameVariant> {};

TEST_P(KeyFrameCorruption, EveryTruncationIsAnError) {
  const KeyFrameEncoding encoded = EncodeOrDie(GridMesh(8, 6, 2), OptionsFor(GetParam()));
  ASSERT_EQ(encoded.variant, GetParam());
  for (size_t length = 0; length < encoded.bytes.size(); ++length) {
    auto decoded = DecodeKeyFrame(std::span(encoded.bytes).first(length));
    EXPECT_FALSE(decoded.ok()) << "length " << length;
    if (!decoded.ok()) EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData) << length;
  }
}

TEST_P(KeyFrameCorruption, FlippedBytesGiveErrorOrValidMesh) {
  const KeyFrameEncoding encoded = EncodeOrDie(GridMesh(8, 6, 2), OptionsFor(GetParam()));
  ASSERT_EQ(encoded.variant, GetParam());
  std::mt19937 rng(1234);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> bytes = encoded.bytes;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f)
      bytes[rng() % bytes.size()] ^= static_cast<uint8_t>(1 + rng() % 255);
    ExpectErrorOrValidMesh(bytes);
  }
}

// The side-information block (the chunk's last block) damaged behind a repaired CRC, so that the
// order decoder itself sees the damage: truncations, flipped bytes and random tails.
TEST_P(KeyFrameCorruption, DamagedOrderBlockWithRepairedCrcIsHandled) {
  if (GetParam() == KeyFrameVariant::kSequential || GetParam() == KeyFrameVariant::kCodecOrder)
    GTEST_SKIP() << "no order block";
  const KeyFrameEncoding encoded = EncodeOrDie(GridMesh(8, 6, 2), OptionsFor(GetParam()));
  ByteReader r(encoded.bytes);
  ASSERT_TRUE(r.GetU8().ok() && r.GetVarint().ok() && r.GetVarint().ok());
  const uint64_t draco_size = *r.GetVarint();
  ASSERT_TRUE(r.Skip(4).ok() && r.Skip(draco_size).ok());
  const size_t draco_end = r.offset();
  const uint64_t order_size = *r.GetVarint();
  ASSERT_TRUE(r.Skip(4).ok());
  const auto order_span = *r.GetBytes(order_size);
  const std::vector<uint8_t> order(order_span.begin(), order_span.end());
  auto rebuild = [&](const std::vector<uint8_t>& block) {
    ByteWriter chunk;
    chunk.PutBytes(std::span(encoded.bytes).first(draco_end));
    chunk.PutVarint(block.size());
    chunk.PutU32(Crc32(block));
    chunk.PutBytes(block);
    return chunk.Take();
  };
  ASSERT_EQ(rebuild(order), encoded.bytes);
  std::mt19937 rng(77);
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<uint8_t> damaged = order;
    if (trial % 4 == 0) {
      damaged.resize(rng() % damaged.size());
    } else if (trial % 4 == 1) {
      for (size_t i = rng() % damaged.size(); i < damaged.size(); ++i)
        damaged[i] = static_cast<uint8_t>(rng());
    } else {
      damaged[rng() % damaged.size()] ^= static_cast<uint8_t>(1 + rng() % 255);
    }
    ExpectErrorOrValidMesh(rebuild(damaged));
  }
  // A vertex stream claiming more bytes than the block holds.
  // (kEdgebreakerContext: one byte of point count, then the vertex stream's size, one byte.)
  std::vector<uint8_t> overlong = {order[0], 0xFF, 0x7F};
  overlong.insert(overlong.end(), order.begin() + 2, order.end());
  if (GetParam() == KeyFrameVariant::kEdgebreakerContext) {
    EXPECT_EQ(DecodeKeyFrame(rebuild(overlong)).status().code(), StatusCode::kCorruptData);
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, KeyFrameCorruption,
                         ::testing::Values(KeyFrameVariant::kSequential,
                                           KeyFrameVariant::kEdgebreaker,
                                           KeyFrameVariant::kEdgebreakerContext,
                                           KeyFrameVariant::kCodecOrder,
                                           KeyFrameVariant::kEdgebreakerVertexOrder),
                         [](const auto& info) { return std::to_string(int(info.param)); });

TEST(KeyFrameCodec, RandomBytesGiveErrorOrValidMesh) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> bytes(rng() % 200);
    for (uint8_t& b : bytes) b = static_cast<uint8_t>(rng());
    if (!bytes.empty() && trial % 2 == 0) bytes[0] = static_cast<uint8_t>(trial % 6);  // 5: unknown
    ExpectErrorOrValidMesh(bytes);
  }
}

TEST(KeyFrameCodec, CorruptedDracoBlockWithRepairedCrcIsHandled) {
  // Bypass the CRC: damage the Draco bytes and recompute the checksum, so Draco itself sees
  // corrupt input. The result must still be an error or a valid mesh.
  const TestMesh m = GridMesh(8, 6, 2);
  KeyFrameOptions options;
  options.try_edgebreaker = false;
  const KeyFrameEncoding encoded = EncodeOrDie(m, options);
  auto reencode = [](std::vector<uint8_t> draco, const std::vector<uint8_t>& header) {
    ByteWriter out;
    out.PutBytes(header);
    out.PutVarint(draco.size());
    out.PutU32(Crc32(draco));
    out.PutBytes(draco);
    return out.Take();
  };
  // Header: variant, varint V (48 < 128), varint T (2 bytes for 96). Then varint size, crc.
  const std::vector<uint8_t> header(encoded.bytes.begin(), encoded.bytes.begin() + 3);
  ASSERT_EQ(header[1], m.vertex_count);
  ByteReader reader(std::span(encoded.bytes).subspan(3));
  const uint64_t size = *reader.GetVarint();
  const size_t pos = 3 + reader.offset() + 4;
  const std::vector<uint8_t> draco(encoded.bytes.begin() + pos, encoded.bytes.end());
  ASSERT_EQ(draco.size(), size);
  ASSERT_EQ(reencode(draco, header), encoded.bytes);  // the helper reproduces the format
  std::mt19937 rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> damaged = draco;
    if (trial % 3 == 0) {
      damaged.resize(rng() % damaged.size());
    } else {
      damaged[rng() % damaged.size()] ^= static_cast<uint8_t>(1 + rng() % 255);
    }
    ExpectErrorOrValidMesh(reencode(damaged, header));
  }
}

TEST(KeyFrameCodec, CountsBeyondLimitsAreRefused) {
  const KeyFrameEncoding encoded = EncodeOrDie(GridMesh(8, 6));
  Limits limits;
  limits.max_vertices = 10;
  EXPECT_EQ(DecodeKeyFrame(encoded.bytes, limits).status().code(), StatusCode::kResourceExhausted);
  limits = {};
  limits.max_triangles = 10;
  EXPECT_EQ(DecodeKeyFrame(encoded.bytes, limits).status().code(), StatusCode::kResourceExhausted);
  // A header claiming 2^40 vertices is refused before anything is allocated.
  const std::vector<uint8_t> huge = {0, 0x80, 0x80, 0x80, 0x80, 0x80, 0x20, 0};
  EXPECT_EQ(DecodeKeyFrame(huge).status().code(), StatusCode::kResourceExhausted);
}

// The chunk header with its vertex count (48, one byte) replaced by `varint` bytes.
std::vector<uint8_t> WithVertexCountBytes(std::vector<uint8_t> bytes,
                                          const std::vector<uint8_t>& varint) {
  bytes.erase(bytes.begin() + 1);
  bytes.insert(bytes.begin() + 1, varint.begin(), varint.end());
  return bytes;
}

TEST(KeyFrameCodec, RejectsAnOverlongVarintInTheChunkHeader) {
  const std::vector<uint8_t> bytes = EncodeOrDie(GridMesh(7, 5)).bytes;
  ASSERT_EQ(bytes[1], 48);
  ASSERT_TRUE(DecodeKeyFrame(WithVertexCountBytes(bytes, {48})).ok());
  const auto decoded = DecodeKeyFrame(WithVertexCountBytes(bytes, {48 | 0x80, 0x00}));
  EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData);
  EXPECT_NE(decoded.status().message().find("overlong"), std::string::npos)
      << decoded.status().message();
}

TEST(KeyFrameCodec, RejectsAVertexCountVarintAbove64Bits) {
  std::vector<uint8_t> varint(9, 0xFF);
  varint.push_back(0x7F);  // a 10th byte with more than bit 63
  const auto decoded =
      DecodeKeyFrame(WithVertexCountBytes(EncodeOrDie(GridMesh(7, 5)).bytes, varint));
  EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData);
  EXPECT_NE(decoded.status().message().find("64 bits"), std::string::npos)
      << decoded.status().message();
}

TEST(KeyFrameCodec, RejectsAnOverlongPointCountInThePermutationBlock) {
  const KeyFrameEncoding encoded =
      EncodeOrDie(GridMesh(8, 6, 3), OptionsFor(KeyFrameVariant::kEdgebreaker));
  ASSERT_EQ(encoded.variant, KeyFrameVariant::kEdgebreaker);
  // Rebuild the chunk with the permutation block's first varint (the point count) padded.
  ByteReader r(encoded.bytes);
  ASSERT_TRUE(r.GetU8().ok() && r.GetVarint().ok() && r.GetVarint().ok());
  const uint64_t draco_size = *r.GetVarint();
  ASSERT_TRUE(r.Skip(4).ok() && r.Skip(draco_size).ok());
  const size_t draco_end = r.offset();
  const uint64_t extra_size = *r.GetVarint();
  ASSERT_TRUE(r.Skip(4).ok());
  const auto extra = *r.GetBytes(extra_size);
  ByteReader extra_reader(extra);
  const uint64_t points = *extra_reader.GetVarint();
  ASSERT_LT(points, 128u * 128u);  // two bytes, padded to three below
  std::vector<uint8_t> padded = {static_cast<uint8_t>(points | 0x80),
                                 static_cast<uint8_t>((points >> 7) | 0x80), 0x00};
  padded.insert(padded.end(), extra.begin() + extra_reader.offset(), extra.end());
  ByteWriter chunk;
  chunk.PutBytes(std::span(encoded.bytes).first(draco_end));
  chunk.PutVarint(padded.size());
  chunk.PutU32(Crc32(padded));
  chunk.PutBytes(padded);
  const auto decoded = DecodeKeyFrame(chunk.bytes());
  EXPECT_EQ(decoded.status().code(), StatusCode::kCorruptData);
  EXPECT_NE(decoded.status().message().find("overlong"), std::string::npos)
      << decoded.status().message();
}

TEST(KeyFrameCodec, UnknownVariantIsUnsupported) {
  std::vector<uint8_t> bytes = EncodeOrDie(GridMesh(3, 3)).bytes;
  bytes[0] = 7;
  auto decoded = DecodeKeyFrame(bytes);
  EXPECT_EQ(decoded.status().code(), StatusCode::kUnsupported);
  EXPECT_NE(decoded.status().message().find("variant"), std::string::npos);
}

}  // namespace
}  // namespace famc
