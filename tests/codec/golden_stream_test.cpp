// Golden .famc files of every released format version (tests/fixtures/golden/vN): each must keep
// decoding to exactly the committed frames. Committed files are never rewritten: a deliberate
// format change gets a new version folder and new cases, generated with FAMC_UPDATE_GOLDEN=1 and
// --gtest_filter naming only them (the variable rewrites every case the filter lets run). A format
// addition that old streams still decode (e.g. a new key-frame variant) adds cases and generates
// only those, with FAMC_UPDATE_GOLDEN=1 and --gtest_filter naming them; the older files stay as
// they are. sheet_improved, sheet_original and sample6_improved have the edgebreaker key frame with
// the symbol-coded order (variant 1); sheet_context_order the context-coded order (variant 2);
// sheet_codec_order the codec's order (variant 3); sheet_vertex_order the version-2 vertex order
// with the codec's triangle order (variant 4); sheet_leftovers the same with a stray vertex and
// a collapsed triangle (variant 5).
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <span>
#include <vector>

#include "famc/decoder.h"
#include "famc/encoder.h"
#include "famc/file_util.h"
#include "famc/io.h"
#include "famc/vertex_order.h"
#include "synthetic.h"
#include "test_data.h"

namespace famc {
namespace {

namespace fs = std::filesystem;

struct GoldenCase {
  const char* name;
  int version;
  bool improved;
  bool from_sample;
  std::function<void(EncoderOptions&)> tools = [](EncoderOptions&) {};
  bool with_leftovers = false;  // a stray vertex and a collapsed triangle (variant 5)
};

Animation GoldenInput(const GoldenCase& g) {
  if (g.with_leftovers) {
    Animation a = testing::WavySheet(8, 12, true);
    std::vector<float> positions;
    for (int32_t f = 0; f < a.frame_count; ++f) {
      const std::span<const float> frame = a.frame(f);
      positions.insert(positions.end(), frame.begin(), frame.end());
      positions.insert(positions.end(), {0.25f, -1.5f, 0.75f + 0.01f * f});
    }
    a.positions = std::move(positions);
    a.triangles.push_back({2, 2, 7});
    ++a.vertex_count;
    return a;
  }
  if (!g.from_sample) return testing::WavySheet(8, 12, true);
  auto sample = ReadAnimation(testing::SampleInput());
  EXPECT_TRUE(sample.ok()) << sample.status().ToString();
  return SubAnimation(*sample, 0, 6);
}

EncoderOptions GoldenOptions(const GoldenCase& g) {
  EncoderOptions o = g.improved ? EncoderOptions{} : EncoderOptions::Original();
  o.target_clusters = 5;
  o.qt = 10;
  o.qw = 6;
  o.qr = 7;
  o.key_position_bits = 12;
  g.tools(o);
  return o;
}

class GoldenStream : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenStream, DecodesToTheCommittedFrames) {
  const GoldenCase& g = GetParam();
  const fs::path dir = testing::FixturesDir() / "golden" / ("v" + std::to_string(g.version));
  const fs::path stream = dir / (std::string(g.name) + ".famc");
  const fs::path frames = dir / (std::string(g.name) + ".pc2");
  if (std::getenv("FAMC_UPDATE_GOLDEN")) {  // with --gtest_filter naming the new cases only
    fs::create_directories(dir);
    auto enc = EncodeAnimation(GoldenInput(g), GoldenOptions(g));
    ASSERT_TRUE(enc.ok()) << enc.status().ToString();
    ASSERT_TRUE(WriteFileAtomically(stream, enc->bytes).ok());
    // In codec order the decoder returns the reconstruction's vertices renumbered.
    const Animation decoded_order =
        enc->input_of_coded.empty()
            ? enc->reconstruction
            : ToCodecOrder(enc->reconstruction, enc->input_of_coded, enc->reconstruction.triangles);
    ASSERT_TRUE(WritePc2(decoded_order, frames).ok());
  }
  auto bytes = ReadFileBytes(stream);
  ASSERT_TRUE(bytes.ok()) << bytes.status().ToString();
  auto info = ProbeStream(*bytes);
  ASSERT_TRUE(info.ok()) << info.status().ToString();
  EXPECT_EQ(info->version, g.version);
  auto dec = Decode(*bytes);
  ASSERT_TRUE(dec.ok()) << dec.status().ToString();
  // The reference frames are a PC2 cache; compare the raw floats bit for bit.
  auto ref = ReadFileBytes(frames);
  ASSERT_TRUE(ref.ok()) << ref.status().ToString();
  constexpr size_t kPc2Header = 32;
  const auto& pos = dec->animation.positions;
  ASSERT_EQ(ref->size(), kPc2Header + pos.size() * sizeof(float));
  EXPECT_EQ(0, std::memcmp(ref->data() + kPc2Header, pos.data(), pos.size() * sizeof(float)));
  // The block-wise decoder (DecodeToSink, one thread) gives the same floats.
  std::vector<float> streamed;
  DecoderOptions one_thread;
  one_thread.threads = 1;
  auto sunk = DecodeToSink(*bytes, one_thread, [&](int32_t, std::span<const float> block) {
    streamed.insert(streamed.end(), block.begin(), block.end());
    return Status::Ok();
  });
  ASSERT_TRUE(sunk.ok()) << sunk.status().ToString();
  ASSERT_EQ(streamed.size(), pos.size());
  EXPECT_EQ(0, std::memcmp(streamed.data(), pos.data(), pos.size() * sizeof(float)));
}

// Each case's options still make the encoder write that case's version: version 1 whenever the
// options need nothing of version 2 (it decodes several times faster).
TEST_P(GoldenStream, TheEncoderWritesTheCaseInItsVersion) {
  const GoldenCase& g = GetParam();
  auto enc = EncodeAnimation(GoldenInput(g), GoldenOptions(g));
  ASSERT_TRUE(enc.ok()) << enc.status().ToString();
  auto info = ProbeStream(enc->bytes);
  ASSERT_TRUE(info.ok()) << info.status().ToString();
  EXPECT_EQ(info->version, g.version);
  auto dec = Decode(enc->bytes);
  ASSERT_TRUE(dec.ok()) << dec.status().ToString();
  const Animation decoded_order =
      enc->input_of_coded.empty()
          ? enc->reconstruction
          : ToCodecOrder(enc->reconstruction, enc->input_of_coded, enc->reconstruction.triangles);
  EXPECT_EQ(dec->animation.positions, decoded_order.positions);
}

void AllTools(EncoderOptions& o) {
  o.residual_mode = ResidualMode::kAuto;
  o.transform_ld = true;
  o.barycentre_removal = true;
  o.dct_block = 4;
}
void LdOnly(EncoderOptions& o) {
  o.residual_mode = ResidualMode::kLd;
  o.ld_weights = LdWeights::kUniform;
  o.barycentre_removal = true;
}
void LiftLd(EncoderOptions& o) { o.residual_mode = ResidualMode::kLiftLd; }
void CodecOrder(EncoderOptions& o) { o.vertex_order = VertexOrder::kCodec; }
void QuarterBits(EncoderOptions& o) {
  o.qr = 12;  // residuals that the step changes (at qr 7 the sheet has none)
  o.qr_quarters = 2;
}

INSTANTIATE_TEST_SUITE_P(
    V1, GoldenStream,
    ::testing::Values(GoldenCase{"sheet_improved", 1, true, false},
                      GoldenCase{"sheet_original", 1, false, false},
                      GoldenCase{"sample6_improved", 1, true, true},
                      GoldenCase{"sheet_context_order", 1, true, false},
                      GoldenCase{"sheet_codec_order", 1, true, false, CodecOrder},
                      GoldenCase{"sheet_vertex_order", 1, true, false},
                      GoldenCase{"sheet_leftovers", 1, true, false, [](EncoderOptions&) {}, true}),
    [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    V2, GoldenStream,
    ::testing::Values(GoldenCase{"sheet_improved_all_tools", 2, true, false, AllTools},
                      GoldenCase{"sheet_original_ld", 2, false, false, LdOnly},
                      GoldenCase{"sample6_lift_ld", 2, true, true, LiftLd},
                      GoldenCase{"sheet_qr_quarters", 2, true, false, QuarterBits}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace famc
