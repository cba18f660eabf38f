#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "famc/io.h"

namespace famc {
namespace {
namespace fs = std::filesystem;

class PlyReadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("famc_io_ply_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  StatusOr<Animation> Read(const std::string& bytes) {
    std::ofstream(dir_ / "m.ply", std::ios::binary) << bytes;
    return ReadAnimation(dir_ / "m.ply");
  }
  fs::path dir_;
};

// Appends `value`'s bytes in little- or big-endian order.
template <typename T>
void Put(std::string& out, T value, bool big_endian) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big))
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

// A binary PLY quad: float x y z plus a double "quality", uchar/int index lists.
std::string BinaryQuad(bool big_endian) {
  std::string s = std::string("ply\nformat ") +
                  (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                  "property double quality\nelement face 1\n"
                  "property list uchar int vertex_indices\nend_header\n";
  const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5f}, {0, 1, 0}};
  for (const auto& p : xyz) {
    for (float c : p) Put(s, c, big_endian);
    Put(s, 0.25, big_endian);
  }
  Put<uint8_t>(s, 4, big_endian);
  for (int32_t i : {0, 1, 2, 3}) Put(s, i, big_endian);
  return s;
}

TEST_F(PlyReadTest, ReadsAsciiWithExtraProperties) {
  auto anim = Read(
      "ply\nformat ascii 1.0\ncomment hello\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nproperty uchar red\nelement face 1\n"
      "property list uchar int vertex_indices\nproperty int flags\nend_header\n"
      "0 0 0 255\n1 0 0 0\n0 1 0.5 7\n3 2 1 0 9\n");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->vertex_count, 3);
  ASSERT_EQ(anim->triangles.size(), 1u);
  EXPECT_EQ(anim->triangles[0], (Triangle{2, 1, 0}));
  EXPECT_EQ(anim->positions[8], 0.5f);
}

TEST_F(PlyReadTest, ReadsBinaryLittleEndian) {
  auto anim = Read(BinaryQuad(false));
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->vertex_count, 4);
  ASSERT_EQ(anim->triangles.size(), 2u);
  EXPECT_EQ(anim->triangles[1], (Triangle{0, 2, 3}));
  EXPECT_EQ(anim->positions[8], 0.5f);
}

TEST_F(PlyReadTest, ReadsBinaryBigEndian) {
  auto anim = Read(BinaryQuad(true));
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->positions[3], 1.0f);
  EXPECT_EQ(anim->positions[8], 0.5f);
  EXPECT_EQ(anim->triangles[0], (Triangle{0, 1, 2}));
}

TEST_F(PlyReadTest, TruncatedBinaryNamesTheOffset) {
  std::string s = BinaryQuad(false);
  s.resize(s.size() - 3);
  auto anim = Read(s);
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kParseError);
  EXPECT_NE(anim.status().message().find("binary data ends at byte"), std::string::npos)
      << anim.status().ToString();
}

TEST_F(PlyReadTest, AsciiIndexOutOfRangeNamesLine) {
  auto anim = Read(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n");
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kParseError);
  EXPECT_NE(anim.status().message().find("m.ply:13"), std::string::npos)
      << anim.status().ToString();
}

TEST_F(PlyReadTest, AsciiNanIsRejected) {
  auto anim = Read(
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n0 nan 0\n");
  ASSERT_FALSE(anim.ok());
  EXPECT_NE(anim.status().message().find("m.ply:8"), std::string::npos) << anim.status().ToString();
  EXPECT_NE(anim.status().message().find("non-finite"), std::string::npos);
}

TEST_F(PlyReadTest, MissingEndHeaderIsRejected) {
  auto anim = Read("ply\nformat ascii 1.0\nelement vertex 0\n");
  ASSERT_FALSE(anim.ok());
  EXPECT_NE(anim.status().message().find("end_header"), std::string::npos);
}

TEST_F(PlyReadTest, NotAPlyFileIsRejected) {
  auto anim = Read("OFF\n0 0 0\n");
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kParseError);
  EXPECT_NE(anim.status().message().find("m.ply:1"), std::string::npos);
}

TEST_F(PlyReadTest, HugeElementCountIsRefusedBeforeAllocating) {
  auto anim = Read(
      "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n");
  ASSERT_FALSE(anim.ok());
  EXPECT_NE(anim.status().message().find("more than the file can hold"), std::string::npos)
      << anim.status().ToString();
}

}  // namespace
}  // namespace famc
