#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "famc/io.h"

namespace famc {
namespace {
namespace fs = std::filesystem;

class OffReadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("famc_io_off_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  StatusOr<Animation> Read(const std::string& text, const ReadOptions& options = {}) {
    std::ofstream(dir_ / "m.off", std::ios::binary) << text;
    return ReadAnimation(dir_ / "m.off", options);
  }
  void ExpectError(const std::string& text, StatusCode code, int line, const std::string& part) {
    auto anim = Read(text);
    ASSERT_FALSE(anim.ok()) << "accepted:\n" << text;
    EXPECT_EQ(anim.status().code(), code) << anim.status().ToString();
    const std::string where = line > 0 ? "m.off:" + std::to_string(line) + ":" : "m.off";
    EXPECT_NE(anim.status().message().find(where), std::string::npos) << anim.status().ToString();
    EXPECT_NE(anim.status().message().find(part), std::string::npos) << anim.status().ToString();
  }
  fs::path dir_;
};

TEST_F(OffReadTest, ReadsTrianglesWithZeroBasedIndices) {
  auto anim = Read("OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 2 1 3\n");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->vertex_count, 4);
  ASSERT_EQ(anim->triangles.size(), 2u);
  EXPECT_EQ(anim->triangles[1], (Triangle{2, 1, 3}));
  EXPECT_EQ(anim->positions[9], 1.0f);
}

TEST_F(OffReadTest, CountsOnTheKeywordLineAndCommentsAreAccepted) {
  auto anim = Read("OFF 3 1 0\n# a comment\n\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->triangles.size(), 1u);
}

TEST_F(OffReadTest, ExtraColumnsAreIgnored) {
  auto anim = Read(
      "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n"
      "3 0 1 2 10 20 30\n");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->positions[3], 1.0f);
  EXPECT_EQ(anim->triangles[0], (Triangle{0, 1, 2}));
}

TEST_F(OffReadTest, QuadIsFanTriangulated) {
  auto anim = Read("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 3 0 1 2\n");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  ASSERT_EQ(anim->triangles.size(), 2u);
  EXPECT_EQ(anim->triangles[0], (Triangle{3, 0, 1}));
  EXPECT_EQ(anim->triangles[1], (Triangle{3, 1, 2}));
}

TEST_F(OffReadTest, IndexOutOfRangeNamesLine) {
  ExpectError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", StatusCode::kParseError, 6,
              "uses vertex 3, outside [0, 3)");
}

TEST_F(OffReadTest, NegativeIndexIsOutOfRange) {
  ExpectError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", StatusCode::kParseError, 6, "outside");
}

TEST_F(OffReadTest, MalformedCoordinateNamesLine) {
  ExpectError("OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", StatusCode::kParseError, 4,
              "malformed y coordinate 'zero'");
}

TEST_F(OffReadTest, InfinityIsRejected) {
  ExpectError("OFF\n3 1 0\n0 0 0\n1 0 -inf\n0 1 0\n3 0 1 2\n", StatusCode::kParseError, 4,
              "non-finite z coordinate");
}

TEST_F(OffReadTest, TruncatedFileNamesWhatIsMissing) {
  ExpectError("OFF\n3 1 0\n0 0 0\n1 0 0\n", StatusCode::kParseError, 0, "2 of 3 vertices");
  ExpectError("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", StatusCode::kParseError, 0,
              "1 of 2 faces");
}

TEST_F(OffReadTest, CountsLargerThanTheFileAreRefusedBeforeAllocating) {
  ExpectError("OFF\n1000000 1000000 0\n0 0 0\n", StatusCode::kParseError, 2, "more than the file");
}

TEST_F(OffReadTest, CountsBeyondLimitsAreResourceExhausted) {
  ReadOptions options;
  options.limits.max_vertices = 2;
  auto anim = Read("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", options);
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kResourceExhausted);
}

TEST_F(OffReadTest, MalformedHeaderCountIsRejected) {
  ExpectError("OFF\nthree 1 0\n", StatusCode::kParseError, 2, "malformed vertex count 'three'");
}

TEST_F(OffReadTest, FaceWithTooFewVerticesIsRejected) {
  ExpectError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", StatusCode::kParseError, 6,
              "bad vertex count");
}

}  // namespace
}  // namespace famc
