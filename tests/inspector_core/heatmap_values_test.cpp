// Heatmap values and ranges without widgets: per-frame extraction, range policies, the inspected
// quantity, names, and the per-frame RMS curve.
#include <gtest/gtest.h>

#include <cmath>

#include "core_test_support.h"
#include "famc/metrics.h"
#include "famc/widgets/core/heatmap_values.h"

namespace famc::widgets {
namespace {

TEST(HeatmapValuesTest, ValuesFollowTheFrame) {
  const auto outcome = testing::MakeOutcome(testing::MakeStrip(6, 4));
  const auto f0 = HeatmapValues(*outcome, HeatmapQuantity::kDisplacement, 0);
  const auto f1 = HeatmapValues(*outcome, HeatmapQuantity::kDisplacement, 1);
  ASSERT_EQ(f0.size(), 6u);
  EXPECT_EQ(f1[5], 2.0f * f0[5]);
  EXPECT_EQ(HeatmapValues(*outcome, HeatmapQuantity::kDisplacement, 99),
            HeatmapValues(*outcome, HeatmapQuantity::kDisplacement, 3));  // clamped
  EXPECT_TRUE(HeatmapValues(*outcome, HeatmapQuantity::kNone, 0).empty());
  EXPECT_EQ(HeatmapValues(*outcome, HeatmapQuantity::kOwnWeight, 2)[4], 0.5f);
  EXPECT_EQ(HeatmapValues(*outcome, HeatmapQuantity::kClusterId, 0)[5], 1.0f);
}

TEST(HeatmapValuesTest, RangePolicies) {
  const auto outcome = testing::MakeOutcome(testing::MakeStrip(6, 4));
  HeatmapSettings settings;
  settings.quantity = HeatmapQuantity::kDisplacement;
  const ScalarRange global = HeatmapRange(*outcome, settings, 0);
  settings.range = RangePolicy::kPerFrame;
  const ScalarRange frame0 = HeatmapRange(*outcome, settings, 0);
  EXPECT_GT(global.max, frame0.max);  // the last frame has 4x the error of frame 0
  EXPECT_EQ(global.max, 4 * frame0.max);
  settings.range = RangePolicy::kSymmetric;
  const ScalarRange symmetric = HeatmapRange(*outcome, settings, 0);
  EXPECT_EQ(symmetric.min, -symmetric.max);
  EXPECT_EQ(symmetric.max, global.max);
  settings.range = RangePolicy::kFixed;
  settings.fixed_min = 0.5;
  settings.fixed_max = 0.2;  // swapped bounds are put in order
  EXPECT_EQ(HeatmapRange(*outcome, settings, 0), (ScalarRange{0.2, 0.5}));
}

TEST(HeatmapValuesTest, ConstantValuesGiveANonEmptyRange) {
  const auto outcome = testing::MakeOutcome(testing::MakeStrip(6, 4));
  HeatmapSettings settings;
  settings.quantity = HeatmapQuantity::kLocalSted;  // 0.25 everywhere
  const ScalarRange range = HeatmapRange(*outcome, settings, 0);
  EXPECT_LT(range.min, 0.25);
  EXPECT_GT(range.max, 0.25);
}

TEST(HeatmapValuesTest, ClusterIdsUseOneSlotPerCluster) {
  const auto outcome = testing::MakeOutcome(testing::MakeStrip(6, 4));
  HeatmapSettings settings;
  settings.quantity = HeatmapQuantity::kClusterId;
  settings.range = RangePolicy::kFixed;  // ignored for ids
  EXPECT_EQ(HeatmapRange(*outcome, settings, 0), (ScalarRange{-0.5, 1.5}));
}

TEST(HeatmapValuesTest, MissingMapsGiveNoValuesAndTheUnitRange) {
  EncodeOutcome empty;
  EXPECT_TRUE(HeatmapValues(empty, HeatmapQuantity::kDisplacement, 0).empty());
  HeatmapSettings settings;
  settings.quantity = HeatmapQuantity::kTemporalError;
  EXPECT_EQ(HeatmapRange(empty, settings, 0), (ScalarRange{0, 1}));
}

TEST(HeatmapValuesTest, InspectedQuantityAndFrameDependence) {
  HeatmapSettings settings;
  EXPECT_EQ(InspectedQuantity(settings), HeatmapQuantity::kDisplacement);
  settings.quantity = HeatmapQuantity::kOwnWeight;
  EXPECT_EQ(InspectedQuantity(settings), HeatmapQuantity::kOwnWeight);
  settings.range = RangePolicy::kPerFrame;
  EXPECT_FALSE(RangeFollowsFrame(settings));  // w0 is the same in every frame
  settings.quantity = HeatmapQuantity::kTemporalError;
  EXPECT_TRUE(RangeFollowsFrame(settings));
  settings.range = RangePolicy::kGlobal;
  EXPECT_FALSE(RangeFollowsFrame(settings));
}

TEST(HeatmapValuesTest, NamesAndTitles) {
  EXPECT_STREQ(HeatmapQuantityName(HeatmapQuantity::kLocalSted), "local_sted");
  EXPECT_STREQ(HeatmapQuantityName(HeatmapQuantity::kNone), "none");
  EXPECT_STREQ(RangePolicyName(RangePolicy::kPerFrame), "per_frame");
  EXPECT_STREQ(RangePolicyName(RangePolicy::kGlobal), "global");
  EXPECT_TRUE(HeatmapTitle(HeatmapQuantity::kDisplacement).contains("Displacement"));
  EXPECT_TRUE(HeatmapTitle(HeatmapQuantity::kNone).isEmpty());
}

TEST(HeatmapValuesTest, PerFrameRmsOfTheDisplacementMap) {
  VertexErrorMaps maps;
  maps.frame_count = 2;
  maps.vertex_count = 2;
  maps.displacement = {3, 4, 0, 0};
  const std::vector<double> rms = PerFrameRmsDisplacement(maps);
  ASSERT_EQ(rms.size(), 2u);
  EXPECT_LT(std::abs(rms[0] - std::sqrt(12.5)), 1e-9);
  EXPECT_EQ(rms[1], 0.0);
  maps.displacement.resize(3);  // inconsistent: no curve rather than a bad read
  EXPECT_TRUE(PerFrameRmsDisplacement(maps).empty());
}

}  // namespace
}  // namespace famc::widgets
