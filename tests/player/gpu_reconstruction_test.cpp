// GPU reconstruction (read back by transform feedback) against the CPU decoder, every frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "famc/decoder.h"
#include "famc/stream_parts.h"
#include "gl_context.h"
#include "gpu_animation.h"
#include "player_test_support.h"

namespace famc::player {
namespace {

class GpuReconstructionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto session = GlfwSession::Start();
    if (!session.ok()) return;
    session_ = std::move(*session);
    auto window = OpenGlWindow(64, 64, false, false, "gpu_reconstruction_test");
    if (window.ok()) window_ = std::move(*window);
  }
  static void TearDownTestSuite() {
    window_.reset();
    session_.reset();
  }
  void SetUp() override {
    ASSERT_TRUE(window_) << "no OpenGL 3.3 core context: run under xvfb-run -a";
  }

  // Largest distance between the GPU's and the decoder's vertex positions over all frames, in
  // units of the bounding-box diagonal of the decoded animation; also checks every frame.
  static double MaxRelativeGpuError(const std::vector<uint8_t>& bytes) {
    auto decoded = Decode(bytes);
    auto parts = DecodeParts(bytes);
    EXPECT_TRUE(decoded.ok() && parts.ok());
    if (!decoded.ok() || !parts.ok()) return INFINITY;
    auto gpu = GpuAnimation::Create(*parts);
    EXPECT_TRUE(gpu.ok()) << gpu.status().ToString();
    if (!gpu.ok()) return INFINITY;
    const Animation& reference = decoded->animation;
    const double diagonal = BoundingBoxDiagonal(reference);
    double worst = 0;
    for (int32_t f = 0; f < reference.frame_count; ++f) {
      (*gpu)->SetFrame(f);
      const std::vector<float> positions = (*gpu)->ReadBackPositions();
      EXPECT_EQ(positions.size(), reference.frame(f).size());
      if (positions.size() != reference.frame(f).size()) return INFINITY;
      double frame_worst = 0;
      for (int32_t v = 0; v < reference.vertex_count; ++v) {
        const float* want = reference.position(f, v);
        const float* got = positions.data() + static_cast<size_t>(v) * 3;
        frame_worst =
            std::max(frame_worst, std::hypot(double{got[0]} - want[0], double{got[1]} - want[1],
                                             double{got[2]} - want[2]));
      }
      EXPECT_LE(frame_worst, 1e-5 * diagonal) << "frame " << f;
      worst = std::max(worst, frame_worst / diagonal);
    }
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return worst;
  }

  static inline std::unique_ptr<GlfwSession> session_;
  static inline WindowPtr window_;
};

TEST_F(GpuReconstructionTest, SampleMatchesDecoderEveryFrame) {
  const auto bytes = testing::EncodeFile(testing::SampleInput());
  ASSERT_FALSE(bytes.empty());
  EXPECT_LE(MaxRelativeGpuError(bytes), 1e-5);
}

TEST_F(GpuReconstructionTest, OriginalFamcSampleMatchesDecoder) {
  // Weights unconstrained (they need not sum to one): frame 0's residual carries the difference.
  const auto bytes = testing::EncodeFile(testing::SampleInput(), EncoderOptions::Original());
  ASSERT_FALSE(bytes.empty());
  EXPECT_LE(MaxRelativeGpuError(bytes), 1e-5);
}

TEST_F(GpuReconstructionTest, SampleWithoutResidualsMatchesDecoder) {
  EncoderOptions options;
  options.qr = 0;
  const auto bytes = testing::EncodeFile(testing::SampleInput(), options);
  ASSERT_FALSE(bytes.empty());
  EXPECT_LE(MaxRelativeGpuError(bytes), 1e-5);
}

TEST_F(GpuReconstructionTest, SegmentedSampleMatchesDecoder) {
  EncoderOptions options;
  options.segment_frames = 16;
  const auto bytes = testing::EncodeFile(testing::SampleInput(), options);
  ASSERT_FALSE(bytes.empty());
  EXPECT_LE(MaxRelativeGpuError(bytes), 1e-5);
}

TEST_F(GpuReconstructionTest, VerticesWithMoreThanFourWeightsMatchDecoder) {
  // Many small clusters give vertices many neighbour weights: the texture-buffer path.
  EncoderOptions options;
  options.target_clusters = 40;
  const auto bytes = testing::EncodeFile(testing::SampleInput(), options);
  ASSERT_FALSE(bytes.empty());
  auto parts = DecodeParts(bytes);
  ASSERT_TRUE(parts.ok());
  int32_t most = 0;
  for (int32_t v = 0; v < parts->vertex_count; ++v)
    most = std::max(most, parts->weights.offset[v + 1] - parts->weights.offset[v]);
  EXPECT_GT(most, 4) << "no vertex exercises the extra-weight texture buffer";
  EXPECT_LE(MaxRelativeGpuError(bytes), 1e-5);
}

TEST_F(GpuReconstructionTest, CowMatchesDecoderEveryFrame) {
  FAMC_REQUIRE_SHARED_SEQUENCE(cow, "cow");
  EncoderOptions options;
  options.target_clusters = 30;
  const auto bytes = testing::EncodeFile(cow, options);
  ASSERT_FALSE(bytes.empty());
  EXPECT_LE(MaxRelativeGpuError(bytes), 1e-5);
}

}  // namespace
}  // namespace famc::player
