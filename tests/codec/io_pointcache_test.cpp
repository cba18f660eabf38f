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

// Two triangles over 4 vertices, `frames` frames with distinct, awkward float values.
Animation SmallAnimation(int32_t frames) {
  Animation a;
  a.vertex_count = 4;
  a.frame_count = frames;
  a.triangles = {{0, 1, 2}, {2, 1, 3}};
  for (int32_t f = 0; f < frames; ++f)
    for (int v = 0; v < 4; ++v)
      for (int k = 0; k < 3; ++k) a.positions.push_back(0.1f * f + 1.0f / (3 + v) - 1e-7f * k);
  return a;
}

template <typename T>
void PutBig(std::string& out, T value) {
  uint32_t raw = std::bit_cast<uint32_t>(value);
  for (int b = 3; b >= 0; --b) out += static_cast<char>((raw >> (8 * b)) & 0xff);
}

class PointCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("famc_io_pc_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void WriteBytes(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
  }
  // MDD bytes for SmallAnimation-like content: `frames` frames of 4 points, times t = f / 50.
  static std::string Mdd(int32_t frames, int32_t points, int32_t payload_frames) {
    std::string s;
    PutBig(s, frames);
    PutBig(s, points);
    for (int f = 0; f < frames; ++f) PutBig(s, f / 50.0f);
    for (int f = 0; f < payload_frames; ++f)
      for (int v = 0; v < points; ++v)
        for (int k = 0; k < 3; ++k) PutBig(s, static_cast<float>(f * 100 + v * 10 + k));
    return s;
  }
  fs::path dir_;
};

TEST_F(PointCacheTest, Pc2RoundTripIsBitExact) {
  const Animation a = SmallAnimation(5);
  ASSERT_TRUE(WriteAnimation(a, dir_ / "anim.pc2").ok());
  EXPECT_TRUE(fs::exists(dir_ / "anim.obj"));
  auto b = ReadAnimation(dir_ / "anim.pc2");
  ASSERT_TRUE(b.ok()) << b.status().ToString();
  EXPECT_EQ(b->frame_count, 5);
  EXPECT_EQ(b->triangles, a.triangles);
  ASSERT_EQ(b->positions.size(), a.positions.size());
  EXPECT_EQ(std::memcmp(b->positions.data(), a.positions.data(), a.positions.size() * 4), 0);
  EXPECT_EQ(b->name, "anim");
}

TEST_F(PointCacheTest, Pc2FileHasDocumentedLayout) {
  ASSERT_TRUE(WritePc2(SmallAnimation(2), dir_ / "a.pc2").ok());
  std::ifstream in(dir_ / "a.pc2", std::ios::binary);
  const std::string bytes(std::istreambuf_iterator<char>(in), {});
  ASSERT_EQ(bytes.size(), 32u + 2 * 4 * 12);
  EXPECT_EQ(bytes.substr(0, 12), std::string("POINTCACHE2\0", 12));
  EXPECT_EQ(bytes[16], 4);  // numPoints, little-endian
  EXPECT_EQ(bytes[28], 2);  // numSamples
}

TEST_F(PointCacheTest, MeshPathOptionSuppliesConnectivity) {
  const Animation a = SmallAnimation(3);
  ASSERT_TRUE(WritePc2(a, dir_ / "motion.pc2").ok());
  ASSERT_TRUE(WriteMeshFrame(a, 0, dir_ / "shape.off").ok());
  ReadOptions options;
  options.mesh_path = dir_ / "shape.off";
  auto b = ReadAnimation(dir_ / "motion.pc2", options);
  ASSERT_TRUE(b.ok()) << b.status().ToString();
  EXPECT_EQ(b->triangles, a.triangles);
}

TEST_F(PointCacheTest, SiblingPlyIsFound) {
  const Animation a = SmallAnimation(3);
  ASSERT_TRUE(WritePc2(a, dir_ / "x.pc2").ok());
  ASSERT_TRUE(WriteMeshFrame(a, 0, dir_ / "x.ply").ok());
  auto b = ReadAnimation(dir_ / "x.pc2");
  ASSERT_TRUE(b.ok()) << b.status().ToString();
  EXPECT_EQ(b->triangles, a.triangles);
}

TEST_F(PointCacheTest, MissingConnectivityIsNotFound) {
  ASSERT_TRUE(WritePc2(SmallAnimation(2), dir_ / "lonely.pc2").ok());
  auto b = ReadAnimation(dir_ / "lonely.pc2");
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.status().code(), StatusCode::kNotFound);
  EXPECT_NE(b.status().message().find("lonely.obj"), std::string::npos) << b.status().ToString();
}

TEST_F(PointCacheTest, Pc2SizeNotMatchingTheFileIsAnError) {
  ASSERT_TRUE(WriteAnimation(SmallAnimation(3), dir_ / "cut.pc2").ok());
  fs::resize_file(dir_ / "cut.pc2", fs::file_size(dir_ / "cut.pc2") - 4);
  auto b = ReadAnimation(dir_ / "cut.pc2");
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.status().code(), StatusCode::kParseError);
  EXPECT_NE(b.status().message().find("but the file has"), std::string::npos)
      << b.status().ToString();
}

TEST_F(PointCacheTest, Pc2SizesBeyondLimitsAreRefused) {
  ASSERT_TRUE(WriteAnimation(SmallAnimation(3), dir_ / "big.pc2").ok());
  ReadOptions options;
  options.limits.max_frames = 2;
  auto b = ReadAnimation(dir_ / "big.pc2", options);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.status().code(), StatusCode::kResourceExhausted);
}

TEST_F(PointCacheTest, Pc2HugeHeaderIsRefusedBeforeAllocating) {
  ASSERT_TRUE(WriteAnimation(SmallAnimation(1), dir_ / "liar.pc2").ok());
  std::fstream f(dir_ / "liar.pc2", std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(28);
  const int32_t samples = 0x7fffffff;
  f.write(reinterpret_cast<const char*>(&samples), 4);
  f.close();
  auto b = ReadAnimation(dir_ / "liar.pc2");
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.status().code(), StatusCode::kResourceExhausted) << b.status().ToString();
}

TEST_F(PointCacheTest, Pc2PointCountMustMatchTheMesh) {
  Animation a = SmallAnimation(2);
  ASSERT_TRUE(WritePc2(a, dir_ / "m.pc2").ok());
  Animation other = SmallAnimation(1);
  other.vertex_count = 3;
  other.triangles = {{0, 1, 2}};
  other.positions.resize(9);
  ASSERT_TRUE(WriteMeshFrame(other, 0, dir_ / "m.obj").ok());
  auto b = ReadAnimation(dir_ / "m.pc2");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message().find("has 4 points"), std::string::npos) << b.status().ToString();
  EXPECT_NE(b.status().message().find("m.obj has 3 vertices"), std::string::npos);
}

TEST_F(PointCacheTest, Pc2BadSignatureIsAnError) {
  ASSERT_TRUE(WriteAnimation(SmallAnimation(1), dir_ / "sig.pc2").ok());
  std::fstream f(dir_ / "sig.pc2", std::ios::in | std::ios::out | std::ios::binary);
  f.write("POINTCACHE3", 11);
  f.close();
  auto b = ReadAnimation(dir_ / "sig.pc2");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message().find("POINTCACHE2"), std::string::npos);
}

TEST_F(PointCacheTest, Pc2NanCoordinateIsAnError) {
  Animation a = SmallAnimation(2);
  ASSERT_TRUE(WriteAnimation(a, dir_ / "n.pc2").ok());
  std::fstream f(dir_ / "n.pc2", std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(32 + 12 * 4 + 12 * 2 + 4);  // frame 1, vertex 2, y
  const float nan = std::numeric_limits<float>::quiet_NaN();
  f.write(reinterpret_cast<const char*>(&nan), 4);
  f.close();
  auto b = ReadAnimation(dir_ / "n.pc2");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message().find("frame 1, vertex 2"), std::string::npos)
      << b.status().ToString();
}

TEST_F(PointCacheTest, ReadsBigEndianMdd) {
  ASSERT_TRUE(WriteMeshFrame(SmallAnimation(1), 0, dir_ / "c.obj").ok());
  WriteBytes(dir_ / "c.mdd", Mdd(3, 4, 3));
  auto b = ReadAnimation(dir_ / "c.mdd");
  ASSERT_TRUE(b.ok()) << b.status().ToString();
  EXPECT_EQ(b->frame_count, 3);
  EXPECT_EQ(b->position(2, 3)[1], 231.0f);
  EXPECT_NEAR(b->frame_rate, 50.0, 1e-3);
}

TEST_F(PointCacheTest, MddSizeNotMatchingTheFileIsAnError) {
  ASSERT_TRUE(WriteMeshFrame(SmallAnimation(1), 0, dir_ / "d.obj").ok());
  WriteBytes(dir_ / "d.mdd", Mdd(3, 4, 2));
  auto b = ReadAnimation(dir_ / "d.mdd");
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.status().code(), StatusCode::kParseError);
  EXPECT_NE(b.status().message().find("d.mdd"), std::string::npos);
  EXPECT_NE(b.status().message().find("but the file has"), std::string::npos);
}

TEST_F(PointCacheTest, MddHugeCountsAreRefused) {
  ASSERT_TRUE(WriteMeshFrame(SmallAnimation(1), 0, dir_ / "e.obj").ok());
  std::string s;
  PutBig(s, int32_t{900'000'000});
  PutBig(s, int32_t{4});
  WriteBytes(dir_ / "e.mdd", s);
  auto b = ReadAnimation(dir_ / "e.mdd");
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.status().code(), StatusCode::kResourceExhausted) << b.status().ToString();
}

TEST_F(PointCacheTest, ProgressIsReportedPerFrame) {
  ASSERT_TRUE(WriteAnimation(SmallAnimation(6), dir_ / "p.pc2").ok());
  ReadOptions options;
  int calls = 0;
  double last = 0;
  options.progress.progress = [&](double fraction, std::string_view) {
    EXPECT_GE(fraction, last);
    last = fraction;
    ++calls;
  };
  ASSERT_TRUE(ReadAnimation(dir_ / "p.pc2", options).ok());
  EXPECT_EQ(calls, 6);
  EXPECT_DOUBLE_EQ(last, 1.0);
}

TEST_F(PointCacheTest, CancellationReturnsCancelled) {
  ASSERT_TRUE(WriteAnimation(SmallAnimation(6), dir_ / "q.pc2").ok());
  auto token = std::make_shared<CancellationToken>();
  ReadOptions options;
  options.progress.cancel = token;
  options.progress.progress = [&](double fraction, std::string_view) {
    if (fraction > 0.3) token->Cancel();
  };
  auto b = ReadAnimation(dir_ / "q.pc2", options);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.status().code(), StatusCode::kCancelled);
}

}  // namespace
}  // namespace famc
