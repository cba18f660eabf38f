// The glTF reader's geometry: containers, index types, strips and fans, sparse and quantized
// accessors, and the documented order of primitives and meshes (files written by the tests).
#include <gtest/gtest.h>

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
using testing::kGlShort;
using testing::kGlUnsignedByte;
using testing::kGlUnsignedInt;
using testing::kGlUnsignedShort;

class GltfReadTest : public testing::ScratchDirTest {
 protected:
  StatusOr<Animation> Read(const GltfBuilder& b, bool glb = true) {
    const auto file = Path(glb ? "scene.glb" : "scene.gltf");
    glb ? b.WriteGlb(file) : b.WriteGltf(file);
    return ReadAnimation(file);
  }
  // One node with a mesh over `positions` (VEC3 floats) drawn with `indices` in `mode`.
  template <typename T>
  static GltfBuilder Strip(const std::vector<float>& positions, const std::vector<T>& indices,
                           int index_type, int mode) {
    GltfBuilder b;
    const int p = b.Floats(positions, "VEC3");
    const int i = b.Values(indices, index_type, "SCALAR", 1);
    b.Node({{"mesh", b.Mesh(p, i, mode)}});
    b.Scene({0});
    return b;
  }
};

const std::vector<float> kFivePoints = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0};

TEST_F(GltfReadTest, StaticQuadIsOneFrameAtThirtyFps) {
  GltfBuilder b;
  const auto q = AddQuad(b);
  b.Node({{"mesh", b.Mesh(q.position, q.indices)}});
  b.Scene({0});
  auto anim = Read(b);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->vertex_count, 4);
  EXPECT_EQ(anim->frame_count, 1);
  EXPECT_DOUBLE_EQ(anim->frame_rate, 30.0);
  EXPECT_EQ(anim->triangles, (std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(anim->position(0, 2)[0], 1.0f);
  EXPECT_EQ(anim->position(0, 2)[1], 1.0f);
  EXPECT_EQ(anim->name, "scene");
}

TEST_F(GltfReadTest, GltfTextAndGlbGiveTheSameAnimation) {
  GltfBuilder b;
  const auto q = AddQuad(b, 2.5f);
  b.Node({{"mesh", b.Mesh(q.position, q.indices)}, {"translation", {0, 0, 1}}});
  b.Scene({0});
  auto text = Read(b, false);
  auto binary = Read(b, true);
  ASSERT_TRUE(text.ok()) << text.status().ToString();
  ASSERT_TRUE(binary.ok()) << binary.status().ToString();
  EXPECT_EQ(text->positions, binary->positions);
  EXPECT_EQ(text->triangles, binary->triangles);
  EXPECT_EQ(text->position(0, 0)[2], 1.0f);
}

TEST_F(GltfReadTest, EveryIndexComponentTypeGivesTheSameTriangles) {
  const std::vector<Triangle> expected = {{0, 1, 2}, {2, 1, 3}};
  auto u8 = Read(Strip(kFivePoints, std::vector<uint8_t>{0, 1, 2, 2, 1, 3}, kGlUnsignedByte, 4));
  auto u16 = Read(Strip(kFivePoints, std::vector<uint16_t>{0, 1, 2, 2, 1, 3}, kGlUnsignedShort, 4));
  auto u32 = Read(Strip(kFivePoints, std::vector<uint32_t>{0, 1, 2, 2, 1, 3}, kGlUnsignedInt, 4));
  ASSERT_TRUE(u8.ok() && u16.ok() && u32.ok()) << u8.status().ToString();
  EXPECT_EQ(u8->triangles, expected);
  EXPECT_EQ(u16->triangles, expected);
  EXPECT_EQ(u32->triangles, expected);
  EXPECT_EQ(u8->vertex_count, 5);  // vertex 4 is used by no triangle and still kept
}

TEST_F(GltfReadTest, NonIndexedPrimitiveUsesVerticesInOrder) {
  GltfBuilder b;
  const std::vector<float> p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0};
  b.Node({{"mesh", b.Mesh(b.Floats(p, "VEC3"), -1)}});
  b.Scene({0});
  auto anim = Read(b);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->triangles, (std::vector<Triangle>{{0, 1, 2}, {3, 4, 5}}));
  EXPECT_EQ(anim->position(0, 3)[0], 5.0f);
}

TEST_F(GltfReadTest, TriangleStripAlternatesOrientation) {
  auto anim = Read(Strip(kFivePoints, std::vector<uint16_t>{0, 1, 2, 3, 4}, kGlUnsignedShort, 5));
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  // glTF 2.0: p_i = {v_i, v_(i+1+i%2), v_(i+2-i%2)}.
  EXPECT_EQ(anim->triangles, (std::vector<Triangle>{{0, 1, 2}, {1, 3, 2}, {2, 3, 4}}));
}

TEST_F(GltfReadTest, TriangleStripJoinDegeneratesAreDropped) {
  // Two strips joined by repeating 2 and 3: the four triangles that repeat a vertex go.
  auto anim =
      Read(Strip(kFivePoints, std::vector<uint16_t>{0, 1, 2, 2, 3, 3, 4, 1}, kGlUnsignedShort, 5));
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->triangles, (std::vector<Triangle>{{0, 1, 2}, {3, 1, 4}}));
  EXPECT_TRUE(anim->Validate().ok());
}

TEST_F(GltfReadTest, TriangleFanSharesTheFirstVertex) {
  auto anim = Read(Strip(kFivePoints, std::vector<uint8_t>{0, 1, 3, 2, 4}, kGlUnsignedByte, 6));
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->triangles, (std::vector<Triangle>{{0, 1, 3}, {0, 3, 2}, {0, 2, 4}}));
}

TEST_F(GltfReadTest, RejectsPointsAndLinesModes) {
  for (int mode : {0, 1, 2, 3}) {
    auto anim = Read(Strip(kFivePoints, std::vector<uint16_t>{0, 1, 2, 3}, kGlUnsignedShort, mode));
    ASSERT_FALSE(anim.ok()) << mode;
    EXPECT_EQ(anim.status().code(), StatusCode::kUnsupported);
    EXPECT_NE(anim.status().message().find("mesh 0 primitive 0: mode " + std::to_string(mode)),
              std::string::npos)
        << anim.status().message();
    EXPECT_NE(anim.status().message().find(mode == 0 ? "POINTS" : "LINE"), std::string::npos);
  }
}

TEST_F(GltfReadTest, PrimitivesAndMeshesFollowNodePreOrder) {
  // Roots A (translation x 10) and B (x 20); A's child C (x 30). Mesh 0 has two primitives
  // (quads at x 0 and 2), mesh 1 one (quad at x 4). A and B use mesh 0, C uses mesh 1.
  GltfBuilder b;
  const auto q0 = AddQuad(b, 0), q1 = AddQuad(b, 2), q2 = AddQuad(b, 4);
  b.Push("meshes", {{"primitives",
                     {{{"attributes", {{"POSITION", q0.position}}}, {"indices", q0.indices}},
                      {{"attributes", {{"POSITION", q1.position}}}, {"indices", q1.indices}}}}});
  const int mesh1 = b.Mesh(q2.position, q2.indices);
  b.Node({{"mesh", 0}, {"translation", {10, 0, 0}}, {"children", {2}}});  // A
  b.Node({{"mesh", 0}, {"translation", {20, 0, 0}}});                     // B
  b.Node({{"mesh", mesh1}, {"translation", {30, 0, 0}}});                 // C
  b.Scene({0, 1});
  auto anim = Read(b);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  ASSERT_EQ(anim->vertex_count, 20);
  // Order: A.prim0, A.prim1, C (world x = 10 + 30 + 4), B.prim0, B.prim1.
  const float first_x[5] = {10, 12, 44, 20, 22};
  for (int c = 0; c < 5; ++c) EXPECT_EQ(anim->position(0, 4 * c)[0], first_x[c]) << c;
  int32_t components = 0;
  ConnectedComponents(anim->vertex_count, anim->triangles, &components);
  EXPECT_EQ(components, 5);
  EXPECT_EQ(anim->triangles[4], (Triangle{8, 9, 10}));  // C's first triangle
}

TEST_F(GltfReadTest, NodeMatricesAndTrsCompose) {
  GltfBuilder b;
  const auto q = AddQuad(b);
  // Parent: column-major matrix translating by (0, 0, 5); child: scale 2 then rotate 90 deg
  // about z, so (1, 0, 0) -> (0, 2, 0) -> + (0, 0, 5).
  b.Node({{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1}}, {"children", {1}}});
  b.Node({{"mesh", b.Mesh(q.position, q.indices)},
          {"scale", {2, 2, 2}},
          {"rotation", {0, 0, 0.70710678, 0.70710678}}});
  b.Scene({0});
  auto anim = Read(b);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_NEAR(anim->position(0, 1)[0], 0.0, 1e-6);
  EXPECT_NEAR(anim->position(0, 1)[1], 2.0, 1e-6);
  EXPECT_NEAR(anim->position(0, 1)[2], 5.0, 1e-6);
}

TEST_F(GltfReadTest, SparsePositionsOverZeros) {
  GltfBuilder b;
  const int idx = b.View(std::vector<uint16_t>{1, 3});
  const int val = b.View(std::vector<float>{7, 8, 9, 4, 5, 6});
  const int p =
      b.Accessor(-1, kGlFloat, "VEC3", 4,
                 {{"sparse",
                   {{"count", 2},
                    {"indices", {{"bufferView", idx}, {"componentType", kGlUnsignedShort}}},
                    {"values", {{"bufferView", val}}}}}});
  b.Node({{"mesh", b.Mesh(p, b.Values(std::vector<uint8_t>{0, 1, 3, 1, 2, 3}, kGlUnsignedByte,
                                      "SCALAR", 1))}});
  b.Scene({0});
  auto anim = Read(b);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->position(0, 0)[0], 0.0f);
  EXPECT_EQ(anim->position(0, 1)[2], 9.0f);
  EXPECT_EQ(anim->position(0, 2)[1], 0.0f);
  EXPECT_EQ(anim->position(0, 3)[0], 4.0f);
}

TEST_F(GltfReadTest, SparseSubstitutionReplacesBufferValues) {
  GltfBuilder b;
  const auto q = AddQuad(b);
  const int idx = b.View(std::vector<uint8_t>{2, 0, 0, 0});  // one index, padded view
  const int val = b.View(std::vector<float>{-3, -3, -3});
  nlohmann::json& pos = b.doc()["accessors"][q.position];
  pos["sparse"] = {{"count", 1},
                   {"indices", {{"bufferView", idx}, {"componentType", kGlUnsignedByte}}},
                   {"values", {{"bufferView", val}}}};
  b.Node({{"mesh", b.Mesh(q.position, q.indices)}});
  b.Scene({0});
  auto anim = Read(b);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->position(0, 1)[0], 1.0f);
  EXPECT_EQ(anim->position(0, 2)[0], -3.0f);
  EXPECT_EQ(anim->position(0, 2)[2], -3.0f);
}

TEST_F(GltfReadTest, QuantizedPositionsAreNormalizedOrTakenAsIs) {
  GltfBuilder b;
  b.doc()["extensionsUsed"] = {"KHR_mesh_quantization"};
  b.doc()["extensionsRequired"] = {"KHR_mesh_quantization"};
  // SHORT normalized: c / 32767, and -32768 clamps to -1.
  const std::vector<int16_t> s = {0, 0, 0, 32767, 0, 0, 0, -32768, 0, 0, 0, 16384};
  const int p = b.Values(s, kGlShort, "VEC3", 3, {{"normalized", true}});
  const std::vector<uint8_t> u = {0, 0, 0, 200, 0, 0, 0, 7, 0, 0, 0, 3};
  const int p8 = b.Values(u, kGlUnsignedByte, "VEC3", 3);
  const int i = b.Values(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, kGlUnsignedShort, "SCALAR", 1);
  b.Node({{"mesh", b.Mesh(p, i)}});
  b.Node({{"mesh", b.Mesh(p8, i)}});
  b.Scene({0, 1});
  auto anim = Read(b);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->position(0, 1)[0], 1.0f);
  EXPECT_EQ(anim->position(0, 2)[1], -1.0f);
  EXPECT_FLOAT_EQ(anim->position(0, 3)[2], 16384.0f / 32767.0f);
  EXPECT_EQ(anim->position(0, 5)[0], 200.0f);
  EXPECT_EQ(anim->position(0, 6)[1], 7.0f);
}

TEST_F(GltfReadTest, InterleavedPositionsFollowTheStride) {
  GltfBuilder b;
  // position + a VEC3 normal per vertex: 24-byte stride.
  const std::vector<float> inter = {0, 0, 0, 9, 9, 9, 1, 0, 0, 9, 9, 9, 0, 1, 0, 9, 9, 9};
  const int view = b.View(inter, 24);
  const int p = b.Accessor(view, kGlFloat, "VEC3", 3);
  b.Node({{"mesh", b.Mesh(p, -1)}});
  b.Scene({0});
  auto anim = Read(b);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->position(0, 1)[0], 1.0f);
  EXPECT_EQ(anim->position(0, 2)[1], 1.0f);
  EXPECT_EQ(anim->position(0, 2)[2], 0.0f);
}

TEST_F(GltfReadTest, ExternalBufferBesideTheGltf) {
  GltfBuilder b;
  const auto q = AddQuad(b, 3);
  b.Node({{"mesh", b.Mesh(q.position, q.indices)}});
  b.Scene({0});
  GltfBuilder::WriteBytes(Path("quad data.bin"), b.bin());
  nlohmann::json doc = b.doc();
  doc["buffers"] = {{{"byteLength", b.bin().size()}, {"uri", "quad%20data.bin"}}};
  std::ofstream(Path("external.gltf")) << doc.dump();
  auto anim = ReadAnimation(Path("external.gltf"));
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->position(0, 0)[0], 3.0f);

  std::filesystem::remove(Path("quad data.bin"));
  auto missing = ReadAnimation(Path("external.gltf"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("quad data.bin"), std::string::npos)
      << missing.status().message();
}

TEST_F(GltfReadTest, DefaultSceneIsChosen) {
  GltfBuilder b;
  const auto q = AddQuad(b);
  const int mesh = b.Mesh(q.position, q.indices);
  b.Node({{"mesh", mesh}, {"translation", {1, 0, 0}}});
  b.Node({{"mesh", mesh}, {"translation", {2, 0, 0}}});
  b.doc()["scenes"] = {{{"nodes", {0}}}, {{"nodes", {1}}}};
  b.doc()["scene"] = 1;
  auto anim = Read(b);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->vertex_count, 4);
  EXPECT_EQ(anim->position(0, 0)[0], 2.0f);
}

}  // namespace
}  // namespace famc
