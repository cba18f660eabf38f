// Heatmap values and ranges without widgets: per-frame extraction, range policies, the inspected
// quantity, names, and the per-frame RMS curve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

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
  settings.range = RangePolicy::kGlobal;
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
  EXPECT_STREQ(RangePolicyName(RangePolicy::kRobust), "robust");
  EXPECT_EQ(HeatmapSettings{}.range, RangePolicy::kRobust);  // the default
  EXPECT_FALSE(HeatmapSettings{}.both_views);                // the original stays plain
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

// An outcome whose displacement map is 0.01 * (index + 1) for 999 values and one outlier of 100.
std::shared_ptr<EncodeOutcome> OutlierOutcome() {
  auto outcome = std::make_shared<EncodeOutcome>();
  outcome->maps.frame_count = 10;
  outcome->maps.vertex_count = 100;
  for (int i = 0; i < 1000; ++i) outcome->maps.displacement.push_back(0.01f * (i + 1));
  outcome->maps.displacement[500] = 100.0f;
  return outcome;
}

TEST(HeatmapValuesTest, RobustRangeEndsAtThe99thPercentileNotAtTheOutlier) {
  const auto outcome = OutlierOutcome();
  HeatmapSettings settings;  // robust by default
  const ScalarRange robust = HeatmapRange(*outcome, settings, 0);
  EXPECT_FLOAT_EQ(robust.min, 0.01f);
  // Rank round(0.99 * 999) = 989 of the sorted values 0.01 .. 9.99 without 5.01, plus 100.
  EXPECT_NEAR(robust.max, 9.91, 1e-4);
  settings.range = RangePolicy::kGlobal;
  EXPECT_FLOAT_EQ(HeatmapRange(*outcome, settings, 0).max, 100.0f);
  // About 1 % of the values lie above the robust range.
  const int64_t above = CountOutOfRange(outcome->maps.displacement, robust);
  EXPECT_GE(above, 9);
  EXPECT_LE(above, 11);
}

TEST(HeatmapValuesTest, SummarisedMapsGiveTheSameRangeAsAScanUnderEveryPolicy) {
  auto scanned = OutlierOutcome();
  scanned->maps.displacement[7] = std::nanf("");
  scanned->maps.local_sted.assign(1000, 0.0f);  // constant map: the range is widened
  scanned->maps.temporal_ted = scanned->maps.displacement;
  scanned->maps.temporal_ted[3] = -2.0f;
  auto summarised = std::make_shared<EncodeOutcome>(*scanned);
  SummariseMaps(*summarised);
  ASSERT_TRUE(summarised->map_summaries[0].valid);
  EXPECT_FLOAT_EQ(summarised->map_summaries[0].max, 100.0f);
  {  // the range is read from the summary, not from a scan
    EncodeOutcome altered = *summarised;
    altered.map_summaries[0].p99 = 5.0;
    EXPECT_EQ(HeatmapRange(altered, HeatmapSettings{}, 0).max, 5.0);
  }
  for (HeatmapQuantity quantity : {HeatmapQuantity::kDisplacement, HeatmapQuantity::kLocalSted,
                                   HeatmapQuantity::kTemporalError}) {
    for (RangePolicy policy : {RangePolicy::kRobust, RangePolicy::kGlobal, RangePolicy::kPerFrame,
                               RangePolicy::kSymmetric}) {
      for (bool log_scale : {false, true}) {
        HeatmapSettings settings{.quantity = quantity, .range = policy, .log_scale = log_scale};
        const ScalarRange expected = HeatmapRange(*scanned, settings, 3);
        const ScalarRange got = HeatmapRange(*summarised, settings, 3);
        EXPECT_EQ(got.min, expected.min) << HeatmapQuantityName(quantity) << " "
                                         << RangePolicyName(policy) << " log " << log_scale;
        EXPECT_EQ(got.max, expected.max) << HeatmapQuantityName(quantity) << " "
                                         << RangePolicyName(policy) << " log " << log_scale;
      }
    }
  }
}

TEST(HeatmapValuesTest, LogScaleRangeStartsAboveZero) {
  auto outcome = OutlierOutcome();
  outcome->maps.displacement[0] = 0.0f;  // a perfect vertex
  HeatmapSettings settings;
  settings.range = RangePolicy::kGlobal;
  settings.log_scale = true;
  const ScalarRange range = HeatmapRange(*outcome, settings, 0);
  EXPECT_GT(range.min, 0);
  EXPECT_GE(range.min, range.max * 1e-4);
  EXPECT_FLOAT_EQ(range.min, 0.02f);  // the smallest positive value
  EXPECT_FLOAT_EQ(range.max, 100.0f);
}

TEST(HeatmapValuesTest, ColourMapPositionIsLinearOrLogarithmicAndNanOutside) {
  const ScalarRange range{1, 100};
  EXPECT_DOUBLE_EQ(ColourMapPosition(1, range, false, false), 0.0);
  EXPECT_DOUBLE_EQ(ColourMapPosition(50.5, range, false, false), 0.5);
  EXPECT_DOUBLE_EQ(ColourMapPosition(50.5, range, false, true), 0.5);
  EXPECT_DOUBLE_EQ(ColourMapPosition(1, range, false, true), 1.0);
  EXPECT_NEAR(ColourMapPosition(10, range, true, false), 0.5, 1e-12);
  EXPECT_TRUE(std::isnan(ColourMapPosition(100.5, range, false, false)));
  EXPECT_TRUE(std::isnan(ColourMapPosition(0.5, range, true, false)));
  EXPECT_TRUE(std::isnan(ColourMapPosition(std::nan(""), range, false, false)));
}

TEST(HeatmapValuesTest, CountsValuesOutsideTheRangeAndNonFiniteOnes) {
  const std::vector<float> values = {-1, 0, 0.5f, 1, 2, std::nanf("")};
  EXPECT_EQ(CountOutOfRange(values, {0, 1}), 3);
  EXPECT_EQ(CountOutOfRange({}, {0, 1}), 0);
}

TEST(HeatmapValuesTest, QuantileIgnoresNonFiniteValues) {
  const std::vector<float> values = {5, 1, std::nanf(""), 3, HUGE_VALF, 2, 4};
  EXPECT_EQ(Quantile(values, 0.0), 1.0);
  EXPECT_EQ(Quantile(values, 0.5), 3.0);
  EXPECT_EQ(Quantile(values, 1.0), 5.0);
  EXPECT_EQ(Quantile({}, 0.5), 0.0);
}

// The reference: sort the finite values, take the value of rank round(q (n - 1)).
double SortedQuantile(std::vector<float> values, double q) {
  std::erase_if(values, [](float v) { return !std::isfinite(v); });
  std::sort(values.begin(), values.end());
  return values[static_cast<size_t>(q * static_cast<double>(values.size() - 1) + 0.5)];
}

TEST(HeatmapValuesTest, QuantileOfManyValuesIsExact) {
  // Large enough for the histogram passes (> 2^14 values), with the shapes that stress them: a
  // long tail, one far outlier that squeezes everything into the first bin, heavy ties, and
  // non-finite values scattered through.
  std::mt19937 random(7);
  std::exponential_distribution<float> tail(1000.0f);
  std::vector<std::vector<float>> cases(4);
  for (int i = 0; i < 300000; ++i) cases[0].push_back(tail(random));
  cases[1] = cases[0];
  cases[1][12345] = 1e9f;
  for (int i = 0; i < 300000; ++i) cases[2].push_back(static_cast<float>(i % 7));
  cases[3] = cases[0];
  for (size_t i = 0; i < cases[3].size(); i += 97) cases[3][i] = i % 2 ? std::nanf("") : -HUGE_VALF;
  for (size_t c = 0; c < cases.size(); ++c) {
    for (double q : {0.0, 0.01, 0.5, 0.9, 0.99, 0.999, 1.0}) {
      EXPECT_EQ(Quantile(cases[c], q), SortedQuantile(cases[c], q)) << "case " << c << " q " << q;
    }
  }
}

TEST(HeatmapValuesTest, ColourMapsFollowTheQuantityAndPolicy) {
  HeatmapSettings settings;
  EXPECT_EQ(ColourMapFor(settings), ColourMap::kSequential);
  settings.range = RangePolicy::kSymmetric;
  EXPECT_EQ(ColourMapFor(settings), ColourMap::kDiverging);
  settings.quantity = HeatmapQuantity::kClusterId;
  EXPECT_EQ(ColourMapFor(settings), ColourMap::kCategorical);
}

TEST(HeatmapValuesTest, WorstAndMedianFramesOfThePerFrameKg) {
  EncodeOutcome outcome;
  for (double kg : {0.0, 0.4, 0.1, HUGE_VAL, 0.3, 0.2}) outcome.frames.push_back({.kg = kg});
  const std::vector<double> kg = PerFrameKg(outcome);
  ASSERT_EQ(kg.size(), 6u);
  EXPECT_EQ(WorstFrame(kg), 1);   // the infinite frame is skipped
  EXPECT_EQ(MedianFrame(kg), 5);  // 0, 0.1, [0.2], 0.3, 0.4
  EXPECT_EQ(WorstFrame({}), -1);
  EXPECT_EQ(MedianFrame(std::vector<double>{std::nan("")}), -1);
  EXPECT_TRUE(PerFrameKg(EncodeOutcome{}).empty());
}

TEST(HeatmapValuesTest, ParsesQuantityAndPolicyNamesAndRejectsOthers) {
  EXPECT_EQ(ParseHeatmapQuantity("sted").value(), HeatmapQuantity::kLocalSted);
  EXPECT_EQ(ParseHeatmapQuantity("local_sted").value(), HeatmapQuantity::kLocalSted);
  EXPECT_EQ(ParseHeatmapQuantity("w0").value(), HeatmapQuantity::kOwnWeight);
  EXPECT_EQ(ParseHeatmapQuantity("cluster").value(), HeatmapQuantity::kClusterId);
  EXPECT_EQ(ParseRangePolicy("frame").value(), RangePolicy::kPerFrame);
  EXPECT_EQ(ParseRangePolicy("robust").value(), RangePolicy::kRobust);
  const auto bad = ParseHeatmapQuantity("rainbow");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("'rainbow'"), std::string::npos);
  EXPECT_FALSE(ParseRangePolicy("Global").ok());
}

}  // namespace
}  // namespace famc::widgets
