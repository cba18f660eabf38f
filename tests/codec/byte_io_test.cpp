#include "bitstream/byte_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "bitstream/crc32.h"

namespace famc {
namespace {

TEST(ByteWriterTest, WritesLittleEndian) {
  ByteWriter w;
  w.PutU16(0x0102);
  w.PutU32(0x03040506);
  EXPECT_EQ(w.bytes(), (std::vector<uint8_t>{0x02, 0x01, 0x06, 0x05, 0x04, 0x03}));
}

TEST(ByteIoTest, FixedWidthValuesRoundTrip) {
  ByteWriter w;
  w.PutU8(0xAB);
  w.PutU16(0xBEEF);
  w.PutU32(0xDEADBEEF);
  w.PutU64(0x0123456789ABCDEFull);
  w.PutF32(-1.5f);
  w.PutF64(std::numeric_limits<double>::infinity());
  const std::vector<uint8_t> bytes = w.Take();
  ByteReader r(bytes);
  EXPECT_EQ(*r.GetU8(), 0xAB);
  EXPECT_EQ(*r.GetU16(), 0xBEEF);
  EXPECT_EQ(*r.GetU32(), 0xDEADBEEFu);
  EXPECT_EQ(*r.GetU64(), 0x0123456789ABCDEFull);
  EXPECT_EQ(*r.GetF32(), -1.5f);
  EXPECT_TRUE(std::isinf(*r.GetF64()));
  EXPECT_TRUE(r.at_end());
}

TEST(ByteIoTest, VarintsRoundTripIncludingExtremes) {
  std::mt19937_64 rng(17);
  std::vector<uint64_t> values = {0, 1, 127, 128, 16383, 16384, ~uint64_t{0}, uint64_t{1} << 63};
  for (int i = 0; i < 1000; ++i) values.push_back(rng() >> (rng() % 64));
  ByteWriter w;
  for (uint64_t v : values) w.PutVarint(v);
  const std::vector<uint8_t> bytes = w.Take();
  ByteReader r(bytes);
  for (uint64_t v : values) EXPECT_EQ(*r.GetVarint(), v);
  EXPECT_TRUE(r.at_end());
}

TEST(ByteIoTest, VarintSizes) {
  ByteWriter w;
  w.PutVarint(127);
  EXPECT_EQ(w.size(), 1u);
  w.PutVarint(128);
  EXPECT_EQ(w.size(), 3u);
  w.PutVarint(~uint64_t{0});
  EXPECT_EQ(w.size(), 13u);
}

TEST(ByteIoTest, StringsAndBytesRoundTrip) {
  ByteWriter w;
  w.PutString("cow");
  w.PutString("");
  const uint8_t raw[] = {9, 8, 7};
  w.PutBytes(raw);
  const std::vector<uint8_t> bytes = w.Take();
  ByteReader r(bytes);
  EXPECT_EQ(*r.GetString(), "cow");
  EXPECT_EQ(*r.GetString(), "");
  const auto view = r.GetBytes(3);
  ASSERT_TRUE(view.ok());
  EXPECT_EQ(std::vector<uint8_t>(view->begin(), view->end()), (std::vector<uint8_t>{9, 8, 7}));
}

TEST(ByteIoTest, PatchU32OverwritesInPlace) {
  ByteWriter w;
  w.PutU32(0);
  w.PutU8(5);
  w.PatchU32(0, 0x11223344);
  ByteReader r(w.bytes());
  EXPECT_EQ(*r.GetU32(), 0x11223344u);
  EXPECT_EQ(*r.GetU8(), 5);
}

TEST(ByteReaderTest, TruncatedReadFailsWithOffsetsAndDoesNotMove) {
  const std::vector<uint8_t> bytes = {1, 2, 3};
  ByteReader r(bytes, "header");
  ASSERT_TRUE(r.GetU8().ok());
  const auto v = r.GetU32();
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.status().code(), StatusCode::kCorruptData);
  EXPECT_EQ(v.status().message(), "header: truncated: needed 4 bytes at offset 1, have 2");
  EXPECT_EQ(r.offset(), 1u);
  EXPECT_EQ(r.remaining(), 2u);
}

TEST(ByteReaderTest, EveryGetRejectsEmptyInput) {
  ByteReader r(std::span<const uint8_t>{});
  EXPECT_FALSE(r.GetU8().ok());
  EXPECT_FALSE(r.GetU16().ok());
  EXPECT_FALSE(r.GetU32().ok());
  EXPECT_FALSE(r.GetU64().ok());
  EXPECT_FALSE(r.GetF32().ok());
  EXPECT_FALSE(r.GetF64().ok());
  EXPECT_FALSE(r.GetVarint().ok());
  EXPECT_FALSE(r.GetString().ok());
  EXPECT_FALSE(r.GetBytes(1).ok());
  EXPECT_FALSE(r.Skip(1).ok());
  EXPECT_TRUE(r.GetBytes(0).ok());
}

TEST(ByteReaderTest, HugeLengthsAreRejectedWithoutAllocating) {
  ByteWriter w;
  w.PutVarint(uint64_t{1} << 40);
  const std::vector<uint8_t> bytes = w.Take();
  ByteReader r(bytes);
  EXPECT_FALSE(r.GetString(~uint64_t{0}).ok());
  EXPECT_EQ(r.offset(), 0u);
  EXPECT_FALSE(r.GetBytes(~uint64_t{0}).ok());
  EXPECT_FALSE(r.GetString(10).ok());
}

// Reads one varint from `bytes`; the status message when it fails.
StatusOr<uint64_t> ReadVarint(const std::vector<uint8_t>& bytes) {
  ByteReader r(bytes, "test");
  auto v = r.GetVarint();
  if (!v.ok()) EXPECT_EQ(r.offset(), 0u) << "a failed read must not move";
  return v;
}

void ExpectVarintRefused(const std::vector<uint8_t>& bytes, const std::string& word) {
  const auto v = ReadVarint(bytes);
  ASSERT_FALSE(v.ok()) << "accepted as " << *v;
  EXPECT_EQ(v.status().code(), StatusCode::kCorruptData);
  EXPECT_NE(v.status().message().find(word), std::string::npos) << v.status().message();
  EXPECT_NE(v.status().message().find("test: "), std::string::npos) << v.status().message();
}

TEST(ByteReaderTest, AcceptsTheLargestTenByteVarint) {
  std::vector<uint8_t> max(9, 0xFF);
  max.push_back(0x01);  // bit 63
  EXPECT_EQ(*ReadVarint(max), ~uint64_t{0});
  std::vector<uint8_t> top(9, 0x80);
  top.push_back(0x01);
  EXPECT_EQ(*ReadVarint(top), uint64_t{1} << 63);
}

TEST(ByteReaderTest, RejectsAVarintLongerThanTenBytes) {
  ExpectVarintRefused(std::vector<uint8_t>(11, 0x80), "longer than 10 bytes");
  std::vector<uint8_t> continued(9, 0xFF);
  continued.push_back(0x81);  // bit 63 with a continuation flag
  continued.push_back(0x00);
  ExpectVarintRefused(continued, "longer than 10 bytes");
}

TEST(ByteReaderTest, RejectsATenthVarintByteCarryingMoreThanBit63) {
  for (uint8_t tenth : {0x02, 0x03, 0x40, 0x7F}) {
    std::vector<uint8_t> too_big(9, 0xFF);
    too_big.push_back(tenth);
    ExpectVarintRefused(too_big, "exceeds 64 bits");
  }
}

TEST(ByteReaderTest, RejectsAnOverlongVarint) {
  ExpectVarintRefused({0x80, 0x00}, "overlong");        // 0 in two bytes
  ExpectVarintRefused({0xFF, 0x80, 0x00}, "overlong");  // 127 in three bytes
  std::vector<uint8_t> padded(9, 0x80);
  padded.push_back(0x00);  // 0 in ten bytes
  ExpectVarintRefused(padded, "overlong");
  EXPECT_EQ(*ReadVarint({0x00}), 0u);  // a single zero byte is the shortest form of 0
}

TEST(ByteReaderTest, RejectsAnUnterminatedVarint) {
  ExpectVarintRefused({0x80, 0x80}, "truncated");
  ExpectVarintRefused({}, "truncated");
}

TEST(ByteWriterTest, WritesTheShortestVarintOfEveryBitLength) {
  for (int bits = 0; bits <= 64; ++bits) {
    const uint64_t v = bits == 0 ? 0 : ~uint64_t{0} >> (64 - bits);
    ByteWriter w;
    w.PutVarint(v);
    EXPECT_EQ(w.size(), static_cast<size_t>(std::max(1, (bits + 6) / 7))) << bits;
    EXPECT_EQ(*ReadVarint(w.bytes()), v) << bits;  // the reader accepts what the writer writes
  }
}

TEST(ByteReaderTest, EveryTruncationOfAStreamFails) {
  ByteWriter w;
  w.PutU32(7);
  w.PutVarint(300);
  w.PutString("abc");
  w.PutF64(2.5);
  const std::vector<uint8_t> bytes = w.Take();
  for (size_t keep = 0; keep < bytes.size(); ++keep) {
    ByteReader r(std::span<const uint8_t>(bytes).first(keep));
    const bool ok = r.GetU32().ok() && r.GetVarint().ok() && r.GetString().ok() && r.GetF64().ok();
    EXPECT_FALSE(ok) << "kept " << keep;
  }
}

TEST(Crc32Test, KnownVectors) {
  const std::string check = "123456789";
  EXPECT_EQ(Crc32({reinterpret_cast<const uint8_t*>(check.data()), check.size()}), 0xCBF43926u);
  EXPECT_EQ(Crc32({}), 0u);
  const std::vector<uint8_t> zeros(32, 0);
  EXPECT_EQ(Crc32(zeros), 0x190A55ADu);
}

TEST(Crc32Test, IncrementalMatchesOneShotAtEverySplit) {
  std::mt19937 rng(3);
  std::vector<uint8_t> data(77);
  for (uint8_t& b : data) b = static_cast<uint8_t>(rng());
  const uint32_t whole = Crc32(data);
  for (size_t split = 0; split <= data.size(); ++split) {
    const std::span<const uint8_t> all(data);
    EXPECT_EQ(Crc32Update(Crc32(all.first(split)), all.subspan(split)), whole);
  }
}

TEST(Crc32Test, SliceBy8MatchesBitwiseReference) {
  std::mt19937 rng(8);
  for (size_t n : {1, 7, 8, 9, 63, 1000}) {
    std::vector<uint8_t> data(n);
    for (uint8_t& b : data) b = static_cast<uint8_t>(rng());
    uint32_t c = 0xFFFFFFFFu;
    for (uint8_t b : data) {
      c ^= b;
      for (int i = 0; i < 8; ++i) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    EXPECT_EQ(Crc32(data), ~c) << n << " bytes";
  }
}

}  // namespace
}  // namespace famc
