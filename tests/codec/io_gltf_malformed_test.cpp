// The glTF reader refuses malformed, crafted and oversized files with a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "famc/io.h"
#include "gltf_builder.h"
#include "scratch_dir.h"

namespace famc {
namespace {
using testing::AddQuad;
using testing::GltfBuilder;
using testing::kGlFloat;
using testing::kGlUnsignedShort;

class GltfMalformedTest : public testing::ScratchDirTest {
 protected:
  static GltfBuilder Quad() {
    GltfBuilder b;
    const auto q = AddQuad(b);
    b.Node({{"mesh", b.Mesh(q.position, q.indices)}});
    b.Scene({0});
    return b;
  }
  Status ReadBytes(const std::vector<uint8_t>& bytes, const ReadOptions& options = {}) {
    GltfBuilder::WriteBytes(Path("bad.glb"), bytes);
    return ReadAnimation(Path("bad.glb"), options).status();
  }
  Status ReadText(const std::string& text) {
    std::ofstream(Path("bad.gltf")) << text;
    return ReadAnimation(Path("bad.gltf")).status();
  }
  Status Read(const GltfBuilder& b, const ReadOptions& options = {}) {
    return ReadBytes(b.Glb(), options);
  }
  static void PutU32(std::vector<uint8_t>& bytes, size_t at, uint32_t value) {
    for (int k = 0; k < 4; ++k) bytes[at + k] = static_cast<uint8_t>(value >> (8 * k));
  }
};

void ExpectError(const Status& s, StatusCode code, const std::string& words) {
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.code(), code) << s.ToString();
  EXPECT_NE(s.message().find(words), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("bad.gl"), std::string::npos) << "names the file: " << s.message();
}

TEST_F(GltfMalformedTest, WellFormedQuadReads) { EXPECT_TRUE(Read(Quad()).ok()); }

TEST_F(GltfMalformedTest, RejectsTruncatedGlb) {
  std::vector<uint8_t> bytes = Quad().Glb();
  for (size_t keep : {size_t{10}, size_t{30}, bytes.size() - 8, bytes.size() - 1}) {
    const std::vector<uint8_t> cut(bytes.begin(),
                                   bytes.begin() + static_cast<std::ptrdiff_t>(keep));
    ExpectError(ReadBytes(cut), StatusCode::kParseError, "GLB");
  }
  ExpectError(ReadBytes(std::vector<uint8_t>(bytes.begin(), bytes.end() - 4)),
              StatusCode::kParseError, "truncated");
}

TEST_F(GltfMalformedTest, RejectsWrongChunkLengths) {
  const std::vector<uint8_t> good = Quad().Glb();
  const uint32_t json_length = good[12] | good[13] << 8 | good[14] << 16 | good[15] << 24;
  std::vector<uint8_t> bytes = good;
  PutU32(bytes, 12, json_length + 400);  // the JSON chunk runs past the end
  ExpectError(ReadBytes(bytes), StatusCode::kParseError, "JSON chunk length");
  bytes = good;
  PutU32(bytes, 12, json_length - 2);  // not a multiple of 4
  ExpectError(ReadBytes(bytes), StatusCode::kParseError, "JSON chunk length");
  bytes = good;
  const size_t bin_at = 20 + json_length;
  PutU32(bytes, bin_at, static_cast<uint32_t>(bytes.size() - bin_at - 4));  // header not counted
  ExpectError(ReadBytes(bytes), StatusCode::kParseError, "BIN chunk length");
  bytes = good;
  PutU32(bytes, bin_at + 4, 0x12345678);
  ExpectError(ReadBytes(bytes), StatusCode::kParseError, "not BIN");
  bytes = good;
  PutU32(bytes, 8, static_cast<uint32_t>(bytes.size() + 16));  // total length beyond the file
  ExpectError(ReadBytes(bytes), StatusCode::kParseError, "declares");
}

TEST_F(GltfMalformedTest, RejectsGlbVersionOne) {
  std::vector<uint8_t> bytes = Quad().Glb();
  PutU32(bytes, 4, 1);
  ExpectError(ReadBytes(bytes), StatusCode::kUnsupported, "version 1");
}

TEST_F(GltfMalformedTest, RejectsTextThatIsNotGltfJson) {
  ExpectError(ReadText("{\"asset\": {\"version\": \"2.0\"}, "), StatusCode::kParseError, "JSON");
  ExpectError(ReadText("[1, 2, 3]"), StatusCode::kParseError, "JSON");
  ExpectError(ReadText("{\"meshes\": []}"), StatusCode::kParseError, "bad.gltf");
}

TEST_F(GltfMalformedTest, RejectsDeeplyNestedJson) {
  GltfBuilder b = Quad();
  nlohmann::json deep = 1;
  for (int i = 0; i < 100; ++i) deep = nlohmann::json::array({deep});
  b.doc()["extras"] = deep;
  ExpectError(Read(b), StatusCode::kParseError, "nested deeper");
}

TEST_F(GltfMalformedTest, RejectsOutOfRangeIndices) {
  GltfBuilder b;
  const auto q = AddQuad(b);
  const int bad = b.Values(std::vector<uint16_t>{0, 1, 2, 0, 2, 4}, kGlUnsignedShort, "SCALAR", 1);
  b.Node({{"mesh", b.Mesh(q.position, bad)}});
  b.Scene({0});
  ExpectError(Read(b), StatusCode::kParseError, "index 5 is 4, but there are 4 vertices");
}

TEST_F(GltfMalformedTest, RejectsTrianglesThatAreNotWhole) {
  GltfBuilder b;
  const auto q = AddQuad(b);
  const int bad = b.Values(std::vector<uint16_t>{0, 1, 2, 3}, kGlUnsignedShort, "SCALAR", 1);
  b.Node({{"mesh", b.Mesh(q.position, bad)}});
  b.Scene({0});
  ExpectError(Read(b), StatusCode::kParseError, "not a whole number of triangles");
}

TEST_F(GltfMalformedTest, RejectsNonFinitePositions) {
  GltfBuilder b;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const int p = b.Floats({0, 0, 0, 1, nan, 0, 0, 1, 0}, "VEC3");
  b.Node({{"mesh", b.Mesh(p, -1)}});
  b.Scene({0});
  ExpectError(Read(b), StatusCode::kParseError, "element 1 component 1 is not a finite");
}

TEST_F(GltfMalformedTest, RejectsAbsurdCountsBeforeAllocating) {
  GltfBuilder b = Quad();
  b.doc()["accessors"][0].erase("bufferView");  // zeros: no data bounds the count
  b.doc()["accessors"][0]["count"] = 1'000'000'000'000LL;
  ExpectError(Read(b), StatusCode::kResourceExhausted, "exceed the limit");
  GltfBuilder c = Quad();
  c.doc()["accessors"][0]["count"] = 400;  // more than the view holds
  ExpectError(Read(c), StatusCode::kParseError, "400 elements");
}

TEST_F(GltfMalformedTest, RejectsAbsurdBufferLength) {
  GltfBuilder b = Quad();
  std::string text = b.GltfText();
  const std::string length = "\"byteLength\":" + std::to_string(b.bin().size());
  text.replace(text.find(length), length.size(), "\"byteLength\":1000000000000000");
  ExpectError(ReadText(text), StatusCode::kResourceExhausted, "buffer 0");
}

TEST_F(GltfMalformedTest, RejectsBuffersWithoutUriButTheGlbChunk) {
  std::vector<uint8_t> glb = Quad().Glb();
  const uint32_t json_length = glb[12] | glb[13] << 8 | glb[14] << 16 | glb[15] << 24;
  nlohmann::json doc = nlohmann::json::parse(glb.begin() + 20, glb.begin() + 20 + json_length);
  doc["buffers"].push_back({{"byteLength", 8}});
  std::string json = doc.dump();
  while (json.size() % 4) json += ' ';
  std::vector<uint8_t> patched(glb.begin(), glb.begin() + 20);
  patched.insert(patched.end(), json.begin(), json.end());
  patched.insert(patched.end(), glb.begin() + 20 + json_length, glb.end());
  PutU32(patched, 8, static_cast<uint32_t>(patched.size()));
  PutU32(patched, 12, static_cast<uint32_t>(json.size()));
  ExpectError(ReadBytes(patched), StatusCode::kParseError, "buffer 1 has no uri (only buffer 0");
  ExpectError(ReadText(doc.dump()), StatusCode::kParseError, "buffer 0 has no uri");
}

TEST_F(GltfMalformedTest, RejectsStrideBelowTheElementSize) {
  GltfBuilder b = Quad();
  b.doc()["bufferViews"][0]["byteStride"] = 8;
  ExpectError(Read(b), StatusCode::kParseError, "byteStride 8");
}

TEST_F(GltfMalformedTest, RejectsSparseIndicesThatDoNotIncrease) {
  GltfBuilder b = Quad();
  const int idx = b.View(std::vector<uint16_t>{2, 1});
  const int val = b.View(std::vector<float>{1, 1, 1, 2, 2, 2});
  b.doc()["accessors"][0]["sparse"] = {
      {"count", 2},
      {"indices", {{"bufferView", idx}, {"componentType", kGlUnsignedShort}}},
      {"values", {{"bufferView", val}}}};
  ExpectError(Read(b), StatusCode::kParseError, "not increasing");
}

TEST_F(GltfMalformedTest, RejectsNodeCyclesAndSharedChildren) {
  GltfBuilder b = Quad();
  b.Node({{"children", {2}}});
  b.Node({{"children", {1}}});
  ExpectError(Read(b), StatusCode::kParseError, "cycle");
  GltfBuilder c = Quad();
  c.Node({{"children", {0}}});
  c.Node({{"children", {0}}});
  ExpectError(Read(c), StatusCode::kParseError, "more than one parent");
  GltfBuilder d = Quad();
  d.doc()["nodes"][0]["children"] = {7};
  ExpectError(Read(d), StatusCode::kParseError, "child 7 does not exist");
}

TEST_F(GltfMalformedTest, RejectsKeyTimesThatDoNotIncrease) {
  GltfBuilder b = Quad();
  b.Channel(0, "translation", {0, 1, 1}, {0, 0, 0, 1, 0, 0, 2, 0, 0}, "VEC3");
  ExpectError(Read(b), StatusCode::kParseError, "strictly increasing");
}

TEST_F(GltfMalformedTest, RejectsSamplerOutputOfTheWrongSize) {
  GltfBuilder b = Quad();
  b.Channel(0, "translation", {0, 1}, {0, 0, 0, 1, 0, 0, 2, 0, 0}, "VEC3");
  ExpectError(Read(b), StatusCode::kParseError, "does not hold 2 elements");
  GltfBuilder c = Quad();
  c.Channel(0, "translation", {0, 1}, {0, 0, 0, 1, 0, 0}, "VEC3", "CUBICSPLINE");
  ExpectError(Read(c), StatusCode::kParseError, "does not hold 6 elements");
}

TEST_F(GltfMalformedTest, RejectsAnimatedNodeWithAMatrix) {
  GltfBuilder b = Quad();
  b.doc()["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  b.Channel(0, "translation", {0, 1}, {0, 0, 0, 1, 0, 0}, "VEC3");
  ExpectError(Read(b), StatusCode::kParseError, "has a matrix and is animated");
}

TEST_F(GltfMalformedTest, RejectsJointIndexBeyondTheSkin) {
  GltfBuilder b;
  const auto q = AddQuad(b);
  const int joints = b.Values(std::vector<uint8_t>(16, 3), testing::kGlUnsignedByte, "VEC4", 4);
  const int weights =
      b.Floats(std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  b.Push(
      "meshes",
      {{"primitives",
        {{{"attributes", {{"POSITION", q.position}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}},
          {"indices", q.indices}}}}});
  b.Node({{"mesh", 0}, {"skin", 0}});
  b.Node(nlohmann::json::object());
  b.Push("skins", {{"joints", {1}}});
  b.Scene({0, 1});
  ExpectError(Read(b), StatusCode::kParseError, "uses joint 3, but the skin has 1");
}

TEST_F(GltfMalformedTest, RejectsSkinsWithTooFewMatricesOrMissingWeights) {
  GltfBuilder b;
  const auto q = AddQuad(b);
  const int joints = b.Values(std::vector<uint8_t>(16, 0), testing::kGlUnsignedByte, "VEC4", 4);
  b.Push("meshes", {{"primitives",
                     {{{"attributes", {{"POSITION", q.position}, {"JOINTS_0", joints}}},
                       {"indices", q.indices}}}}});
  b.Node({{"mesh", 0}, {"skin", 0}});
  b.Node(nlohmann::json::object());
  b.Node(nlohmann::json::object());
  const int one = b.Floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, "MAT4");
  b.Push("skins", {{"joints", {1, 2}}, {"inverseBindMatrices", one}});
  b.Scene({0, 1, 2});
  ExpectError(Read(b), StatusCode::kParseError, "1 matrices for 2 joints");
  b.doc()["skins"][0].erase("inverseBindMatrices");
  ExpectError(Read(b), StatusCode::kParseError, "JOINTS_0 or WEIGHTS_0 is missing");
}

TEST_F(GltfMalformedTest, RejectsRequiredCompressionExtensions) {
  GltfBuilder b = Quad();
  b.doc()["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  b.doc()["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  ExpectError(Read(b), StatusCode::kUnsupported, "KHR_draco_mesh_compression");
}

TEST_F(GltfMalformedTest, RejectsSizesBeyondTheLimits) {
  GltfBuilder b = Quad();
  b.Channel(0, "translation", {0, 100}, {0, 0, 0, 1, 0, 0}, "VEC3");
  ReadOptions options;
  options.frame_rate = 1000;  // 100001 frames
  options.limits.max_frames = 100'000;
  ExpectError(Read(b, options), StatusCode::kResourceExhausted, "100000 frames");
  ReadOptions few;
  few.limits.max_vertices = 3;
  ExpectError(Read(Quad(), few), StatusCode::kResourceExhausted, "exceed the limit of 3");
}

TEST_F(GltfMalformedTest, RejectsASceneWithoutTriangleMeshes) {
  GltfBuilder b;
  b.Node({{"name", "empty"}});
  b.Scene({0});
  ExpectError(Read(b), StatusCode::kNotFound, "no triangle mesh");
}

}  // namespace
}  // namespace famc
