#include <gtest/gtest.h>

#include <string>

#include "famc/io.h"
#include "test_data.h"

namespace famc {
namespace {

std::filesystem::path Fixture(const std::string& name) {
  return ::famc::testing::FixturesDir() / "io" / name;
}

TEST(WrlReadTest, ReadsInterpolatorKeysAsFrames) {
  auto anim = ReadAnimation(Fixture("two_keys.wrl"));
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->frame_count, 2);
  EXPECT_EQ(anim->vertex_count, 5);
  EXPECT_EQ(anim->position(1, 0)[2], 1.0f);
  EXPECT_EQ(anim->position(1, 4)[2], 3.0f);
  EXPECT_EQ(anim->position(0, 4)[0], 2.0f);
}

TEST(WrlReadTest, FacesEndAtMinusOneAndAreFanTriangulated) {
  auto anim = ReadAnimation(Fixture("two_keys.wrl"));
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  ASSERT_EQ(anim->triangles.size(), 3u);
  EXPECT_EQ(anim->triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(anim->triangles[1], (Triangle{0, 2, 3}));
  EXPECT_EQ(anim->triangles[2], (Triangle{1, 4, 2}));
}

TEST(WrlReadTest, FrameRateComesFromCycleInterval) {
  auto anim = ReadAnimation(Fixture("two_keys.wrl"));
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_DOUBLE_EQ(anim->frame_rate, 2.0);  // (2 keys - 1) / 0.5 s
}

TEST(WrlReadTest, FrameRateOptionOverridesTheFile) {
  ReadOptions options;
  options.frame_rate = 30;
  auto anim = ReadAnimation(Fixture("two_keys.wrl"), options);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_DOUBLE_EQ(anim->frame_rate, 30.0);
}

TEST(WrlReadTest, WithoutInterpolatorIsOneFrameAndLastFaceNeedsNoTerminator) {
  auto anim = ReadAnimation(Fixture("static.wrl"));
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->frame_count, 1);
  ASSERT_EQ(anim->triangles.size(), 1u);
  EXPECT_EQ(anim->triangles[0], (Triangle{0, 1, 2}));
}

TEST(WrlReadTest, IndexOutOfRangeNamesFileAndLine) {
  auto anim = ReadAnimation(Fixture("bad_index.wrl"));
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kParseError);
  EXPECT_NE(anim.status().message().find("bad_index.wrl:6"), std::string::npos)
      << anim.status().ToString();
  EXPECT_NE(anim.status().message().find("coordIndex 7"), std::string::npos);
}

TEST(WrlReadTest, KeyValueSizeMismatchIsAnError) {
  auto anim = ReadAnimation(Fixture("short_keyvalue.wrl"));
  ASSERT_FALSE(anim.ok());
  EXPECT_EQ(anim.status().code(), StatusCode::kParseError);
  EXPECT_NE(anim.status().message().find("short_keyvalue.wrl:10"), std::string::npos)
      << anim.status().ToString();
  EXPECT_NE(anim.status().message().find("expected 3 keys"), std::string::npos);
}

TEST(WrlReadTest, EagleHasReferenceCounts) {
  FAMC_REQUIRE_SHARED_SEQUENCE(eagle, "eagle");
  auto anim = ReadAnimation(eagle / "eagle.wrl");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->vertex_count, 636);
  EXPECT_EQ(anim->triangles.size(), 792u);
  EXPECT_EQ(anim->frame_count, 31);
  int32_t components = 0;
  ConnectedComponents(anim->vertex_count, anim->triangles, &components);
  EXPECT_EQ(components, 15);
  EXPECT_NEAR(BoundingBoxDiagonal(*anim), 309.3, 0.05);
  // The file's first Coordinate point is 11.705269 -73.374252 8.399692, and key 0 equals it.
  EXPECT_EQ(anim->position(0, 0)[0], 11.705269f);
  EXPECT_EQ(anim->position(0, 0)[1], -73.374252f);
}

}  // namespace
}  // namespace famc
