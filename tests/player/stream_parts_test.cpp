// famc::DecodeParts and ReconstructFrameOnCpu against famc::Decode (no GL needed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "famc/decoder.h"
#include "famc/stream_parts.h"
#include "player_test_support.h"

namespace famc {
namespace {

class StreamPartsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { bytes_ = testing::EncodeFile(testing::SampleInput()); }
  void SetUp() override { ASSERT_FALSE(bytes_.empty()); }
  static inline std::vector<uint8_t> bytes_;
};

TEST_F(StreamPartsTest, SizesMatchTheStream) {
  auto parts = DecodeParts(bytes_);
  ASSERT_TRUE(parts.ok()) << parts.status().ToString();
  auto decoded = Decode(bytes_);
  ASSERT_TRUE(decoded.ok());
  const Animation& a = decoded->animation;
  EXPECT_EQ(parts->vertex_count, a.vertex_count);
  EXPECT_EQ(parts->frame_count, a.frame_count);
  EXPECT_EQ(parts->cluster_count, decoded->info.cluster_count);
  EXPECT_EQ(parts->triangles, a.triangles);
  EXPECT_EQ(parts->partition, decoded->partition);
  EXPECT_EQ(parts->weights.offset, decoded->weights.offset);
  EXPECT_EQ(parts->key_frame.size(), static_cast<size_t>(a.vertex_count) * 3);
  EXPECT_TRUE(std::equal(parts->key_frame.begin(), parts->key_frame.end(), a.frame(0).begin()));
  EXPECT_EQ(parts->transforms.size(),
            static_cast<size_t>(a.frame_count) * parts->cluster_count * kTransformFloats);
  EXPECT_EQ(parts->residuals.size(), a.positions.size());
}

TEST_F(StreamPartsTest, FrameZeroTransformsAreIdentities) {
  auto parts = DecodeParts(bytes_);
  ASSERT_TRUE(parts.ok());
  const float identity[kTransformFloats] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
  const auto t = parts->frame_transforms(0);
  for (size_t i = 0; i < t.size(); ++i) EXPECT_EQ(t[i], identity[i % kTransformFloats]) << i;
}

TEST_F(StreamPartsTest, LaterFramesHaveMovingTransforms) {
  auto parts = DecodeParts(bytes_);
  ASSERT_TRUE(parts.ok());
  const auto first = parts->frame_transforms(0);
  const auto last = parts->frame_transforms(parts->frame_count - 1);
  EXPECT_FALSE(std::equal(first.begin(), first.end(), last.begin()));
}

// Every frame of the CPU reconstruction from `parts` within 1e-5 of the diagonal of `decoded`.
void ExpectCpuReconstructionMatches(const DecodedParts& parts, const Animation& decoded,
                                    const std::string& label) {
  const double tolerance = 1e-5 * BoundingBoxDiagonal(decoded);
  std::vector<float> frame(static_cast<size_t>(decoded.vertex_count) * 3);
  std::vector<double> scratch;
  for (int32_t f = 0; f < decoded.frame_count; ++f) {
    ASSERT_TRUE(ReconstructFrameOnCpu(parts, f, frame, scratch).ok());
    double worst = 0;
    for (size_t i = 0; i < frame.size(); ++i)
      worst = std::max(worst, std::abs(double{frame[i]} - decoded.frame(f)[i]));
    EXPECT_LE(worst, tolerance) << label << "frame " << f;
  }
}

TEST_F(StreamPartsTest, CpuReconstructionReproducesDecoder) {
  auto parts = DecodeParts(bytes_);
  auto decoded = Decode(bytes_);
  ASSERT_TRUE(parts.ok() && decoded.ok());
  ExpectCpuReconstructionMatches(*parts, decoded->animation, "");
}

// Format 2 with barycentre removal (the transforms apply around each frame's barycentre) and
// trajectory coding, in the original mode (weights that do not sum to one) and the improved one.
TEST(StreamPartsFormat2, CpuReconstructionReproducesDecoderWithBarycentreRemoval) {
  for (const bool improved : {false, true}) {
    EncoderOptions o = improved ? EncoderOptions{} : EncoderOptions::Original();
    o.barycentre_removal = true;
    o.transform_ld = true;
    o.residual_mode = ResidualMode::kAuto;
    const std::vector<uint8_t> bytes = testing::EncodeFile(testing::SampleInput(), o);
    ASSERT_FALSE(bytes.empty());
    auto parts = DecodeParts(bytes);
    auto decoded = Decode(bytes);
    ASSERT_TRUE(parts.ok()) << parts.status().ToString();
    ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
    ASSERT_FALSE(decoded->barycentres.empty());
    ExpectCpuReconstructionMatches(*parts, decoded->animation,
                                   improved ? "improved, " : "original, ");
  }
}

TEST_F(StreamPartsTest, CpuReconstructionRejectsBadArguments) {
  auto parts = DecodeParts(bytes_);
  ASSERT_TRUE(parts.ok());
  std::vector<float> frame(static_cast<size_t>(parts->vertex_count) * 3);
  std::vector<float> short_frame(3);
  std::vector<double> scratch;
  EXPECT_EQ(ReconstructFrameOnCpu(*parts, -1, frame, scratch).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(ReconstructFrameOnCpu(*parts, parts->frame_count, frame, scratch).code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(ReconstructFrameOnCpu(*parts, 0, short_frame, scratch).code(),
            StatusCode::kInvalidArgument);
}

TEST_F(StreamPartsTest, TruncatedStreamIsAnErrorLikeDecode) {
  const std::span<const uint8_t> half(bytes_.data(), bytes_.size() / 2);
  auto parts = DecodeParts(half);
  ASSERT_FALSE(parts.ok());
  EXPECT_EQ(parts.status().code(), Decode(half).status().code());
  EXPECT_FALSE(parts.status().message().empty());
}

TEST_F(StreamPartsTest, EmptyInputIsAnError) { EXPECT_FALSE(DecodeParts({}).ok()); }

}  // namespace
}  // namespace famc
