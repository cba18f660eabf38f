#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "famc/io.h"

namespace famc {
namespace {
namespace fs = std::filesystem;

class ObjReadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("famc_io_obj_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  StatusOr<Animation> Read(const std::string& text, const ReadOptions& options = {}) {
    std::ofstream(dir_ / "m.obj", std::ios::binary) << text;
    return ReadAnimation(dir_ / "m.obj", options);
  }
  // Expects failure with `code` and a message naming m.obj:LINE (line 0: only the file).
  void ExpectError(const std::string& text, StatusCode code, int line, const std::string& part) {
    auto anim = Read(text);
    ASSERT_FALSE(anim.ok()) << "accepted:\n" << text;
    EXPECT_EQ(anim.status().code(), code) << anim.status().ToString();
    const std::string where = line > 0 ? "m.obj:" + std::to_string(line) + ":" : "m.obj";
    EXPECT_NE(anim.status().message().find(where), std::string::npos) << anim.status().ToString();
    EXPECT_NE(anim.status().message().find(part), std::string::npos) << anim.status().ToString();
  }
  fs::path dir_;
};

TEST_F(ObjReadTest, ReadsTriangleInFileOrder) {
  auto anim = Read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->frame_count, 1);
  EXPECT_EQ(anim->vertex_count, 3);
  ASSERT_EQ(anim->triangles.size(), 1u);
  EXPECT_EQ(anim->triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(anim->positions[3], 1.0f);
  EXPECT_EQ(anim->name, "m");
}

TEST_F(ObjReadTest, FanTriangulatesQuadAndPentagonWithoutReordering) {
  auto anim = Read(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\n"
      "f 4 3 2 1\nf 1 2 3 4 5\n");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  ASSERT_EQ(anim->triangles.size(), 5u);
  EXPECT_EQ(anim->triangles[0], (Triangle{3, 2, 1}));
  EXPECT_EQ(anim->triangles[1], (Triangle{3, 1, 0}));
  EXPECT_EQ(anim->triangles[2], (Triangle{0, 1, 2}));
  EXPECT_EQ(anim->triangles[3], (Triangle{0, 2, 3}));
  EXPECT_EQ(anim->triangles[4], (Triangle{0, 3, 4}));
}

TEST_F(ObjReadTest, AcceptsTextureAndNormalIndexForms) {
  auto anim = Read(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvn 0 0 1\n"
      "f 1/1 2/2 3/1\nf 1/1/1 2/2/1 3/2/1\nf 1//1 2//1 3//1\n");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  ASSERT_EQ(anim->triangles.size(), 3u);
  for (const Triangle& t : anim->triangles) EXPECT_EQ(t, (Triangle{0, 1, 2}));
  EXPECT_EQ(anim->vertex_count, 3);  // vt/vn lines are not vertices
}

TEST_F(ObjReadTest, NegativeIndicesCountBackFromLastVertex) {
  auto anim = Read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -4 -1 -2\n");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  ASSERT_EQ(anim->triangles.size(), 2u);
  EXPECT_EQ(anim->triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(anim->triangles[1], (Triangle{0, 3, 2}));
}

TEST_F(ObjReadTest, DuplicatePositionsStaySeparateVertices) {
  auto anim = Read("v 1 2 3\nv 1 2 3\nv 1 2 3\nv 0 0 0\nf 1 2 4\nf 2 3 4\n");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->vertex_count, 4);
  EXPECT_EQ(anim->triangles[1], (Triangle{1, 2, 3}));
}

TEST_F(ObjReadTest, IgnoresCommentsGroupsMaterialsAndCrlf) {
  auto anim = Read(
      "# comment\r\nmtllib a.mtl\r\no thing\r\ng group\r\nusemtl red\r\ns off\r\n\r\n"
      "v 0 0 0\r\nv 1 0 0 # trailing comment\r\nv 0 1 0 1.0\r\nf 1 2 3\r\n");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->vertex_count, 3);
  EXPECT_EQ(anim->triangles.size(), 1u);
}

TEST_F(ObjReadTest, ParsesExponentsAndLeadingPlusExactly) {
  auto anim = Read("v 1e-3 +2.5 -0.1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->positions[0], 1e-3f);
  EXPECT_EQ(anim->positions[1], 2.5f);
  EXPECT_EQ(anim->positions[2], -0.1f);
}

TEST_F(ObjReadTest, IndexBeyondVertexCountNamesLine) {
  ExpectError("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 9\n", StatusCode::kParseError, 5,
              "vertex index 9");
}

TEST_F(ObjReadTest, NegativeIndexBeforeFirstVertexIsOutOfRange) {
  ExpectError("v 0 0 0\nf -1 -2 -3\n", StatusCode::kParseError, 2, "out of range");
}

TEST_F(ObjReadTest, IndexZeroIsAnError) {
  ExpectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", StatusCode::kParseError, 4, "index 0");
}

TEST_F(ObjReadTest, MalformedCoordinateNamesLineAndToken) {
  ExpectError("v 0 0 0\nv 1 0x 0\n", StatusCode::kParseError, 2, "malformed y coordinate '0x'");
}

TEST_F(ObjReadTest, MalformedFaceIndexNamesLine) {
  ExpectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 three\n", StatusCode::kParseError, 4,
              "malformed face index 'three'");
}

TEST_F(ObjReadTest, NanCoordinateIsRejected) {
  ExpectError("v 0 0 0\nv nan 0 0\n", StatusCode::kParseError, 2, "non-finite x coordinate");
}

TEST_F(ObjReadTest, InfinityAndOverflowAreRejected) {
  ExpectError("v 0 0 inf\n", StatusCode::kParseError, 1, "non-finite z coordinate");
  ExpectError("v 0 1e39 0\n", StatusCode::kParseError, 1, "non-finite y coordinate");
}

TEST_F(ObjReadTest, MissingCoordinateIsRejected) {
  ExpectError("v 0 0\n", StatusCode::kParseError, 1, "missing z coordinate");
}

TEST_F(ObjReadTest, FaceWithTwoVerticesIsRejected) {
  ExpectError("v 0 0 0\nv 1 0 0\nf 1 2\n", StatusCode::kParseError, 3, "face with 2 vertices");
}

TEST_F(ObjReadTest, VertexLimitIsEnforced) {
  ReadOptions options;
  options.limits.max_vertices = 2;
  auto anim = Read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", options);
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kResourceExhausted);
}

TEST_F(ObjReadTest, TriangleLimitIsEnforced) {
  ReadOptions options;
  options.limits.max_triangles = 1;
  auto anim = Read("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3 4\n", options);
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kResourceExhausted);
}

TEST_F(ObjReadTest, FileSizeLimitIsEnforced) {
  ReadOptions options;
  options.limits.max_file_bytes = 10;
  auto anim = Read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", options);
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kResourceExhausted);
}

}  // namespace
}  // namespace famc
