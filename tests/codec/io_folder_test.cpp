#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "famc/io.h"

namespace famc {
namespace {
namespace fs = std::filesystem;

// OBJ text of a unit quad (2 triangles) lifted to height z.
std::string QuadObj(float z, const std::string& faces = "f 1 2 3\nf 1 3 4\n") {
  const std::string h = std::to_string(z);
  return "v 0 0 " + h + "\nv 1 0 " + h + "\nv 1 1 " + h + "\nv 0 1 " + h + "\n" + faces;
}

class FolderReadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("famc_io_folder_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  // Frames 1..n as 1.obj ... n.obj, frame k at height k.
  void WriteFrames(int n) {
    for (int k = 1; k <= n; ++k) Write(std::to_string(k) + ".obj", QuadObj(static_cast<float>(k)));
  }
  fs::path dir_;
};

TEST_F(FolderReadTest, FramesFollowNaturalNumericOrder) {
  WriteFrames(12);
  auto anim = ReadAnimation(dir_);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  ASSERT_EQ(anim->frame_count, 12);
  for (int f = 0; f < 12; ++f) EXPECT_EQ(anim->position(f, 2)[2], static_cast<float>(f + 1));
  EXPECT_EQ(anim->frame_names[1], "2.obj");
  EXPECT_EQ(anim->frame_names[9], "10.obj");
  EXPECT_EQ(anim->triangles.size(), 2u);
}

TEST_F(FolderReadTest, NonMeshFilesAndSubfoldersAreIgnored) {
  WriteFrames(3);
  Write("README", "not a mesh");
  Write("notes.txt", "v 9 9 9\n");
  Write("mesh.mtl", "newmtl x\n");
  fs::create_directories(dir_ / "sub.obj");
  auto anim = ReadAnimation(dir_);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->frame_count, 3);
}

TEST_F(FolderReadTest, NameIsTheFolderName) {
  WriteFrames(2);
  auto anim = ReadAnimation(dir_.string() + "/");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->name, dir_.filename().string());
}

TEST_F(FolderReadTest, MixedFormatsAreRead) {
  Write("1.obj", QuadObj(1));
  Write("2.off", "OFF\n4 2 0\n0 0 2\n1 0 2\n1 1 2\n0 1 2\n3 0 1 2\n3 0 2 3\n");
  auto anim = ReadAnimation(dir_);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->position(1, 3)[2], 2.0f);
}

TEST_F(FolderReadTest, EmptyFolderIsNotFound) {
  Write("README", "nothing here");
  auto anim = ReadAnimation(dir_);
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kNotFound);
  EXPECT_NE(anim.status().message().find("contains no .obj, .off or .ply"), std::string::npos);
}

TEST_F(FolderReadTest, MissingInputIsNotFound) {
  auto anim = ReadAnimation(dir_ / "nope");
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kNotFound);
  EXPECT_NE(anim.status().message().find("nope"), std::string::npos);
}

TEST_F(FolderReadTest, DifferentFaceNamesFrameFaceAndLine) {
  WriteFrames(9);
  Write("7.obj", QuadObj(7, "f 1 2 3\nf 1 4 3\n"));
  auto anim = ReadAnimation(dir_);
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kParseError);
  const std::string m = anim.status().message();
  EXPECT_NE(m.find("7.obj:6: face 2 differs"), std::string::npos) << m;
  EXPECT_NE(m.find("first frame 1.obj"), std::string::npos) << m;
}

TEST_F(FolderReadTest, DifferentFaceCountIsAnError) {
  WriteFrames(3);
  Write("2.obj", QuadObj(2, "f 1 2 3\n"));
  auto anim = ReadAnimation(dir_);
  ASSERT_FALSE(anim.ok());
  EXPECT_NE(anim.status().message().find("2.obj: has 1 triangles"), std::string::npos)
      << anim.status().ToString();
}

TEST_F(FolderReadTest, VertexCountMismatchNamesTheFrame) {
  WriteFrames(4);
  Write("3.obj", QuadObj(3) + "v 5 5 5\n");
  auto anim = ReadAnimation(dir_);
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kParseError);
  EXPECT_NE(anim.status().message().find("3.obj: has 5 vertices"), std::string::npos)
      << anim.status().ToString();
}

TEST_F(FolderReadTest, FirstFailingFrameIsReportedDeterministically) {
  WriteFrames(40);
  Write("31.obj", "v 0 0 zz\n");
  Write("17.obj", QuadObj(17) + "v 1 2 3\n");
  for (int run = 0; run < 3; ++run) {
    auto anim = ReadAnimation(dir_);
    ASSERT_FALSE(anim.ok());
    EXPECT_NE(anim.status().message().find("17.obj"), std::string::npos)
        << anim.status().ToString();
  }
}

TEST_F(FolderReadTest, MalformedFrameNamesFileAndLine) {
  WriteFrames(3);
  Write("2.obj", "v 0 0 0\nv 1 0 0\nv 1 1 oops\nv 0 1 0\nf 1 2 3\nf 1 3 4\n");
  auto anim = ReadAnimation(dir_);
  ASSERT_FALSE(anim.ok());
  EXPECT_NE(anim.status().message().find("2.obj:3:"), std::string::npos)
      << anim.status().ToString();
}

TEST_F(FolderReadTest, FrameLimitIsEnforcedBeforeReading) {
  WriteFrames(5);
  ReadOptions options;
  options.limits.max_frames = 4;
  auto anim = ReadAnimation(dir_, options);
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kResourceExhausted);
}

TEST_F(FolderReadTest, PositionLimitIsEnforced) {
  WriteFrames(5);
  ReadOptions options;
  options.limits.max_position_floats = 5 * 4 * 3 - 1;
  auto anim = ReadAnimation(dir_, options);
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kResourceExhausted);
}

TEST_F(FolderReadTest, ProgressIsReportedOncePerFrameInOrder) {
  WriteFrames(25);
  ReadOptions options;
  int calls = 0;
  double last = 0;
  options.progress.progress = [&](double fraction, std::string_view) {
    EXPECT_GT(fraction, last);
    last = fraction;
    ++calls;
  };
  ASSERT_TRUE(ReadAnimation(dir_, options).ok());
  EXPECT_EQ(calls, 25);
  EXPECT_DOUBLE_EQ(last, 1.0);
}

TEST_F(FolderReadTest, CancelledBeforeStartReturnsCancelled) {
  WriteFrames(3);
  auto token = std::make_shared<CancellationToken>();
  token->Cancel();
  ReadOptions options;
  options.progress.cancel = token;
  auto anim = ReadAnimation(dir_, options);
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kCancelled);
}

TEST_F(FolderReadTest, CancelledWhileReadingReturnsCancelled) {
  WriteFrames(60);
  auto token = std::make_shared<CancellationToken>();
  ReadOptions options;
  options.progress.cancel = token;
  options.progress.progress = [&](double, std::string_view) { token->Cancel(); };
  auto anim = ReadAnimation(dir_, options);
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kCancelled);
}

TEST_F(FolderReadTest, AlembicIsUnsupported) {
  Write("bone.abc", "Ogawa");
  auto anim = ReadAnimation(dir_ / "bone.abc");
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kUnsupported);
  EXPECT_NE(anim.status().message().find("Alembic (.abc) is not supported"), std::string::npos);
}

TEST_F(FolderReadTest, UnknownExtensionIsUnsupported) {
  Write("mesh.stl", "solid");
  auto anim = ReadAnimation(dir_ / "mesh.stl");
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kUnsupported);
  EXPECT_NE(anim.status().message().find("'.stl'"), std::string::npos);
}

TEST_F(FolderReadTest, UnreadableFrameIsIoError) {
  WriteFrames(2);
  fs::create_symlink("/proc/self/mem", dir_ / "3.obj");
  auto anim = ReadAnimation(dir_);
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kIoError);
  EXPECT_NE(anim.status().message().find("3.obj"), std::string::npos);
}

}  // namespace
}  // namespace famc
