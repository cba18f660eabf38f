// famc-play on bad command lines and bad or truncated files: a clear message, a non-zero exit
// code, no crash.
#include <gtest/gtest.h>

#include "player_test_support.h"

namespace famc::testing {
namespace {

class BadInputTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { good_ = EncodeFile(SampleInput()); }
  void SetUp() override { ASSERT_FALSE(good_.empty()); }
  static inline std::vector<uint8_t> good_;
};

TEST_F(BadInputTest, MissingFileNamesTheFile) {
  const auto r = RunPlayer("/nonexistent/missing.famc --capture 0 /tmp/x.png");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("missing.famc"), std::string::npos) << r.output;
}

TEST_F(BadInputTest, NotAFamcFileIsRejected) {
  const auto file = WriteTemp("famc_play_garbage.famc", std::vector<uint8_t>(100, 'x'));
  const auto r = RunPlayer(Quoted(file) + " --capture 0 /tmp/famc_play_garbage.png");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("famc_play_garbage.famc"), std::string::npos) << r.output;
}

TEST_F(BadInputTest, TruncatedFileIsRejected) {
  const std::vector<uint8_t> half(good_.begin(), good_.begin() + good_.size() / 2);
  const auto file = WriteTemp("famc_play_truncated.famc", half);
  const auto r = RunPlayer(Quoted(file) + " --benchmark");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("famc-play: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("famc_play_truncated.famc"), std::string::npos) << r.output;
}

TEST_F(BadInputTest, CorruptByteIsRejected) {
  std::vector<uint8_t> corrupt = good_;
  corrupt[corrupt.size() * 3 / 4] ^= 0x5a;
  const auto file = WriteTemp("famc_play_corrupt.famc", corrupt);
  const auto r = RunPlayer(Quoted(file) + " --capture 0 /tmp/famc_play_corrupt.png");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("famc_play_corrupt.famc"), std::string::npos) << r.output;
}

TEST_F(BadInputTest, EmptyFileIsRejected) {
  const auto file = WriteTemp("famc_play_empty.famc", {});
  const auto r = RunPlayer(Quoted(file) + " --capture 0 /tmp/famc_play_empty.png");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("famc_play_empty.famc"), std::string::npos) << r.output;
}

TEST_F(BadInputTest, CaptureFrameOutOfRangeIsRejected) {
  const auto file = WriteTemp("famc_play_good.famc", good_);
  const auto r = RunPlayer(Quoted(file) + " --capture 100000 /tmp/famc_play_range.png");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("100000"), std::string::npos) << r.output;
}

TEST_F(BadInputTest, UnknownOptionPrintsUsage) {
  const auto r = RunPlayer("file.famc --frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--frobnicate"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Usage: famc-play"), std::string::npos) << r.output;
}

TEST_F(BadInputTest, MissingCaptureArgumentsAreReported) {
  const auto r = RunPlayer("file.famc --capture 3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--capture: At least 2 required but received 1"), std::string::npos)
      << r.output;
}

TEST_F(BadInputTest, NonNumericFrameIsReported) {
  const auto r = RunPlayer("file.famc --capture ten out.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("'ten'"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace famc::testing
