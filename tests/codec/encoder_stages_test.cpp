// The staged encoder (pipeline/encoder_stages.h): stage keys, per-stage wall times, and a cache
// that never keeps a partial stage (a cancelled encode followed by another gives fresh bytes).
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <string_view>

#include "famc/decoder.h"
#include "famc/encoder.h"
#include "pipeline/encoder_stages.h"
#include "synthetic.h"

namespace famc {
namespace {

EncoderOptions FastOptions() {
  EncoderOptions o;
  o.target_clusters = 6;
  o.segment_frames = 5;  // 19 coded frames: 4 segments, so a stage can stop between two
  return o;
}

TEST(EncoderStageKeys, SegmentFramesZeroMeansOneSegmentOfEveryCodedFrame) {
  EncoderOptions o;
  o.segment_frames = 0;
  EXPECT_EQ(MakeTransformsKey(o, 20).segment_frames, 19);
  EXPECT_EQ(MakeTransformsKey(o, 1).segment_frames, 1);
}

TEST(EncoderStageKeys, SegmentFramesAboveTheCodedFramesAreClamped) {
  EncoderOptions o;
  o.segment_frames = 100;
  EXPECT_EQ(MakeTransformsKey(o, 20).segment_frames, 19);
  o.segment_frames = 7;
  EXPECT_EQ(MakeTransformsKey(o, 20).segment_frames, 7);
}

TEST(EncoderStageKeys, ThreadsAreInNoKey) {
  EncoderOptions a, b;
  a.threads = 1;
  b.threads = 4;
  EXPECT_EQ(MakeEncoderKeys(a, 20), MakeEncoderKeys(b, 20));
}

TEST(EncoderStageKeys, EachImprovementLandsInTheStageThatUsesIt) {
  const EncoderOptions base;
  EncoderOptions o = base;
  o.improvements.virtual_edges = !o.improvements.virtual_edges;
  EXPECT_NE(MakeSegmentationKey(o), MakeSegmentationKey(base));
  EXPECT_EQ(MakeTransformsKey(o, 20), MakeTransformsKey(base, 20));
  o = base;
  o.improvements.cross_product = !o.improvements.cross_product;
  EXPECT_NE(MakeTransformsKey(o, 20), MakeTransformsKey(base, 20));
  EXPECT_EQ(MakeWeightsKey(o), MakeWeightsKey(base));
  o = base;
  o.improvements.one_minus_w0 = !o.improvements.one_minus_w0;
  EXPECT_NE(MakeWeightsKey(o), MakeWeightsKey(base));
  EXPECT_EQ(MakeResidualsKey(o), MakeResidualsKey(base));
}

TEST(EncoderStageKeys, StreamsWithoutAFormat2ToolAreFormat1) {
  EncoderOptions o;
  EXPECT_EQ(StreamFormatFor(o), 1) << "the defaults (DCT residuals) need nothing of format 2";
  o.residual_mode = ResidualMode::kTemporal;
  EXPECT_EQ(StreamFormatFor(o), 1);
  for (ResidualMode mode : {ResidualMode::kLift, ResidualMode::kLd, ResidualMode::kDctLd,
                            ResidualMode::kLiftLd, ResidualMode::kAuto}) {
    o.residual_mode = mode;
    EXPECT_EQ(StreamFormatFor(o), 2) << ResidualModeName(mode);
  }
  o = EncoderOptions{};
  o.transform_ld = true;
  EXPECT_EQ(StreamFormatFor(o), 2);
  o = EncoderOptions{};
  o.barycentre_removal = true;
  EXPECT_EQ(StreamFormatFor(o), 2);
}

TEST(EncoderStageKeys, Format2FieldsDoNotChangeAFormat1ResidualKey) {
  const EncoderOptions base;
  EncoderOptions o = base;
  o.ld_layers = 3;
  o.ld_weights = LdWeights::kUniform;
  o.neighbour_contexts = !base.neighbour_contexts;
  EXPECT_EQ(MakeResidualsKey(o), MakeResidualsKey(base));
  o.residual_mode = ResidualMode::kLd;
  EncoderOptions ld = base;
  ld.residual_mode = ResidualMode::kLd;
  EXPECT_NE(MakeResidualsKey(o), MakeResidualsKey(ld));
}

TEST(EncoderStages, DefaultOptionsWriteAFormat1StreamThatDecodesToTheReconstruction) {
  auto enc = EncodeAnimation(testing::WavySheet(), FastOptions());
  ASSERT_TRUE(enc.ok()) << enc.status().ToString();
  auto dec = Decode(enc->bytes);
  ASSERT_TRUE(dec.ok()) << dec.status().ToString();
  EXPECT_EQ(dec->info.version, 1);
  EXPECT_EQ(dec->animation.positions, enc->reconstruction.positions);
}

// kOneShot predicts a block of frames at a time and hands its reconstruction over; kInteractive
// keeps every frame's prediction. Both must give the same stream and the same floats.
TEST(EncoderCaching, OneShotGivesTheInteractiveStreamAndReconstruction) {
  const auto animation = std::make_shared<const Animation>(testing::WavySheet(10, 40));
  for (int qr : {0, 7})
    for (ResidualMode mode : {ResidualMode::kDct, ResidualMode::kTemporal, ResidualMode::kAuto}) {
      SCOPED_TRACE("qr " + std::to_string(qr) + ", " + ResidualModeName(mode));
      EncoderOptions o = FastOptions();
      o.segment_frames = 17;  // segments that are not a whole number of blocks
      o.dct_block = 8;
      o.qr = qr;
      o.residual_mode = mode;
      Encoder interactive(animation, EncoderCaching::kInteractive);
      Encoder one_shot(animation, EncoderCaching::kOneShot);
      const auto a = interactive.Encode(o);
      const auto b = one_shot.Encode(o);
      ASSERT_TRUE(a.ok() && b.ok());
      EXPECT_TRUE(a->bytes == b->bytes);
      EXPECT_EQ(a->reconstruction.positions, b->reconstruction.positions);
      // The one-shot encoder handed its residual stage over: the next encode codes it again.
      const auto again = one_shot.Encode(o);
      ASSERT_TRUE(again.ok());
      EXPECT_TRUE(again->bytes == b->bytes);
      EXPECT_EQ(again->reconstruction.positions, b->reconstruction.positions);
      EXPECT_TRUE(one_shot.last_runs().residuals);
      EXPECT_FALSE(one_shot.last_runs().weights);
    }
}

TEST(EncoderStages, TheHeaderRecordsTheOptionsTheStagesUsed) {
  EncoderOptions o = FastOptions();
  o.qt = 9;
  o.qw = 6;
  o.qr = 5;
  o.key_position_bits = 12;
  o.residual_mode = ResidualMode::kTemporal;
  o.basis = ControlPointBasis::kOriginAxes;
  o.cross_product_scale = CrossProductScale::kRadius;
  o.improvements.neighbour_inclusion = false;
  o.improvements.one_minus_w0 = false;
  auto enc = EncodeAnimation(testing::WavySheet(), o);
  ASSERT_TRUE(enc.ok()) << enc.status().ToString();
  auto info = ProbeStream(enc->bytes);
  ASSERT_TRUE(info.ok()) << info.status().ToString();
  EXPECT_EQ(info->qt, 9);
  EXPECT_EQ(info->qw, 6);
  EXPECT_EQ(info->qr, 5);
  EXPECT_EQ(info->key_position_bits, 12);
  EXPECT_EQ(info->segment_frames, 5);
  EXPECT_EQ(info->residual_mode, ResidualMode::kTemporal);
  EXPECT_EQ(info->basis, ControlPointBasis::kOriginAxes);
  EXPECT_EQ(info->cross_product_scale, CrossProductScale::kRadius);
  EXPECT_EQ(info->improvements, o.improvements);
}

TEST(EncoderStageSeconds, AFreshEncodeTimesEveryStage) {
  auto enc = EncodeAnimation(testing::WavySheet(), FastOptions());
  ASSERT_TRUE(enc.ok()) << enc.status().ToString();
  const StageSeconds& s = enc->stats.stage_seconds;
  for (double t : {s.key_frame, s.segmentation, s.transforms, s.weights, s.residuals, s.container})
    EXPECT_GT(t, 0);
  EXPECT_LE(s.key_frame + s.segmentation + s.transforms + s.weights + s.residuals + s.container,
            enc->stats.seconds);
}

TEST(EncoderStageSeconds, CachedStagesTakeZeroSeconds) {
  Encoder encoder(std::make_shared<const Animation>(testing::WavySheet()));
  EncoderOptions o = FastOptions();
  ASSERT_TRUE(encoder.Encode(o).ok());
  o.qw = 5;
  auto enc = encoder.Encode(o);
  ASSERT_TRUE(enc.ok()) << enc.status().ToString();
  const StageSeconds& s = enc->stats.stage_seconds;
  EXPECT_EQ(s.key_frame, 0);
  EXPECT_EQ(s.segmentation, 0);
  EXPECT_EQ(s.transforms, 0);
  EXPECT_GT(s.weights, 0);
  EXPECT_GT(s.residuals, 0);
  EXPECT_GT(s.container, 0);
}

// Cancels the encode when the progress reaches the stage named `stage`.
ProgressContext CancelAt(std::string_view stage) {
  auto token = std::make_shared<CancellationToken>();
  ProgressContext p;
  p.cancel = token;
  p.progress = [token, stage](double, std::string_view now) {
    if (now == stage) token->Cancel();
  };
  return p;
}

void ExpectCancelledEncodeLeavesNoPartialStage(std::string_view stage, EncoderOptions changed) {
  const Animation a = testing::WavySheet();
  Encoder encoder(std::make_shared<const Animation>(a));
  const EncoderOptions o = FastOptions();
  ASSERT_TRUE(encoder.Encode(o).ok());
  const auto cancelled = encoder.Encode(changed, CancelAt(stage));
  ASSERT_EQ(cancelled.status().code(), StatusCode::kCancelled) << cancelled.status().ToString();
  for (const EncoderOptions& options : {o, changed}) {
    const auto cached = encoder.Encode(options);
    const auto fresh = EncodeAnimation(a, options);
    ASSERT_TRUE(cached.ok() && fresh.ok());
    EXPECT_EQ(cached->bytes, fresh->bytes) << "qt " << options.qt << " qr " << options.qr;
  }
}

TEST(EncoderCache, ACancelledTransformStageIsNotReused) {
  EncoderOptions changed = FastOptions();
  changed.qt = 9;
  ExpectCancelledEncodeLeavesNoPartialStage("transforms", changed);
}

TEST(EncoderCache, ACancelledResidualStageIsNotReused) {
  EncoderOptions changed = FastOptions();
  changed.qr = 5;
  ExpectCancelledEncodeLeavesNoPartialStage("residuals", changed);
}

}  // namespace
}  // namespace famc
