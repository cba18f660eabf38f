// famc::DecodeToSink (frame by frame) and the decoder's threads against famc::Decode.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "famc/decoder.h"
#include "famc/encoder.h"
#include "synthetic.h"

namespace famc {
namespace {

std::vector<uint8_t> Encoded(const Animation& a, int32_t segment_frames, ResidualMode mode,
                             int qr = 8) {
  EncoderOptions o;
  o.target_clusters = 6;
  o.segment_frames = segment_frames;
  o.residual_mode = mode;
  o.qr = qr;
  o.dct_block = 8;
  auto enc = EncodeAnimation(a, o);
  EXPECT_TRUE(enc.ok()) << enc.status().ToString();
  return enc.ok() ? enc->bytes : std::vector<uint8_t>{};
}

bool SameFloats(std::span<const float> a, std::span<const float> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

struct Collected {
  std::vector<int32_t> firsts;
  std::vector<float> positions;
};

StatusOr<Collected> DecodeCollecting(std::span<const uint8_t> bytes, int threads = 0) {
  Collected c;
  DecoderOptions options;
  options.threads = threads;
  const size_t frame_size = 3 * static_cast<size_t>(ProbeStream(bytes)->vertex_count);
  auto result = DecodeToSink(bytes, options, [&](int32_t first, std::span<const float> frames) {
    if (frames.empty() || frames.size() % frame_size != 0)
      return InvalidArgumentError("a block that is not whole frames");
    if (static_cast<size_t>(first) * frame_size != c.positions.size())
      return InvalidArgumentError("frames out of order");
    c.firsts.push_back(first);
    c.positions.insert(c.positions.end(), frames.begin(), frames.end());
    return Status::Ok();
  });
  if (!result.ok()) return result.status();
  EXPECT_TRUE(result->animation.positions.empty());
  EXPECT_EQ(result->animation.frame_count, ProbeStream(bytes)->frame_count);
  return c;
}

TEST(DecodeToSink, DeliversTheFramesOfDecodeInOrderKeyFrameFirst) {
  const Animation a = testing::WavySheet(12, 30);
  for (int32_t segment : {0, 7})
    for (ResidualMode mode : {ResidualMode::kDct, ResidualMode::kTemporal})
      for (int qr : {0, 8}) {
        const auto bytes = Encoded(a, segment, mode, qr);
        auto full = Decode(bytes);
        ASSERT_TRUE(full.ok()) << full.status().ToString();
        auto streamed = DecodeCollecting(bytes);
        ASSERT_TRUE(streamed.ok()) << streamed.status().ToString();
        ASSERT_GE(streamed->firsts.size(), 2u);
        EXPECT_EQ(streamed->firsts[0], 0);
        EXPECT_EQ(streamed->firsts[1], 1) << "frame 0 comes alone";
        EXPECT_TRUE(SameFloats(streamed->positions, full->animation.positions))
            << "segment " << segment << ", qr " << qr;
      }
}

// Format 2: every residual mode, with trajectory coding and barycentre removal, decodes block by
// block: DecodeToSink hands over at most one block of frames at a time, and its frames, Decode's
// (with any thread count) and the encoder's reconstruction are the same floats.
TEST(DecodeToSink, EveryResidualModeStreamsTheEncodersFramesBlockByBlock) {
  const Animation a = testing::WavySheet(12, 30);
  constexpr int32_t kBlock = 4;
  for (int m = 0; m <= static_cast<int>(ResidualMode::kAuto); ++m)
    for (int32_t segment : {0, 11}) {
      const auto mode = static_cast<ResidualMode>(m);
      SCOPED_TRACE(std::string(ResidualModeName(mode)) + ", segment " + std::to_string(segment));
      EncoderOptions o;
      o.target_clusters = 6;
      o.segment_frames = segment;
      o.residual_mode = mode;
      o.dct_block = kBlock;
      o.transform_ld = m % 2 == 0;
      // (temporal without a format-2 tool would be a format-1 stream)
      o.barycentre_removal = m % 3 == 0 || mode == ResidualMode::kTemporal;
      auto enc = EncodeAnimation(a, o);
      ASSERT_TRUE(enc.ok()) << enc.status().ToString();
      auto streamed = DecodeCollecting(enc->bytes);
      ASSERT_TRUE(streamed.ok()) << streamed.status().ToString();
      EXPECT_TRUE(SameFloats(streamed->positions, enc->reconstruction.positions));
      for (size_t i = 1; i < streamed->firsts.size(); ++i) {
        const int32_t next = i + 1 < streamed->firsts.size() ? streamed->firsts[i + 1] : 30;
        EXPECT_LE(next - streamed->firsts[i], kBlock);
      }
      for (int threads : {1, 3}) {
        DecoderOptions d;
        d.threads = threads;
        auto full = Decode(enc->bytes, d);
        ASSERT_TRUE(full.ok()) << full.status().ToString();
        EXPECT_TRUE(SameFloats(full->animation.positions, enc->reconstruction.positions))
            << "threads " << threads;
        EXPECT_EQ(full->residual_blocks, enc->stats.residual_blocks) << "threads " << threads;
        EXPECT_EQ(full->transform_blocks, enc->stats.transform_blocks) << "threads " << threads;
      }
    }
}

TEST(DecodeToSink, HandsOverAtMostOneBlockAtATime) {
  const Animation a = testing::WavySheet(10, 40);
  const auto bytes = Encoded(a, 0, ResidualMode::kDct);  // DCT blocks of 8 frames
  auto streamed = DecodeCollecting(bytes);
  ASSERT_TRUE(streamed.ok()) << streamed.status().ToString();
  for (size_t i = 1; i < streamed->firsts.size(); ++i) {
    const int32_t next = i + 1 < streamed->firsts.size() ? streamed->firsts[i + 1] : 40;
    EXPECT_LE(next - streamed->firsts[i], 8);
  }
}

TEST(DecodeToSink, SinkErrorStopsDecodingAndIsReturned) {
  const Animation a = testing::WavySheet(10, 30);
  const auto bytes = Encoded(a, 0, ResidualMode::kDct);
  int calls = 0;
  auto result = DecodeToSink(bytes, {}, [&](int32_t, std::span<const float>) {
    return ++calls == 2 ? IoError("disk full") : Status::Ok();
  });
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kIoError);
  EXPECT_NE(result.status().ToString().find("disk full"), std::string::npos);
  EXPECT_EQ(calls, 2);
}

TEST(DecodeToSink, RejectsAnEmptySinkAndCorruptStreams) {
  const Animation a = testing::WavySheet(10, 20);
  auto bytes = Encoded(a, 0, ResidualMode::kDct);
  EXPECT_EQ(DecodeToSink(bytes, {}, {}).status().code(), StatusCode::kInvalidArgument);
  bytes.resize(bytes.size() - 10);
  auto truncated =
      DecodeToSink(bytes, {}, [](int32_t, std::span<const float>) { return Status::Ok(); });
  EXPECT_FALSE(truncated.ok());
}

TEST(DecoderThreads, EveryThreadCountDecodesTheSameFrames) {
  const Animation a = testing::WavySheet(14, 41);
  for (int32_t segment : {0, 10}) {
    const auto bytes = Encoded(a, segment, ResidualMode::kDct);
    DecoderOptions one;
    one.threads = 1;
    auto reference = Decode(bytes, one);
    ASSERT_TRUE(reference.ok()) << reference.status().ToString();
    for (int threads : {2, 3, 8}) {
      DecoderOptions o;
      o.threads = threads;
      auto dec = Decode(bytes, o);
      ASSERT_TRUE(dec.ok()) << dec.status().ToString();
      EXPECT_TRUE(SameFloats(dec->animation.positions, reference->animation.positions))
          << "segment " << segment << ", threads " << threads;
    }
  }
}

TEST(DecoderThreads, ACorruptLaterSegmentFailsWhateverTheThreadCount) {
  const Animation a = testing::WavySheet(12, 41);
  auto bytes = Encoded(a, 10, ResidualMode::kDct);
  // Flip a byte near the end (the last segment's residual payload): the CRC names the chunk.
  bytes[bytes.size() - 5] ^= 0x5a;
  for (int threads : {1, 2, 4}) {
    DecoderOptions o;
    o.threads = threads;
    auto dec = Decode(bytes, o);
    ASSERT_FALSE(dec.ok()) << "threads " << threads;
    EXPECT_EQ(dec.status().code(), StatusCode::kCorruptData);
  }
}

}  // namespace
}  // namespace famc
