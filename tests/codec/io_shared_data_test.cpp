// Reading the real sequences of ../shared/data: vertex order and fan triangulation as in the files.
#include <gtest/gtest.h>

#include <string>

#include "famc/io.h"
#include "test_data.h"

namespace famc {
namespace {

TEST(SharedDataReadTest, WalkingCatPolygonsAreFanTriangulatedInFileOrder) {
  FAMC_REQUIRE_SHARED_SEQUENCE(cat, "walking-cat");
  auto anim = ReadAnimation(cat);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->frame_count, 35);
  EXPECT_EQ(anim->vertex_count, 1297);
  // 1175 quads, 59 triangles, 37 pentagons, 14 hexagons -> 2*1175 + 59 + 3*37 + 4*14 triangles.
  EXPECT_EQ(anim->triangles.size(), 2u * 1175 + 59 + 3 * 37 + 4 * 14);
  // mesh.01.obj's first face is "f 74/1 77/2 76/3 75/4".
  EXPECT_EQ(anim->triangles[0], (Triangle{73, 76, 75}));
  EXPECT_EQ(anim->triangles[1], (Triangle{73, 75, 74}));
  // Its first vertex line is "v -0.149075 50.835796 34.247711".
  EXPECT_EQ(anim->position(0, 0)[0], -0.149075f);
  EXPECT_EQ(anim->position(0, 0)[2], 34.247711f);
  EXPECT_EQ(anim->frame_names.front(), "mesh.01.obj");
  EXPECT_EQ(anim->frame_names.back(), "mesh.35.obj");
}

TEST(SharedDataReadTest, OpenFamcDanceOffFramesKeepFileOrder) {
  FAMC_REQUIRE_SHARED_SEQUENCE(dance, "openfamc-dance");
  auto anim = ReadAnimation(dance);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->frame_count, 11);
  EXPECT_EQ(anim->vertex_count, 1502);
  EXPECT_EQ(anim->triangles.size(), 3000u);
  // output0001.off's first vertex: "463.612529 97.929292 422.422768".
  EXPECT_EQ(anim->position(0, 0)[0], 463.612529f);
  EXPECT_EQ(anim->position(0, 0)[1], 97.929292f);
  EXPECT_EQ(anim->frame_names[1], "output0004.off");
}

TEST(SharedDataReadTest, AlembicBoneIsRejectedAsUnsupported) {
  FAMC_REQUIRE_SHARED_SEQUENCE(bone, "dem-bones-bone");
  auto anim = ReadAnimation(bone / "Bone_Anim.abc");
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kUnsupported);
  EXPECT_NE(anim.status().message().find("Alembic"), std::string::npos);
}

TEST(SharedDataReadTest, ChickenCrossingReadsInNaturalOrder) {
  FAMC_REQUIRE_SHARED_SEQUENCE(chicken, "chicken-crossing");
  auto anim = ReadAnimation(chicken);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  ASSERT_EQ(anim->frame_count, 400);
  EXPECT_EQ(anim->frame_names[1], "2.obj");
  EXPECT_EQ(anim->frame_names[9], "10.obj");
  EXPECT_EQ(anim->frame_names[399], "400.obj");
  EXPECT_TRUE(anim->Validate().ok());
}

}  // namespace
}  // namespace famc
