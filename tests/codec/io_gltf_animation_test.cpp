// The glTF reader's animation: every sampler interpolation, node, morph and skin animation, the
// frame times and the choice of animation (files written by the tests; expected values worked
// out by hand from the glTF 2.0 formulas).
#include <gtest/gtest.h>

#include <cmath>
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
using testing::kGlUnsignedByte;

constexpr double kPi = 3.14159265358979323846;

class GltfAnimationTest : public testing::ScratchDirTest {
 protected:
  // Node 0: the unit quad (vertices (0,0,0) (1,0,0) (1,1,0) (0,1,0)).
  static GltfBuilder MovingQuad(nlohmann::json primitive_extra = nlohmann::json::object()) {
    GltfBuilder b;
    const auto q = AddQuad(b);
    b.Node({{"mesh", b.Mesh(q.position, q.indices, 4, primitive_extra)}});
    b.Scene({0});
    return b;
  }
  StatusOr<Animation> Read(const GltfBuilder& b, double fps = 0, const std::string& anim = "") {
    b.WriteGlb(Path("a.glb"));
    ReadOptions options;
    options.frame_rate = fps;
    options.animation = anim;
    return ReadAnimation(Path("a.glb"), options);
  }
};

#define ASSERT_READ(anim) ASSERT_TRUE((anim).ok()) << (anim).status().ToString()

// Vertex 1 of the quad, (1, 0, 0), turned by `angle` about z in `frame`.
void ExpectVertexOneTurnedBy(const Animation& anim, int frame, double angle) {
  EXPECT_NEAR(anim.position(frame, 1)[0], std::cos(angle), 1e-6);
  EXPECT_NEAR(anim.position(frame, 1)[1], std::sin(angle), 1e-6);
  EXPECT_NEAR(anim.position(frame, 1)[2], 0.0, 1e-6);
}

TEST_F(GltfAnimationTest, LinearTranslationAtTheRequestedRate) {
  GltfBuilder b = MovingQuad();
  b.Channel(0, "translation", {0, 1}, {0, 0, 0, 2, 0, 0}, "VEC3");
  auto anim = Read(b, 4);
  ASSERT_READ(anim);
  ASSERT_EQ(anim->frame_count, 5);
  EXPECT_DOUBLE_EQ(anim->frame_rate, 4.0);
  for (int f = 0; f < 5; ++f) EXPECT_NEAR(anim->position(f, 0)[0], 0.5 * f, 1e-6) << f;
  EXPECT_NEAR(anim->position(4, 1)[0], 3.0, 1e-6);
}

TEST_F(GltfAnimationTest, StepHoldsEachKeyUntilTheNext) {
  GltfBuilder b = MovingQuad();
  b.Channel(0, "translation", {0, 1, 2}, {0, 0, 0, 5, 0, 0, 7, 0, 0}, "VEC3", "STEP");
  auto anim = Read(b, 2);
  ASSERT_READ(anim);
  ASSERT_EQ(anim->frame_count, 5);
  const float expected[5] = {0, 0, 5, 5, 7};
  for (int f = 0; f < 5; ++f) EXPECT_EQ(anim->position(f, 0)[0], expected[f]) << f;
}

// glTF 2.0 appendix C: p(s) = (2s^3 - 3s^2 + 1) v0 + dt (s^3 - 2s^2 + s) b0 + (-2s^3 + 3s^2) v1
// + dt (s^3 - s^2) a1.
double Hermite(double v0, double b0, double v1, double a1, double dt, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * v0 + dt * (s3 - 2 * s2 + s) * b0 + (-2 * s3 + 3 * s2) * v1 +
         dt * (s3 - s2) * a1;
}

TEST_F(GltfAnimationTest, CubicSplineTranslationFollowsTheHermiteCurve) {
  GltfBuilder b = MovingQuad();
  // Per key: in-tangent, value, out-tangent. Key 0 at t 0: value 0, out 1; key 1 at t 2:
  // in -1, value 1.
  b.Channel(0, "translation", {0, 2}, {9, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 1, 0, 0, 9, 0, 0},
            "VEC3", "CUBICSPLINE");
  auto anim = Read(b, 4);
  ASSERT_READ(anim);
  ASSERT_EQ(anim->frame_count, 9);
  for (int f = 0; f < 9; ++f)
    EXPECT_NEAR(anim->position(f, 0)[0], Hermite(0, 1, 1, -1, 2, f / 8.0), 1e-6) << f;
  EXPECT_NEAR(anim->position(8, 0)[0], 1.0, 1e-6);
}

TEST_F(GltfAnimationTest, LinearRotationIsSlerpNotNormalizedLerp) {
  GltfBuilder b = MovingQuad();
  const float h = static_cast<float>(std::sqrt(0.5));
  b.Channel(0, "rotation", {0, 1}, {0, 0, 0, 1, 0, 0, h, h}, "VEC4");
  auto anim = Read(b, 4);
  ASSERT_READ(anim);
  ASSERT_EQ(anim->frame_count, 5);
  // At t = 0.25 the slerp turns (1, 0, 0) by 22.5 degrees (a normalized lerp: 21.6).
  ExpectVertexOneTurnedBy(*anim, 1, 0.25 * kPi / 2);
}

TEST_F(GltfAnimationTest, RotationTakesTheShorterArc) {
  GltfBuilder b = MovingQuad();
  const float h = static_cast<float>(std::sqrt(0.5));
  // -q is the same 90-degree turn; the long way round would pass through -135 degrees.
  b.Channel(0, "rotation", {0, 1}, {0, 0, 0, 1, 0, 0, -h, -h}, "VEC4");
  auto anim = Read(b, 2);
  ASSERT_READ(anim);
  ExpectVertexOneTurnedBy(*anim, 1, kPi / 4);
}

TEST_F(GltfAnimationTest, CubicSplineRotationIsNormalized) {
  GltfBuilder b = MovingQuad();
  const float h = static_cast<float>(std::sqrt(0.5));
  b.Channel(0, "rotation", {0, 1}, {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0,  //
                                    0, 0, 0, 0, 0, 0, h, h, 0, 0, 0, 0},
            "VEC4", "CUBICSPLINE");
  auto anim = Read(b, 2);
  ASSERT_READ(anim);
  // Zero tangents: the midpoint is (q0 + q1) / 2, normalized: a 45-degree turn, length kept.
  ExpectVertexOneTurnedBy(*anim, 1, kPi / 4);
}

TEST_F(GltfAnimationTest, ScaleIsInterpolated) {
  GltfBuilder b = MovingQuad();
  b.Channel(0, "scale", {0, 1}, {1, 1, 1, 3, 1, 1}, "VEC3");
  auto anim = Read(b, 2);
  ASSERT_READ(anim);
  EXPECT_NEAR(anim->position(1, 1)[0], 2.0, 1e-6);
  EXPECT_NEAR(anim->position(2, 2)[0], 3.0, 1e-6);
  EXPECT_NEAR(anim->position(2, 2)[1], 1.0, 1e-6);
}

// The quad with two morph targets: target 0 lifts vertex 2 by 1, target 1 lifts vertex 3 by 2.
void MorphQuad(GltfBuilder& b) {
  const int t0 = b.Floats({0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0}, "VEC3");
  const int t1 = b.Floats({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2}, "VEC3");
  const auto q = AddQuad(b);
  b.Push("meshes", {{"primitives",
                     {{{"attributes", {{"POSITION", q.position}}},
                       {"indices", q.indices},
                       {"targets", {{{"POSITION", t0}}, {{"POSITION", t1}}}}}}}});
}

TEST_F(GltfAnimationTest, MorphWeightsLinear) {
  GltfBuilder b;
  MorphQuad(b);
  b.Node({{"mesh", 0}});
  b.Scene({0});
  b.Channel(0, "weights", {0, 1}, {0, 0, 1, 0.5f}, "SCALAR");
  auto anim = Read(b, 2);
  ASSERT_READ(anim);
  ASSERT_EQ(anim->frame_count, 3);
  EXPECT_NEAR(anim->position(1, 2)[2], 0.5, 1e-6);  // 0.5 x 1
  EXPECT_NEAR(anim->position(1, 3)[2], 0.5, 1e-6);  // 0.25 x 2
  EXPECT_NEAR(anim->position(2, 3)[2], 1.0, 1e-6);  // 0.5 x 2
  EXPECT_EQ(anim->position(2, 1)[2], 0.0f);
}

TEST_F(GltfAnimationTest, MorphWeightsCubicSpline) {
  GltfBuilder b;
  MorphQuad(b);
  b.Node({{"mesh", 0}});
  b.Scene({0});
  // Two weights per key, each (in-tangents, values, out-tangents): target 0 from 0 (out 2) to 1.
  b.Channel(0, "weights", {0, 1}, {0, 0, 0, 0, 2, 0, /**/ 0, 0, 1, 0, 0, 0}, "SCALAR",
            "CUBICSPLINE");
  auto anim = Read(b, 2);
  ASSERT_READ(anim);
  EXPECT_NEAR(anim->position(1, 2)[2], Hermite(0, 2, 1, 0, 1, 0.5), 1e-6);
  EXPECT_EQ(anim->position(1, 3)[2], 0.0f);
}

TEST_F(GltfAnimationTest, DefaultWeightsComeFromTheNodeElseTheMesh) {
  GltfBuilder b;
  MorphQuad(b);
  b.doc()["meshes"][0]["weights"] = {0.5, 0.5};
  b.Node({{"mesh", 0}, {"weights", {0.25, 0}}});
  b.Node({{"mesh", 0}});
  b.Scene({0, 1});
  auto anim = Read(b);
  ASSERT_READ(anim);
  EXPECT_NEAR(anim->position(0, 2)[2], 0.25, 1e-6);
  EXPECT_EQ(anim->position(0, 3)[2], 0.0f);
  EXPECT_NEAR(anim->position(0, 4 + 2)[2], 0.5, 1e-6);
  EXPECT_NEAR(anim->position(0, 4 + 3)[2], 1.0, 1e-6);
}

// A skinned quad: joint 0 is node 1 (root), joint 1 is node 2 (child at (0, 1, 0), turning
// 90 degrees about z over 1 s). Vertices 0 and 1 follow joint 0, vertex 2 both halves, vertex 3
// joint 1. The mesh node sits at x = 100, which skinning must ignore.
GltfBuilder SkinnedQuad(bool second_set, float w2a, float w2b) {
  GltfBuilder b;
  const auto q = AddQuad(b);
  nlohmann::json attributes = {{"POSITION", q.position}};
  std::vector<uint8_t> joints = {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0};
  std::vector<float> weights = {1, 0, 0, 0, 1, 0, 0, 0, w2a, w2b, 0, 0, 1, 0, 0, 0};
  if (second_set) {  // vertex 2's second half moves to JOINTS_1/WEIGHTS_1
    joints[9] = 0;
    weights[9] = 0;
    attributes["JOINTS_1"] =
        b.Values(std::vector<uint8_t>{0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0},
                 kGlUnsignedByte, "VEC4", 4);
    attributes["WEIGHTS_1"] = b.Floats({0, 0, 0, 0, 0, 0, 0, 0, w2b, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
  }
  attributes["JOINTS_0"] = b.Values(joints, kGlUnsignedByte, "VEC4", 4);
  attributes["WEIGHTS_0"] = b.Floats(weights, "VEC4");
  b.Push("meshes", {{"primitives", {{{"attributes", attributes}, {"indices", q.indices}}}}});
  const int ibm = b.Floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,  //
                            1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1},
                           "MAT4");
  b.Push("skins", {{"joints", {1, 2}}, {"inverseBindMatrices", ibm}});
  b.Node({{"mesh", 0}, {"skin", 0}, {"translation", {100, 0, 0}}});
  b.Node({{"children", {2}}});
  b.Node({{"translation", {0, 1, 0}}});
  b.Scene({0, 1});
  const float h = static_cast<float>(std::sqrt(0.5));
  b.Channel(2, "rotation", {0, 1}, {0, 0, 0, 1, 0, 0, h, h}, "VEC4");
  return b;
}

void ExpectSkinnedQuadAtQuarterTurn(const Animation& anim) {
  ASSERT_EQ(anim.frame_count, 2);
  // Frame 0 is the bind pose: the mesh as stored, without the node's x = 100.
  EXPECT_NEAR(anim.position(0, 2)[0], 1.0, 1e-6);
  EXPECT_NEAR(anim.position(0, 2)[1], 1.0, 1e-6);
  // Frame 1: joint 1 maps (1, 1, 0) to T(0,1,0) R90 T(0,-1,0) (1, 1, 0) = (0, 2, 0); vertex 2 is
  // the mean with joint 0's (1, 1, 0); vertex 3 (0, 1, 0) is on the joint's axis and stays.
  EXPECT_NEAR(anim.position(1, 2)[0], 0.5, 1e-6);
  EXPECT_NEAR(anim.position(1, 2)[1], 1.5, 1e-6);
  EXPECT_NEAR(anim.position(1, 3)[0], 0.0, 1e-6);
  EXPECT_NEAR(anim.position(1, 3)[1], 1.0, 1e-6);
  EXPECT_NEAR(anim.position(1, 1)[0], 1.0, 1e-6);
}

TEST_F(GltfAnimationTest, SkinnedVerticesFollowTheirJoints) {
  auto anim = Read(SkinnedQuad(false, 0.5f, 0.5f));
  ASSERT_READ(anim);
  ExpectSkinnedQuadAtQuarterTurn(*anim);
}

TEST_F(GltfAnimationTest, SecondJointSetAddsInfluences) {
  auto anim = Read(SkinnedQuad(true, 0.5f, 0.5f));
  ASSERT_READ(anim);
  ExpectSkinnedQuadAtQuarterTurn(*anim);
}

TEST_F(GltfAnimationTest, SkinWeightsAreNormalized) {
  auto anim = Read(SkinnedQuad(false, 0.25f, 0.25f));
  ASSERT_READ(anim);
  ExpectSkinnedQuadAtQuarterTurn(*anim);
}

TEST_F(GltfAnimationTest, UniformKeysAreTheFramesFromTheFirstKey) {
  GltfBuilder b = MovingQuad();
  b.Channel(0, "translation", {0.5f, 1.0f, 1.5f, 2.0f}, {1, 0, 0, 2, 0, 0, 3, 0, 0, 4, 0, 0},
            "VEC3");
  auto anim = Read(b);
  ASSERT_READ(anim);
  ASSERT_EQ(anim->frame_count, 4);
  EXPECT_DOUBLE_EQ(anim->frame_rate, 2.0);
  for (int f = 0; f < 4; ++f) EXPECT_EQ(anim->position(f, 0)[0], f + 1.0f) << f;
}

TEST_F(GltfAnimationTest, KeyRateIsSnappedDespiteFloatKeyTimes) {
  GltfBuilder b = MovingQuad();
  std::vector<float> times, values;
  for (int k = 1; k <= 48; ++k) {
    times.push_back(static_cast<float>(k / 24.0));
    values.insert(values.end(), {static_cast<float>(k), 0, 0});
  }
  b.Channel(0, "translation", times, values, "VEC3");
  auto anim = Read(b);
  ASSERT_READ(anim);
  EXPECT_EQ(anim->frame_count, 48);
  EXPECT_EQ(anim->frame_rate, 24.0);
  EXPECT_EQ(anim->position(47, 0)[0], 48.0f);
}

TEST_F(GltfAnimationTest, NonUniformKeysAreSampledAtThirtyFps) {
  GltfBuilder b = MovingQuad();
  b.Channel(0, "translation", {0, 0.1f, 1}, {0, 0, 0, 0, 0, 0, 3, 0, 0}, "VEC3");
  auto anim = Read(b);
  ASSERT_READ(anim);
  EXPECT_EQ(anim->frame_count, 31);
  EXPECT_DOUBLE_EQ(anim->frame_rate, 30.0);
  EXPECT_NEAR(anim->position(30, 0)[0], 3.0, 1e-6);
  EXPECT_NEAR(anim->position(10, 0)[0], 3.0 * (1.0 / 3 - 0.1) / 0.9, 1e-6);
}

TEST_F(GltfAnimationTest, RequestedRateOverridesUniformKeys) {
  GltfBuilder b = MovingQuad();
  b.Channel(0, "translation", {0, 1}, {0, 0, 0, 1, 0, 0}, "VEC3");
  auto anim = Read(b, 10);
  ASSERT_READ(anim);
  EXPECT_EQ(anim->frame_count, 11);
  EXPECT_NEAR(anim->position(3, 0)[0], 0.3, 1e-6);
}

TEST_F(GltfAnimationTest, ShorterChannelsHoldTheirLastValue) {
  GltfBuilder b = MovingQuad();
  b.Channel(0, "translation", {0, 1}, {0, 0, 0, 1, 0, 0}, "VEC3");
  b.Channel(0, "scale", {0, 1, 2}, {1, 1, 1, 1, 1, 1, 1, 3, 1}, "VEC3");
  auto anim = Read(b);
  ASSERT_READ(anim);
  ASSERT_EQ(anim->frame_count, 3);
  EXPECT_NEAR(anim->position(2, 3)[0], 1.0, 1e-6);  // translation held at x = 1
  EXPECT_NEAR(anim->position(2, 3)[1], 3.0, 1e-6);  // scale y 3
}

TEST_F(GltfAnimationTest, AnimationIsChosenByNameOrIndex) {
  GltfBuilder b = MovingQuad();
  b.Channel(0, "translation", {0, 1}, {0, 0, 0, 1, 0, 0}, "VEC3", "LINEAR", 0);
  b.Channel(0, "translation", {0, 1, 2}, {0, 0, 0, 0, 5, 0, 0, 6, 0}, "VEC3", "LINEAR", 1);
  b.doc()["animations"][0]["name"] = "walk";
  b.doc()["animations"][1]["name"] = "run";
  auto first = Read(b);
  auto by_name = Read(b, 0, "run");
  auto by_index = Read(b, 0, "1");
  ASSERT_READ(first);
  ASSERT_READ(by_name);
  ASSERT_READ(by_index);
  EXPECT_EQ(first->frame_count, 2);
  EXPECT_EQ(by_name->frame_count, 3);
  EXPECT_EQ(by_name->positions, by_index->positions);
  auto unknown = Read(b, 0, "jump");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.status().code(), StatusCode::kNotFound);
  EXPECT_NE(unknown.status().message().find("0 'walk', 1 'run'"), std::string::npos)
      << unknown.status().message();
  EXPECT_FALSE(Read(b, 0, "2").ok());
}

TEST_F(GltfAnimationTest, AnimationChoiceWithoutAnimationsIsNotFound) {
  auto anim = Read(MovingQuad(), 0, "0");
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kNotFound);
  EXPECT_NE(anim.status().message().find("none"), std::string::npos) << anim.status().message();
}

}  // namespace
}  // namespace famc
