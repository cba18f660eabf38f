// Screenshot names and sidecars without widgets: view names, the sidecar path, the name tokens
// and the JSON recorded beside an image.
#include <gtest/gtest.h>

#include <QJsonArray>

#include "core_test_support.h"
#include "famc/widgets/core/screenshot_sidecar.h"

namespace famc::widgets {
namespace {

TEST(ScreenshotSidecarTest, SidecarPathReplacesTheExtension) {
  EXPECT_EQ(SidecarPath("/tmp/a.png"), QString("/tmp/a.json"));
  EXPECT_EQ(SidecarPath("/tmp/b"), QString("/tmp/b.json"));
  EXPECT_EQ(SidecarPath("/tmp/c.d/e.PNG"), QString("/tmp/c.d/e.json"));
}

TEST(ScreenshotSidecarTest, ParsesViewNames) {
  EXPECT_EQ(ParseScreenshotViews("decoded").value(), ScreenshotViews::kDecoded);
  EXPECT_EQ(ParseScreenshotViews("both").value(), ScreenshotViews::kBoth);
  EXPECT_EQ(ScreenshotViewsName(ScreenshotViews::kOriginal), QString("original"));
  const auto bad = ParseScreenshotViews("left");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("left"), std::string::npos);
}

TEST(ScreenshotSidecarTest, ExpandsNameTokens) {
  ScreenshotContext context;
  context.input = "/data/cow/cow.pc2";
  context.frame = 7;
  context.views = ScreenshotViews::kOriginal;
  context.scale = 4;
  context.heatmap.quantity = HeatmapQuantity::kLocalSted;
  const auto name =
      ExpandScreenshotName("{input}-{frame}-{views}-{scale}x-{heatmap}-q{qr}", context);
  ASSERT_TRUE(name.ok());
  EXPECT_EQ(*name, QString("cow-0007-original-4x-local_sted-q-"));
  EXPECT_EQ(ExpandScreenshotName("no tokens.png", context).value(), QString("no tokens.png"));
  const auto date = ExpandScreenshotName("{date}", context);
  ASSERT_TRUE(date.ok());
  EXPECT_EQ(date->size(), 15);  // yyyyMMdd-HHmmss
}

TEST(ScreenshotSidecarTest, NameTokensOfAnEncode) {
  const auto outcome = testing::MakeOutcome(testing::MakeStrip());
  outcome->options.qr = 9;
  outcome->options.improvements = Improvements::None();
  ScreenshotContext context;
  context.outcome = outcome.get();
  EXPECT_EQ(ExpandScreenshotName("{input}_q{qr}_{clusters}_{mode}", context).value(),
            QString("animation_q9_2_original"));
}

TEST(ScreenshotSidecarTest, RejectsUnknownOrUnclosedTokens) {
  const ScreenshotContext context;
  const auto unknown = ExpandScreenshotName("shot_{colour}.png", context);
  EXPECT_EQ(unknown.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(unknown.status().message().find("{colour}"), std::string::npos);
  EXPECT_EQ(ExpandScreenshotName("shot_{frame.png", context).status().code(),
            StatusCode::kInvalidArgument);
}

TEST(ScreenshotSidecarTest, SidecarRecordsFrameCameraHeatmapAndMeasures) {
  const auto outcome = testing::MakeOutcome(testing::MakeStrip());
  outcome->options.qt = 11;
  outcome->measures.kg = 0.125;
  outcome->stats.bytes = 4321;
  ScreenshotContext context;
  context.input = "/data/strip.pc2";
  context.frame = 3;
  context.scale = 2;
  Viewpoint camera;
  camera.position = {1, 2, 3};
  camera.view_angle = 42;
  context.camera = camera;
  context.outcome = outcome.get();
  context.heatmap.quantity = HeatmapQuantity::kDisplacement;
  context.heatmap.range = RangePolicy::kPerFrame;
  context.colour_range = {0.5, 2.5};
  const QJsonObject json = ScreenshotSidecar(context);
  EXPECT_EQ(json["input"].toString(), QString("/data/strip.pc2"));
  EXPECT_EQ(json["frame"].toInt(), 3);
  EXPECT_EQ(json["scale"].toInt(), 2);
  EXPECT_EQ(json["views"].toString(), QString("both"));
  const QJsonObject cam = json["camera"].toObject();
  EXPECT_EQ(cam["position"].toArray()[2].toDouble(), 3.0);
  EXPECT_EQ(cam["view_angle_deg"].toDouble(), 42.0);
  EXPECT_FALSE(cam["parallel_projection"].toBool());
  const QJsonObject heatmap = json["heatmap"].toObject();
  EXPECT_EQ(heatmap["quantity"].toString(), QString("displacement"));
  EXPECT_EQ(heatmap["range_policy"].toString(), QString("per_frame"));
  EXPECT_EQ(heatmap["colour_range"].toArray()[1].toDouble(), 2.5);
  EXPECT_EQ(json["parameters"].toObject()["qt"].toInt(), 11);
  EXPECT_EQ(json["measures"].toObject()["kg_percent"].toDouble(), 0.125);
  EXPECT_EQ(json["measures"].toObject()["bytes"].toDouble(), 4321.0);
}

TEST(ScreenshotSidecarTest, SidecarWithoutEncodeOrHeatmapLeavesThemOut) {
  const QJsonObject json = ScreenshotSidecar(ScreenshotContext{});
  EXPECT_FALSE(json.contains("parameters"));
  EXPECT_FALSE(json.contains("measures"));
  EXPECT_TRUE(json["camera"].toObject().isEmpty());
  EXPECT_FALSE(json["heatmap"].toObject().contains("colour_range"));
  EXPECT_EQ(json["heatmap"].toObject()["quantity"].toString(), QString("none"));
}

}  // namespace
}  // namespace famc::widgets
