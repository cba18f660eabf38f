// End to end through the encoder and decoder, the residual tools of format version 2: every
// residual mode, control-point trajectories (transform_ld) and barycentre removal round-trip bit
// for bit, their use is signalled and reported, and the staged encoder reruns only what changed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "famc/decoder.h"
#include "famc/encoder.h"
#include "famc/io.h"
#include "famc/metrics.h"
#include "synthetic.h"
#include "test_data.h"
#include "transforms/barycentres.h"

namespace famc {
namespace {

constexpr ResidualMode kModes[] = {
    ResidualMode::kDct,   ResidualMode::kTemporal, ResidualMode::kLift, ResidualMode::kLd,
    ResidualMode::kDctLd, ResidualMode::kLiftLd,   ResidualMode::kAuto};

EncoderOptions Options(ResidualMode mode, bool improved) {
  EncoderOptions o = improved ? EncoderOptions{} : EncoderOptions::Original();
  o.target_clusters = 6;
  o.residual_mode = mode;
  o.dct_block = 8;
  return o;
}

int Sum(const ResidualBlockCounts& c) { return std::accumulate(c.begin(), c.end(), 0); }

void ExpectBitExact(const EncodeResult& enc, const DecodedAnimation& dec) {
  ASSERT_EQ(dec.animation.positions.size(), enc.reconstruction.positions.size());
  EXPECT_EQ(0, std::memcmp(dec.animation.positions.data(), enc.reconstruction.positions.data(),
                           enc.reconstruction.positions.size() * sizeof(float)));
}

TEST(ResidualPipeline, EveryResidualModeRoundTripsBitForBitInBothModes) {
  const Animation a = testing::WavySheet(10, 20, true);
  for (bool improved : {false, true})
    for (ResidualMode mode : kModes) {
      auto enc = EncodeAnimation(a, Options(mode, improved));
      ASSERT_TRUE(enc.ok()) << enc.status().ToString();
      auto dec = Decode(enc->bytes);
      ASSERT_TRUE(dec.ok()) << ResidualModeName(mode) << ": " << dec.status().ToString();
      ExpectBitExact(*enc, *dec);
      const bool format1 = mode == ResidualMode::kDct || mode == ResidualMode::kTemporal;
      EXPECT_EQ(dec->info.version, format1 ? 1 : 2) << ResidualModeName(mode);
      EXPECT_EQ(dec->info.residual_mode, mode);
      EXPECT_EQ(dec->residual_blocks, enc->stats.residual_blocks) << ResidualModeName(mode);
      EXPECT_EQ(Sum(dec->residual_blocks), 3) << "19 coded frames in blocks of 8";
      if (mode != ResidualMode::kAuto)
        EXPECT_EQ(dec->residual_blocks[static_cast<int>(mode)], 3) << ResidualModeName(mode);
      auto kg = KarniGotsmanError(a, dec->animation);
      ASSERT_TRUE(kg.ok());
      EXPECT_LT(*kg, 2.0) << ResidualModeName(mode);
    }
}

TEST(ResidualPipeline, QuarterBitsGiveRatesAndErrorsBetweenTwoWholeQr) {
  const Animation a = testing::WavySheet(10, 20, true);
  std::vector<uint64_t> bytes;
  std::vector<double> kgs;
  for (auto [qr, quarters] : {std::pair{12, 0}, {12, 2}, {13, 0}}) {
    EncoderOptions o = Options(ResidualMode::kLift, true);  // one coder (format 2) for all
    o.qr = qr;
    o.qr_quarters = quarters;
    auto enc = EncodeAnimation(a, o);
    ASSERT_TRUE(enc.ok()) << enc.status().ToString();
    auto dec = Decode(enc->bytes);
    ASSERT_TRUE(dec.ok()) << dec.status().ToString();
    ExpectBitExact(*enc, *dec);
    EXPECT_EQ(dec->info.qr_quarters, quarters);
    EXPECT_EQ(dec->info.version, 2);
    auto kg = KarniGotsmanError(a, dec->animation);
    ASSERT_TRUE(kg.ok());
    bytes.push_back(enc->bytes.size());
    kgs.push_back(*kg);
  }
  EXPECT_LT(bytes[0], bytes[1]);
  EXPECT_LT(bytes[1], bytes[2]);
  EXPECT_GT(kgs[0], kgs[1]);
  EXPECT_GT(kgs[1], kgs[2]);
}

TEST(ResidualPipeline, TrajectoryCodedTransformsRoundTripWithAndWithoutCrossProduct) {
  const Animation a = testing::WavySheet(10, 20, true);
  for (bool improved : {false, true}) {
    EncoderOptions o = Options(ResidualMode::kAuto, improved);
    o.transform_ld = true;
    auto enc = EncodeAnimation(a, o);
    ASSERT_TRUE(enc.ok()) << enc.status().ToString();
    auto dec = Decode(enc->bytes);
    ASSERT_TRUE(dec.ok()) << dec.status().ToString();
    ExpectBitExact(*enc, *dec);
    EXPECT_TRUE(dec->info.transform_ld);
    EXPECT_EQ(dec->transform_blocks, enc->stats.transform_blocks);
    // 3 blocks for M1..M3 (or M1..M4), 3 more for M4 with 3.5.
    EXPECT_EQ(Sum(dec->transform_blocks), improved ? 6 : 3);
  }
}

TEST(ResidualPipeline, BarycentreRemovalRoundTripsAndHelpsTheOriginalModeFarFromTheOrigin) {
  Animation a = testing::WavySheet(10, 20, true);
  for (float& x : a.positions) x += 30.0f;  // the animation sits far from the origin
  // KG summed over a few weight steps: one step alone depends on which weights its rate-distortion
  // decision keeps (with the segmentation's clusters, qw 5 alone gains 4 %, qw 8 60 %).
  double kg[2] = {0, 0};
  for (bool removal : {false, true})
    for (int qw : {5, 6, 7, 8}) {
      EncoderOptions o = Options(ResidualMode::kDct, false);
      o.qw = qw;
      o.qr = 0;
      o.barycentre_removal = removal;
      auto enc = EncodeAnimation(a, o);
      ASSERT_TRUE(enc.ok()) << enc.status().ToString();
      auto dec = Decode(enc->bytes);
      ASSERT_TRUE(dec.ok()) << dec.status().ToString();
      ExpectBitExact(*enc, *dec);
      EXPECT_EQ(dec->info.barycentre_removal, removal);
      auto m = KarniGotsmanError(a, dec->animation);
      ASSERT_TRUE(m.ok());
      kg[removal] += *m;
    }
  // Unconstrained weights whose sum is off by a quantisation step move a vertex by that fraction
  // of its distance to the origin (~30) without removal, of its distance to the barycentre with.
  EXPECT_LT(kg[1], 0.75 * kg[0]) << kg[0] << " -> " << kg[1];
}

// Every mode on the first frames of every shared sequence (real meshes: boundaries, many
// components, non-manifold parts), with trajectory coding and barycentre removal for auto: the
// decoder rebuilds the encoder's frames bit for bit, so the KG of the decoded file is the KG the
// encode reports.
class SharedSequenceRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(SharedSequenceRoundTrip, EveryResidualModeDecodesToTheEncodersFrames) {
  FAMC_REQUIRE_SHARED_SEQUENCE(path, GetParam());
  const bool single_file = std::string(GetParam()) == "eagle";  // one VRML file in its folder
  auto full = ReadAnimation(single_file ? path / "eagle.wrl" : path);
  ASSERT_TRUE(full.ok()) << full.status().ToString();
  const Animation a = SubAnimation(*full, 0, std::min<int32_t>(9, full->frame_count));
  for (ResidualMode mode : kModes) {
    SCOPED_TRACE(ResidualModeName(mode));
    EncoderOptions o = Options(mode, true);
    o.target_clusters = 16;
    o.dct_block = 4;
    o.transform_ld = o.barycentre_removal = mode == ResidualMode::kAuto;
    auto enc = EncodeAnimation(a, o);
    ASSERT_TRUE(enc.ok()) << enc.status().ToString();
    auto dec = Decode(enc->bytes);
    ASSERT_TRUE(dec.ok()) << dec.status().ToString();
    ExpectBitExact(*enc, *dec);
    EXPECT_EQ(dec->residual_blocks, enc->stats.residual_blocks);
    auto kg_decoded = KarniGotsmanError(a, dec->animation);
    auto kg_encoded = KarniGotsmanError(a, enc->reconstruction);
    ASSERT_TRUE(kg_decoded.ok() && kg_encoded.ok());
    EXPECT_EQ(*kg_decoded, *kg_encoded);
    EXPECT_LT(*kg_decoded, 5.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Shared, SharedSequenceRoundTrip,
                         ::testing::Values("cow", "dance", "chicken-crossing", "horse-gallop",
                                           "crane", "face-poses", "eagle", "walking-cat",
                                           "openfamc-dance", "openfamc-dog", "openfamc-handstand"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(ResidualPipeline, ChangingTheResidualModeRerunsOnlyTheResidualStage) {
  Encoder encoder(std::make_shared<const Animation>(testing::WavySheet(8, 12, true)));
  EncoderOptions o = Options(ResidualMode::kDct, true);
  ASSERT_TRUE(encoder.Encode(o).ok());
  for (ResidualMode mode : {ResidualMode::kDctLd, ResidualMode::kAuto}) {
    o.residual_mode = mode;
    auto cached = encoder.Encode(o);
    ASSERT_TRUE(cached.ok());
    EXPECT_FALSE(encoder.last_runs().weights);
    EXPECT_TRUE(encoder.last_runs().residuals);
    auto fresh = EncodeAnimation(encoder.animation(), o);
    ASSERT_TRUE(fresh.ok());
    EXPECT_EQ(cached->bytes, fresh->bytes) << ResidualModeName(mode);
  }
  o.transform_ld = true;
  auto cached = encoder.Encode(o);
  ASSERT_TRUE(cached.ok());
  EXPECT_TRUE(encoder.last_runs().transforms);
  EXPECT_FALSE(encoder.last_runs().segmentation);
  o.barycentre_removal = true;
  cached = encoder.Encode(o);
  ASSERT_TRUE(cached.ok());
  EXPECT_TRUE(encoder.last_runs().transforms);
  auto fresh = EncodeAnimation(encoder.animation(), o);
  ASSERT_TRUE(fresh.ok());
  EXPECT_EQ(cached->bytes, fresh->bytes);
}

TEST(Barycentres, RoundTripWithinHalfAStepAndCostNearlyNothingOnLinearMotion) {
  const int32_t frames = 40;
  std::vector<double> g(frames * 3);
  for (int32_t f = 0; f < frames; ++f)
    for (int a = 0; a < 3; ++a) g[f * 3 + a] = 5.0 + (a + 1) * 0.01 * f;
  std::vector<double> encoded, decoded;
  const double step = 1e-3;
  const auto payload = EncodeBarycentres(g, step, encoded);
  ASSERT_TRUE(DecodeBarycentres(payload, g.data(), frames, step, decoded));
  EXPECT_EQ(encoded, decoded);
  for (size_t i = 0; i < g.size(); ++i) EXPECT_NEAR(decoded[i], g[i], 0.5 * step + 1e-12);
  // Second-order prediction is exact on linear motion once two frames are known.
  EXPECT_LT(payload.size(), 24u);
}

TEST(Barycentres, RejectsATruncatedPayload) {
  std::vector<double> g(30 * 3), encoded, decoded;
  for (size_t i = 0; i < g.size(); ++i) g[i] = std::sin(0.37 * i);
  auto payload = EncodeBarycentres(g, 1e-4, encoded);
  payload.resize(payload.size() / 3);
  EXPECT_FALSE(DecodeBarycentres(payload, g.data(), 30, 1e-4, decoded));
}

}  // namespace
}  // namespace famc
