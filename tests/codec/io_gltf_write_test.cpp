// The glTF writer: layout (one morph target per frame, a LINEAR weights animation at the frame
// rate), dense and sparse storage, .glb and .gltf, read back by the reader with the same counts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "famc/file_util.h"
#include "famc/io.h"
#include "scratch_dir.h"
#include "synthetic.h"

namespace famc {
namespace {

class GltfWriteTest : public testing::ScratchDirTest {
 protected:
  // The JSON chunk of a .glb, parsed.
  static nlohmann::json GlbJson(const std::filesystem::path& file) {
    auto bytes = ReadFileBytes(file);
    EXPECT_TRUE(bytes.ok());
    const std::vector<uint8_t>& b = *bytes;
    const uint32_t n = b[12] | b[13] << 8 | b[14] << 16 | uint32_t{b[15]} << 24;
    return nlohmann::json::parse(b.begin() + 20, b.begin() + 20 + n);
  }
  // Floats of a tightly packed dense accessor of a .glb.
  static std::vector<float> GlbFloats(const std::filesystem::path& file, const nlohmann::json& doc,
                                      int accessor) {
    const auto bytes = ReadFileBytes(file).value();
    const uint32_t json_length = bytes[12] | bytes[13] << 8 | bytes[14] << 16 | bytes[15] << 24;
    const size_t bin = 20 + json_length + 8;
    const nlohmann::json& a = doc["accessors"][accessor];
    const nlohmann::json& v = doc["bufferViews"][a["bufferView"].get<int>()];
    const size_t count = a["count"].get<size_t>() * (a["type"] == "VEC3" ? 3 : 1);
    std::vector<float> out(count);
    std::memcpy(out.data(),
                bytes.data() + bin + v.value("byteOffset", 0) + a.value("byteOffset", 0),
                count * 4);
    return out;
  }
};

void ExpectSameAnimation(const Animation& read, const Animation& written) {
  ASSERT_EQ(read.vertex_count, written.vertex_count);
  ASSERT_EQ(read.frame_count, written.frame_count);
  EXPECT_EQ(read.triangles, written.triangles);
  EXPECT_DOUBLE_EQ(read.frame_rate, written.frame_rate);
  const double diag = BoundingBoxDiagonal(written);
  double worst = 0;
  for (size_t i = 0; i < read.positions.size(); ++i)
    worst = std::max(worst, std::abs(double(read.positions[i]) - written.positions[i]));
  EXPECT_LT(worst, 1e-6 * diag);  // base + (frame - base) rounds once in float
}

TEST_F(GltfWriteTest, GlbReadsBackWithTheSameCountsOrderAndRate) {
  const Animation a = testing::WavySheet(8, 12);
  ASSERT_TRUE(WriteGltf(a, Path("wave.glb")).ok());
  auto back = ReadAnimation(Path("wave.glb"));
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  ExpectSameAnimation(*back, a);
}

TEST_F(GltfWriteTest, SparseTargetsReadBackExactlyAndListOnlyMovedVertices) {
  Animation a = testing::WavySheet(8, 10);
  // Freeze the sheet's first row in every frame: those vertices are left out of the targets.
  for (int f = 1; f < a.frame_count; ++f)
    for (int v = 0; v < 8; ++v) std::copy_n(a.position(0, v), 3, a.position(f, v));
  GltfWriteOptions sparse;
  sparse.morph_storage = GltfMorphStorage::kSparse;
  ASSERT_TRUE(WriteGltf(a, Path("sparse.glb"), sparse).ok());
  auto back = ReadAnimation(Path("sparse.glb"));
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  ExpectSameAnimation(*back, a);
  for (int v = 0; v < 8; ++v) EXPECT_EQ(back->position(5, v)[2], a.position(5, v)[2]);
  const nlohmann::json doc = GlbJson(Path("sparse.glb"));
  const nlohmann::json& target =
      doc["accessors"][doc["meshes"][0]["primitives"][0]["targets"][3]["POSITION"].get<int>()];
  EXPECT_FALSE(target.contains("bufferView"));
  EXPECT_EQ(target["sparse"]["count"].get<int>(), a.vertex_count - 8);
  EXPECT_FALSE(doc["accessors"][doc["animations"][0]["samplers"][0]["output"].get<int>()].contains(
      "bufferView"));
}

TEST_F(GltfWriteTest, LayoutIsOneTargetPerFrameAndLinearWeightsAtTheFrameRate) {
  Animation a = testing::WavySheet(6, 9);
  a.frame_rate = 12;
  ASSERT_TRUE(WriteGltf(a, Path("layout.glb")).ok());
  const nlohmann::json doc = GlbJson(Path("layout.glb"));
  EXPECT_EQ(doc["asset"]["version"], "2.0");
  const nlohmann::json& prim = doc["meshes"][0]["primitives"][0];
  EXPECT_EQ(prim["mode"], 4);
  ASSERT_EQ(prim["targets"].size(), 8u);
  EXPECT_EQ(doc["meshes"][0]["extras"]["targetNames"][7], "frame_8");
  EXPECT_EQ(doc["meshes"][0]["weights"].size(), 8u);
  const nlohmann::json& position = doc["accessors"][prim["attributes"]["POSITION"].get<int>()];
  EXPECT_TRUE(position.contains("min") && position.contains("max"));
  const nlohmann::json& sampler = doc["animations"][0]["samplers"][0];
  EXPECT_EQ(sampler["interpolation"], "LINEAR");
  EXPECT_EQ(doc["animations"][0]["channels"][0]["target"]["path"], "weights");
  const std::vector<float> times = GlbFloats(Path("layout.glb"), doc, sampler["input"].get<int>());
  ASSERT_EQ(times.size(), 9u);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(times[k], static_cast<float>(k / 12.0));
  // Key k shows exactly frame k: weights e_(k-1), none at key 0.
  const std::vector<float> w = GlbFloats(Path("layout.glb"), doc, sampler["output"].get<int>());
  ASSERT_EQ(w.size(), 9u * 8u);
  for (int k = 0; k < 9; ++k)
    for (int t = 0; t < 8; ++t) EXPECT_EQ(w[k * 8 + t], k >= 1 && t == k - 1 ? 1.0f : 0.0f);
  // Target 3 is frame 4 minus frame 0.
  const auto target = GlbFloats(Path("layout.glb"), doc, prim["targets"][3]["POSITION"].get<int>());
  EXPECT_EQ(target[5], a.position(4, 1)[2] - a.position(0, 1)[2]);
}

TEST_F(GltfWriteTest, GltfTextEmbedsTheBufferAndReadsBack) {
  const Animation a = testing::WavySheet(5, 4);
  ASSERT_TRUE(WriteAnimation(a, Path("wave.gltf")).ok());
  std::ifstream in(Path("wave.gltf"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("data:application/octet-stream;base64,"), std::string::npos);
  EXPECT_EQ(text.rfind("glTF", 0), std::string::npos);
  auto back = ReadAnimation(Path("wave.gltf"));
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  ExpectSameAnimation(*back, a);
}

TEST_F(GltfWriteTest, WriteAnimationPicksGlbByExtension) {
  const Animation a = testing::WavySheet(5, 3);
  ASSERT_TRUE(WriteAnimation(a, Path("wave.glb")).ok());
  auto bytes = ReadFileBytes(Path("wave.glb"));
  ASSERT_TRUE(bytes.ok());
  EXPECT_EQ(std::string(bytes->begin(), bytes->begin() + 4), "glTF");
}

TEST_F(GltfWriteTest, OneFrameIsAStaticMesh) {
  const Animation a = SubAnimation(testing::WavySheet(5, 3), 1, 1);
  ASSERT_TRUE(WriteGltf(a, Path("static.glb")).ok());
  const nlohmann::json doc = GlbJson(Path("static.glb"));
  EXPECT_FALSE(doc.contains("animations"));
  EXPECT_FALSE(doc["meshes"][0]["primitives"][0].contains("targets"));
  auto back = ReadAnimation(Path("static.glb"));
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_EQ(back->frame_count, 1);
  EXPECT_EQ(back->positions, a.positions);
}

TEST_F(GltfWriteTest, UnknownFrameRateIsWrittenAtTwentyFive) {
  Animation a = testing::WavySheet(5, 3);
  a.frame_rate = 0;
  ASSERT_TRUE(WriteGltf(a, Path("rate.glb")).ok());
  auto back = ReadAnimation(Path("rate.glb"));
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_DOUBLE_EQ(back->frame_rate, 25.0);
}

TEST_F(GltfWriteTest, ManyVerticesUseThirtyTwoBitIndices) {
  Animation a;
  a.vertex_count = 70'000;
  a.frame_count = 2;
  for (int32_t v = 0; v + 2 < a.vertex_count; v += 3) a.triangles.push_back({v, v + 1, v + 2});
  a.positions.resize(size_t{2} * a.vertex_count * 3);
  for (size_t i = 0; i < a.positions.size(); ++i) a.positions[i] = static_cast<float>(i % 977);
  ASSERT_TRUE(WriteGltf(a, Path("big.glb")).ok());
  const nlohmann::json doc = GlbJson(Path("big.glb"));
  EXPECT_EQ(
      doc["accessors"][doc["meshes"][0]["primitives"][0]["indices"].get<int>()]["componentType"],
      5125);
  auto back = ReadAnimation(Path("big.glb"));
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_EQ(back->triangles.back(), a.triangles.back());
}

TEST_F(GltfWriteTest, RejectsAnInvalidAnimationAndKeepsTheOldFile) {
  ASSERT_TRUE(WriteGltf(testing::WavySheet(5, 3), Path("keep.glb")).ok());
  const auto before = ReadFileBytes(Path("keep.glb")).value();
  Animation bad = testing::WavySheet(5, 3);
  bad.positions[7] = std::numeric_limits<float>::quiet_NaN();
  const Status s = WriteGltf(bad, Path("keep.glb"));
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << s.ToString();
  EXPECT_EQ(ReadFileBytes(Path("keep.glb")).value(), before);
}

TEST_F(GltfWriteTest, RejectsMoreFramesThanMorphWeightsCanHold) {
  Animation a;
  a.vertex_count = 3;
  a.frame_count = 50'000;
  a.triangles = {{0, 1, 2}};
  a.positions.assign(size_t{50'000} * 9, 1.0f);
  const Status s = WriteGltf(a, Path("long.glb"));
  EXPECT_EQ(s.code(), StatusCode::kResourceExhausted) << s.ToString();
  EXPECT_NE(s.message().find("46341"), std::string::npos) << s.message();
  EXPECT_FALSE(std::filesystem::exists(Path("long.glb")));
}

}  // namespace
}  // namespace famc
