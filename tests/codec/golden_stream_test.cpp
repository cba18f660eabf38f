// Golden .famc files of format version 1 (tests/fixtures/golden/v1): each must keep decoding to
// exactly the committed frames. Regenerate (only on a deliberate format change, with a new
// version folder) with FAMC_UPDATE_GOLDEN=1. A format addition that old streams still decode
// (e.g. a new key-frame variant) adds cases here and generates only those, with
// FAMC_UPDATE_GOLDEN=1 and --gtest_filter naming them; the older files stay as they are.
// sheet_improved, sheet_original and sample6_improved have the edgebreaker key frame with the
// symbol-coded order (variant 1); sheet_context_order the context-coded order (variant 2);
// sheet_codec_order the codec's order (variant 3).
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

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
  bool improved;
  bool from_sample;
  VertexOrder vertex_order = VertexOrder::kKeep;
};

Animation GoldenInput(const GoldenCase& g) {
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
  o.vertex_order = g.vertex_order;
  return o;
}

class GoldenStream : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenStream, DecodesToTheCommittedFrames) {
  const GoldenCase& g = GetParam();
  const fs::path dir = testing::FixturesDir() / "golden" / "v1";
  const fs::path stream = dir / (std::string(g.name) + ".famc");
  const fs::path frames = dir / (std::string(g.name) + ".pc2");
  if (std::getenv("FAMC_UPDATE_GOLDEN")) {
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
  EXPECT_EQ(info->version, 1);
  auto dec = Decode(*bytes);
  ASSERT_TRUE(dec.ok()) << dec.status().ToString();
  // The reference frames are a PC2 cache; compare the raw floats bit for bit.
  auto ref = ReadFileBytes(frames);
  ASSERT_TRUE(ref.ok()) << ref.status().ToString();
  constexpr size_t kPc2Header = 32;
  const auto& pos = dec->animation.positions;
  ASSERT_EQ(ref->size(), kPc2Header + pos.size() * sizeof(float));
  EXPECT_EQ(0, std::memcmp(ref->data() + kPc2Header, pos.data(), pos.size() * sizeof(float)));
}

INSTANTIATE_TEST_SUITE_P(V1, GoldenStream,
                         ::testing::Values(GoldenCase{"sheet_improved", true, false},
                                           GoldenCase{"sheet_original", false, false},
                                           GoldenCase{"sample6_improved", true, true},
                                           GoldenCase{"sheet_context_order", true, false},
                                           GoldenCase{"sheet_codec_order", true, false,
                                                      VertexOrder::kCodec}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace famc
