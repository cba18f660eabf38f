// Rate control: the chosen point never exceeds the target and is within 5% (KG) of the best point
// a denser rd sweep finds at that rate. Quality control: the chosen point's KG (or STED) never
// exceeds the target and its rate is within 10% of the lowest rate of the dense sweep reaching it.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

#include "famc/io.h"
#include "famc/rate_control.h"
#include "famc/rd_sweep.h"
#include "synthetic.h"
#include "test_data.h"

namespace famc {
namespace {

double BestKgAtOrUnder(const std::vector<RdPoint>& points, double rate) {
  double best = 1e300;
  for (const RdPoint& p : points)
    if (p.bpfv <= rate) best = std::min(best, p.kg);
  return best;
}

void CheckRateControl(const Animation& anim, double target) {
  Encoder encoder(std::make_shared<const Animation>(anim));
  // The reference: a denser sweep than rate control's starting grid.
  RdSweepOptions dense;
  dense.cluster_counts = {6, 12, 24};
  dense.search = RdSearch::kGrid;
  dense.qt_offsets = {2, 3, 4};
  dense.qw_values = {5, 6, 7};
  dense.qr_values = {5, 6, 7, 8, 9, 10, 11};
  dense.measure_sted = false;
  auto reference = RunRdSweep(encoder, dense);
  ASSERT_TRUE(reference.ok()) << reference.status().ToString();
  const double best = BestKgAtOrUnder(reference->points, target);
  ASSERT_LT(best, 1e300) << "the dense sweep has no point under " << target;

  RateControlOptions rc;
  rc.target_bpfv = target;
  rc.sweep.cluster_counts = {6, 24};
  rc.sweep.qr_values = {5, 7, 9, 11};
  auto chosen = EncodeAtTargetRate(encoder, rc);
  ASSERT_TRUE(chosen.ok()) << chosen.status().ToString();
  EXPECT_LE(chosen->encoded.stats.bpfv, target);
  EXPECT_LE(8.0 * chosen->encoded.bytes.size() / (double(anim.vertex_count) * anim.frame_count),
            target);
  EXPECT_LE(chosen->best.kg, 1.05 * best)
      << "rate control KG " << chosen->best.kg << " vs dense sweep " << best;
}

TEST(RateControl, NeverAboveTargetAndNearTheDenseSweepOnTheSample) {
  auto sample = ReadAnimation(testing::SampleInput());
  ASSERT_TRUE(sample.ok()) << sample.status().ToString();
  CheckRateControl(SubAnimation(*sample, 0, 30), 1.5);
}

TEST(RateControl, NeverAboveTargetAndNearTheDenseSweepOnCow) {
  FAMC_REQUIRE_SHARED_SEQUENCE(cow, "cow");
  auto anim = ReadAnimation(cow);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  CheckRateControl(SubAnimation(*anim, 0, 40), 2.5);
}

TEST(RdSweep, QuarterBitsAddLevelsBetweenTheWholeQr) {
  Encoder encoder(std::make_shared<const Animation>(testing::WavySheet(10, 20, true)));
  RdSweepOptions sweep;
  sweep.cluster_counts = {6};
  sweep.search = RdSearch::kGrid;
  sweep.qt_offsets = {2};
  sweep.qw_values = {6};
  sweep.qr_values = {12, 13};
  sweep.qr_quarters = {2};
  sweep.measure_sted = false;
  auto result = RunRdSweep(encoder, sweep);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  // qr 0, 12, 12.5, 13, 13.5.
  ASSERT_EQ(result->points.size(), 5u);
  std::map<double, const RdPoint*> by_bits;
  for (const RdPoint& p : result->points) {
    by_bits[p.options.qr + p.options.qr_quarters / 4.0] = &p;
  }
  ASSERT_EQ(by_bits.size(), 5u);
  ASSERT_TRUE(by_bits.count(12.5) && by_bits.count(13.5));
  EXPECT_GT(by_bits[12.5]->bytes, by_bits[12]->bytes);
  EXPECT_LT(by_bits[12.5]->bytes, by_bits[13]->bytes);
  EXPECT_LT(by_bits[12.5]->kg, by_bits[12]->kg);
}

// Rate control starts from famc rd's own search: its choice is never worse than the best point of
// that sweep (the joint search by default) under the target.
TEST(RateControl, StartsFromTheJointSearchOfFamcRd) {
  auto sample = ReadAnimation(testing::SampleInput());
  ASSERT_TRUE(sample.ok()) << sample.status().ToString();
  Encoder encoder(std::make_shared<const Animation>(*sample));
  RdSweepOptions sweep;
  sweep.cluster_counts = {6, 24};
  sweep.qr_values = {6, 8, 10};
  sweep.measure_sted = false;
  ASSERT_EQ(sweep.search, RdSearch::kJoint);
  auto front = RunRdSweep(encoder, sweep);
  ASSERT_TRUE(front.ok()) << front.status().ToString();
  for (double target : {1.5, 3.0}) {
    const double best = BestKgAtOrUnder(front->points, target);
    ASSERT_LT(best, 1e300) << "no joint-search point under " << target;
    RateControlOptions rc;
    rc.target_bpfv = target;
    rc.sweep = sweep;
    auto chosen = EncodeAtTargetRate(encoder, rc);
    ASSERT_TRUE(chosen.ok()) << chosen.status().ToString();
    EXPECT_LE(chosen->encoded.stats.bpfv, target);
    EXPECT_LE(chosen->best.kg, best) << "target " << target;
  }
}

TEST(RateControl, UnreachableTargetIsAClearError) {
  Encoder encoder(std::make_shared<const Animation>(testing::WavySheet()));
  RateControlOptions rc;
  rc.target_bpfv = 0.001;
  rc.sweep.cluster_counts = {4};
  rc.sweep.qr_values = {4};
  auto chosen = EncodeAtTargetRate(encoder, rc);
  ASSERT_FALSE(chosen.ok());
  EXPECT_NE(chosen.status().message().find("no parameters reach"), std::string::npos);
}

// The dense sweep's lowest whole-file rate whose measure is at or under `target`.
double LowestRateReaching(const std::vector<RdPoint>& points, QualityMeasure measure,
                          double target) {
  double lowest = 1e300;
  for (const RdPoint& p : points) {
    const double value = measure == QualityMeasure::kKg ? p.kg : p.sted;
    if (value <= target) lowest = std::min(lowest, p.bpfv);
  }
  return lowest;
}

void CheckQualityControl(const Animation& anim, QualityMeasure measure, double target) {
  Encoder encoder(std::make_shared<const Animation>(anim));
  RdSweepOptions dense;
  dense.cluster_counts = {6, 12, 24};
  dense.search = RdSearch::kGrid;
  dense.qt_offsets = {2, 3, 4};
  dense.qw_values = {5, 6, 7};
  dense.qr_values = {5, 6, 7, 8, 9, 10, 11};
  dense.measure_sted = measure == QualityMeasure::kSted;
  auto reference = RunRdSweep(encoder, dense);
  ASSERT_TRUE(reference.ok()) << reference.status().ToString();
  const double lowest = LowestRateReaching(reference->points, measure, target);
  ASSERT_LT(lowest, 1e300) << "the dense sweep reaches no point at " << target;

  QualityControlOptions qc;
  qc.measure = measure;
  qc.target = target;
  qc.sweep.cluster_counts = {6, 24};
  qc.sweep.qr_values = {5, 7, 9, 11};
  auto chosen = EncodeAtTargetQuality(encoder, qc);
  ASSERT_TRUE(chosen.ok()) << chosen.status().ToString();
  const double reached = measure == QualityMeasure::kKg ? chosen->best.kg : chosen->best.sted;
  EXPECT_LE(reached, target);
  EXPECT_EQ(chosen->encoded.stats.bytes, chosen->best.bytes);
  EXPECT_LE(chosen->best.bpfv, 1.10 * lowest)
      << "quality control rate " << chosen->best.bpfv << " vs dense sweep " << lowest;
}

TEST(QualityControl, TargetKgIsNeverExceededAndTheRateIsNearTheDenseSweepOnTheSample) {
  auto sample = ReadAnimation(testing::SampleInput());
  ASSERT_TRUE(sample.ok()) << sample.status().ToString();
  CheckQualityControl(SubAnimation(*sample, 0, 30), QualityMeasure::kKg, 0.5);
}

TEST(QualityControl, TargetStedIsNeverExceededOnTheSample) {
  auto sample = ReadAnimation(testing::SampleInput());
  ASSERT_TRUE(sample.ok()) << sample.status().ToString();
  const Animation part = SubAnimation(*sample, 0, 20);
  // A target between the sweep's extremes: the STED of a middle-quality encode.
  Encoder encoder(std::make_shared<const Animation>(part));
  EncoderOptions middle;
  middle.target_clusters = 12;
  middle.qr = 7;
  middle.qt = 9;
  auto point = EvaluateRdPoint(encoder, middle, true);
  ASSERT_TRUE(point.ok()) << point.status().ToString();
  CheckQualityControl(part, QualityMeasure::kSted, point->sted);
}

TEST(QualityControl, UnreachableTargetIsAClearError) {
  Encoder encoder(std::make_shared<const Animation>(testing::WavySheet()));
  QualityControlOptions qc;
  qc.target = 1e-9;
  qc.sweep.cluster_counts = {4};
  qc.sweep.qr_values = {4};
  auto chosen = EncodeAtTargetQuality(encoder, qc);
  ASSERT_FALSE(chosen.ok());
  EXPECT_EQ(chosen.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(chosen.status().message().find("no parameters reach KG"), std::string::npos);
}

TEST(QualityControl, RejectsATargetThatIsNotPositiveAndFinite) {
  Encoder encoder(std::make_shared<const Animation>(testing::WavySheet()));
  for (double target : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    QualityControlOptions qc;
    qc.measure = QualityMeasure::kSted;
    qc.target = target;
    auto chosen = EncodeAtTargetQuality(encoder, qc);
    ASSERT_FALSE(chosen.ok()) << target;
    EXPECT_EQ(chosen.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(chosen.status().message().find("target STED"), std::string::npos);
  }
}

}  // namespace
}  // namespace famc
