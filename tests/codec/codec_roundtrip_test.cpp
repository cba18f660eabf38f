// End-to-end tests of the encoder and decoder (closed loop, staging, determinism, limits).
#include <gtest/gtest.h>

#include <cstring>

#include "famc/decoder.h"
#include "famc/encoder.h"
#include "famc/io.h"
#include "famc/metrics.h"
#include "famc/vertex_order.h"
#include "synthetic.h"
#include "test_data.h"

namespace famc {
namespace {

EncoderOptions FastOptions() {
  EncoderOptions o;
  o.target_clusters = 6;
  return o;
}

// Both triangle orders: the decoder's positions are the reconstruction's bit for bit, and its
// triangle list is the input's (kept) or the same triangles in Draco's order (the default).
TEST(CodecRoundTrip, DecoderOutputEqualsEncoderReconstructionBitForBit) {
  const Animation a = testing::WavySheet();
  for (const auto& imp : {Improvements::None(), Improvements::All()}) {
    for (const TriangleOrder order : {TriangleOrder::kCodec, TriangleOrder::kKeep}) {
      EncoderOptions o = FastOptions();
      o.improvements = imp;
      o.triangle_order = order;
      auto enc = EncodeAnimation(a, o);
      ASSERT_TRUE(enc.ok()) << enc.status().ToString();
      auto dec = Decode(enc->bytes);
      ASSERT_TRUE(dec.ok()) << dec.status().ToString();
      ASSERT_EQ(dec->animation.positions.size(), enc->reconstruction.positions.size());
      EXPECT_EQ(0,
                std::memcmp(dec->animation.positions.data(), enc->reconstruction.positions.data(),
                            enc->reconstruction.positions.size() * sizeof(float)));
      EXPECT_EQ(enc->reconstruction.triangles, a.triangles);
      if (order == TriangleOrder::kKeep)
        EXPECT_EQ(dec->animation.triangles, a.triangles);
      else
        EXPECT_TRUE(SameTriangleSet(dec->animation.triangles, a.triangles));
    }
  }
}

TEST(CodecRoundTrip, HighBitCountsReproduceTheInputClosely) {
  const Animation a = testing::WavySheet();
  EncoderOptions o = FastOptions();
  o.qt = 16;
  o.qw = 16;
  o.qr = 16;
  o.key_position_bits = 20;
  auto enc = EncodeAnimation(a, o);
  ASSERT_TRUE(enc.ok()) << enc.status().ToString();
  auto dec = Decode(enc->bytes);
  ASSERT_TRUE(dec.ok()) << dec.status().ToString();
  auto m = MeasureError(a, dec->animation);
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  EXPECT_LT(m->kg, 0.01);
  EXPECT_EQ(dec->animation.vertex_count, a.vertex_count);
  EXPECT_EQ(dec->animation.frame_count, a.frame_count);
}

TEST(CodecRoundTrip, CoarserResidualsGiveFewerBytesAndMoreError) {
  const Animation a = testing::WavySheet();
  Encoder encoder(std::make_shared<const Animation>(a));
  EncoderOptions o = FastOptions();
  o.qr = 12;
  auto fine = encoder.Encode(o);
  o.qr = 6;
  auto coarse = encoder.Encode(o);
  ASSERT_TRUE(fine.ok() && coarse.ok());
  EXPECT_LT(coarse->bytes.size(), fine->bytes.size());
  auto mf = MeasureError(a, fine->reconstruction);
  auto mc = MeasureError(a, coarse->reconstruction);
  ASSERT_TRUE(mf.ok() && mc.ok());
  EXPECT_GT(mc->kg, mf->kg);
}

TEST(StagedEncoder, ChangingOnlyQrRerunsOnlyTheResidualStage) {
  const Animation a = testing::WavySheet();
  Encoder encoder(std::make_shared<const Animation>(a));
  EncoderOptions o = FastOptions();
  ASSERT_TRUE(encoder.Encode(o).ok());
  EXPECT_TRUE(encoder.last_runs().segmentation);
  o.qr = 10;
  auto cached = encoder.Encode(o);
  ASSERT_TRUE(cached.ok());
  const StageRuns runs = encoder.last_runs();
  EXPECT_FALSE(runs.key_frame);
  EXPECT_FALSE(runs.segmentation);
  EXPECT_FALSE(runs.transforms);
  EXPECT_FALSE(runs.weights);
  EXPECT_TRUE(runs.residuals);
  auto fresh = EncodeAnimation(a, o);
  ASSERT_TRUE(fresh.ok());
  EXPECT_EQ(cached->bytes, fresh->bytes);
}

TEST(StagedEncoder, ChangingQwRerunsWeightsAndResidualsButNotSegmentation) {
  const Animation a = testing::WavySheet();
  Encoder encoder(std::make_shared<const Animation>(a));
  EncoderOptions o = FastOptions();
  ASSERT_TRUE(encoder.Encode(o).ok());
  o.qw = 5;
  auto cached = encoder.Encode(o);
  ASSERT_TRUE(cached.ok());
  EXPECT_FALSE(encoder.last_runs().segmentation);
  EXPECT_FALSE(encoder.last_runs().transforms);
  EXPECT_TRUE(encoder.last_runs().weights);
  EXPECT_TRUE(encoder.last_runs().residuals);
  auto fresh = EncodeAnimation(a, o);
  ASSERT_TRUE(fresh.ok());
  EXPECT_EQ(cached->bytes, fresh->bytes);
}

TEST(CodecDeterminism, SameBytesForEveryThreadCount) {
  const Animation a = testing::WavySheet(16, 24);
  std::vector<uint8_t> reference;
  for (int threads : {1, 2, 4}) {
    EncoderOptions o = FastOptions();
    o.threads = threads;
    auto enc = EncodeAnimation(a, o);
    ASSERT_TRUE(enc.ok()) << enc.status().ToString();
    if (reference.empty()) reference = enc->bytes;
    EXPECT_EQ(enc->bytes, reference) << "threads = " << threads;
  }
}

TEST(CodecSegments, SegmentedStreamsDecodeToTheEncodersReconstruction) {
  const Animation a = testing::WavySheet(10, 30);
  EncoderOptions o = FastOptions();
  o.segment_frames = 8;
  auto enc = EncodeAnimation(a, o);
  ASSERT_TRUE(enc.ok()) << enc.status().ToString();
  auto info = ProbeStream(enc->bytes);
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info->segment_count, 4);  // 29 coded frames in segments of 8
  auto dec = Decode(enc->bytes);
  ASSERT_TRUE(dec.ok()) << dec.status().ToString();
  EXPECT_EQ(dec->animation.positions, enc->reconstruction.positions);
}

TEST(CodecSegments, WithoutResidualsTheStreamHasNoResidualChunk) {
  const Animation a = testing::WavySheet();
  EncoderOptions o = FastOptions();
  o.qr = 0;
  auto enc = EncodeAnimation(a, o);
  ASSERT_TRUE(enc.ok());
  EXPECT_EQ(enc->stats.chunk_bytes.residuals, 0u);
  auto dec = Decode(enc->bytes);
  ASSERT_TRUE(dec.ok());
  EXPECT_EQ(dec->animation.positions, enc->reconstruction.positions);
}

TEST(CodecStats, ChunkBytesAddUpToTheFileSize) {
  const Animation a = testing::WavySheet();
  auto enc = EncodeAnimation(a, FastOptions());
  ASSERT_TRUE(enc.ok());
  const ChunkBytes& b = enc->stats.chunk_bytes;
  EXPECT_EQ(b.total(), enc->bytes.size());
  EXPECT_GT(b.key_frame, 0u);
  EXPECT_GT(b.transforms, 0u);
  EXPECT_NEAR(enc->stats.bpfv, 8.0 * enc->bytes.size() / (a.vertex_count * a.frame_count), 1e-12);
  EXPECT_LT(enc->stats.bpfv_no_key, enc->stats.bpfv);
}

TEST(CodecDecoder, ReturnsPartitionAndWeightsOfEveryVertex) {
  const Animation a = testing::WavySheet();
  auto enc = EncodeAnimation(a, FastOptions());
  ASSERT_TRUE(enc.ok());
  auto dec = Decode(enc->bytes);
  ASSERT_TRUE(dec.ok());
  ASSERT_EQ(dec->partition.size(), static_cast<size_t>(a.vertex_count));
  ASSERT_EQ(dec->weights.offset.size(), static_cast<size_t>(a.vertex_count) + 1);
  for (int32_t v = 0; v < a.vertex_count; ++v) {
    ASSERT_LT(dec->weights.offset[v], dec->weights.offset[v + 1]);
    EXPECT_EQ(dec->weights.cluster[dec->weights.offset[v]], dec->partition[v]);
  }
  EXPECT_EQ(dec->info.cluster_count, 6);
}

TEST(CodecBadInput, RejectsWrongMagic) {
  auto enc = EncodeAnimation(testing::WavySheet(), FastOptions());
  ASSERT_TRUE(enc.ok());
  std::vector<uint8_t> bytes = enc->bytes;
  bytes[0] = 'X';
  auto dec = Decode(bytes);
  ASSERT_FALSE(dec.ok());
  EXPECT_EQ(dec.status().code(), StatusCode::kCorruptData);
}

TEST(CodecBadInput, RejectsEveryTruncation) {
  auto enc = EncodeAnimation(testing::WavySheet(6, 6, false), FastOptions());
  ASSERT_TRUE(enc.ok());
  for (size_t n = 0; n < enc->bytes.size(); ++n) {
    auto dec = Decode(std::span<const uint8_t>(enc->bytes.data(), n));
    EXPECT_FALSE(dec.ok()) << "truncated at " << n;
  }
}

TEST(CodecBadInput, RejectsHeaderClaimingHugeCounts) {
  auto enc = EncodeAnimation(testing::WavySheet(), FastOptions());
  ASSERT_TRUE(enc.ok());
  Limits tight;
  tight.max_vertices = 10;
  auto dec = Decode(enc->bytes, {tight, {}});
  ASSERT_FALSE(dec.ok());
  EXPECT_EQ(dec.status().code(), StatusCode::kResourceExhausted);
}

TEST(CodecBadInput, RejectsInvalidOptions) {
  EncoderOptions o;
  o.qt = 0;
  auto enc = EncodeAnimation(testing::WavySheet(), o);
  ASSERT_FALSE(enc.ok());
  EXPECT_EQ(enc.status().code(), StatusCode::kInvalidArgument);
}

TEST(CodecBadInput, RejectsNonFiniteInput) {
  Animation a = testing::WavySheet();
  a.positions[100] = std::nanf("");
  auto enc = EncodeAnimation(a, FastOptions());
  ASSERT_FALSE(enc.ok());
  EXPECT_NE(enc.status().message().find("non-finite"), std::string::npos);
}

TEST(CodecCancellation, CancelledTokenStopsTheEncode) {
  auto token = std::make_shared<CancellationToken>();
  token->Cancel();
  ProgressContext p;
  p.cancel = token;
  auto enc = EncodeAnimation(testing::WavySheet(), FastOptions(), p);
  ASSERT_FALSE(enc.ok());
  EXPECT_EQ(enc.status().code(), StatusCode::kCancelled);
}

}  // namespace
}  // namespace famc
