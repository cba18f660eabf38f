// famc-play --capture renders a frame offscreen; compared against a committed baseline PNG
// (FAMC_UPDATE_BASELINES=1 rewrites the baseline instead).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "player_test_support.h"
#include "png_io.h"

namespace famc::player {
namespace {

struct ImageDifference {
  double mean_abs = 0;            // per channel, 0..255
  double differing_fraction = 0;  // pixels with some channel off by more than 24
};

ImageDifference Compare(const RgbImage& a, const RgbImage& b) {
  ImageDifference d;
  const size_t pixels = static_cast<size_t>(a.width) * a.height;
  size_t differing = 0;
  double total = 0;
  for (size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int delta = std::abs(int{a.rgb[p * 3 + c]} - int{b.rgb[p * 3 + c]});
      total += delta;
      worst = std::max(worst, delta);
    }
    if (worst > 24) ++differing;
  }
  d.mean_abs = total / (pixels * 3.0);
  d.differing_fraction = static_cast<double>(differing) / pixels;
  return d;
}

class CaptureTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    stream_ = testing::WriteTemp("famc_capture_test_sample.famc",
                                 testing::EncodeFile(testing::SampleInput()));
  }
  static StatusOr<RgbImage> Capture(int frame, const std::string& colour, const std::string& name) {
    const auto out = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove(out);
    const auto r =
        testing::RunPlayer(testing::Quoted(stream_) + " --capture " + std::to_string(frame) + " " +
                           testing::Quoted(out) + " --size 320x240 --colour " + colour);
    if (r.exit_code != 0) return InternalError("famc-play failed: " + r.output);
    return ReadPng(out);
  }
  static inline std::filesystem::path stream_;
};

TEST_F(CaptureTest, FrameMatchesBaseline) {
  auto image = Capture(30, "cluster", "famc_capture_frame30.png");
  ASSERT_TRUE(image.ok()) << image.status().ToString();
  EXPECT_EQ(image->width, 320);
  EXPECT_EQ(image->height, 240);
  const auto baseline = std::filesystem::path(famc::testing::paths::PlayerBaselinesDir()) /
                        "sample_frame30_cluster.png";
  if (const char* update = std::getenv("FAMC_UPDATE_BASELINES"); update && update[0] == '1') {
    ASSERT_TRUE(WritePng(baseline, *image).ok());
    GTEST_SKIP() << "baseline rewritten: " << baseline;
  }
  auto expected = ReadPng(baseline);
  ASSERT_TRUE(expected.ok()) << expected.status().ToString()
                             << " (FAMC_UPDATE_BASELINES=1 writes it)";
  ASSERT_EQ(expected->width, image->width);
  ASSERT_EQ(expected->height, image->height);
  const ImageDifference d = Compare(*image, *expected);
  EXPECT_LE(d.mean_abs, 2.0);
  EXPECT_LE(d.differing_fraction, 0.01);
}

TEST_F(CaptureTest, MeshCoversPartOfTheImage) {
  auto image = Capture(0, "grey", "famc_capture_frame0_grey.png");
  ASSERT_TRUE(image.ok()) << image.status().ToString();
  const uint8_t* corner = image->rgb.data();  // the top-left pixel shows the background
  size_t covered = 0;
  for (size_t p = 0; p < image->rgb.size(); p += 3)
    if (!std::equal(corner, corner + 3, image->rgb.data() + p)) ++covered;
  const double fraction = static_cast<double>(covered) / (image->width * image->height);
  EXPECT_GT(fraction, 0.01);  // the sample is a thin bending rod
  EXPECT_LT(fraction, 0.95);
}

TEST_F(CaptureTest, DifferentFramesRenderDifferently) {
  auto first = Capture(0, "cluster", "famc_capture_a.png");
  auto later = Capture(45, "cluster", "famc_capture_b.png");
  ASSERT_TRUE(first.ok() && later.ok());
  EXPECT_GT(Compare(*first, *later).differing_fraction, 0.01);
}

TEST_F(CaptureTest, ColouringsDiffer) {
  auto grey = Capture(30, "grey", "famc_capture_grey.png");
  auto weight = Capture(30, "w0", "famc_capture_w0.png");
  ASSERT_TRUE(grey.ok() && weight.ok());
  EXPECT_GT(Compare(*grey, *weight).differing_fraction, 0.01);
}

}  // namespace
}  // namespace famc::player
