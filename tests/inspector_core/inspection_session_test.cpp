// InspectionSession: one signal per change, in the documented order, after the state is updated;
// refusals that leave the session as it was; the heatmap range per policy.
#include <gtest/gtest.h>

#include <QString>
#include <string>
#include <vector>

#include "core_test_support.h"
#include "famc/widgets/core/inspection_session.h"

namespace famc::widgets {
namespace {

// Records the session's signals, in order, as short names.
class SignalLog {
 public:
  explicit SignalLog(InspectionSession& session) {
    QObject::connect(&session, &InspectionSession::originalChanged, [this] { Add("original"); });
    QObject::connect(&session, &InspectionSession::decodedChanged, [this] { Add("decoded"); });
    QObject::connect(&session, &InspectionSession::outcomeChanged, [this] { Add("outcome"); });
    QObject::connect(&session, &InspectionSession::frameChanged, [this](int) { Add("frame"); });
    QObject::connect(&session, &InspectionSession::heatmapChanged, [this] { Add("heatmap"); });
    QObject::connect(&session, &InspectionSession::heatmapRangeChanged, [this] { Add("range"); });
    QObject::connect(&session, &InspectionSession::selectedVertexChanged,
                     [this](int) { Add("vertex"); });
  }
  std::vector<std::string> Take() { return std::exchange(names_, {}); }

 private:
  void Add(const char* name) { names_.push_back(name); }
  std::vector<std::string> names_;
};

using Names = std::vector<std::string>;

TEST(InspectionSessionTest, SetOriginalEmitsOriginalAndDecodedOnce) {
  InspectionSession session;
  SignalLog log(session);
  const auto strip = testing::MakeStrip();
  ASSERT_TRUE(session.setOriginal(strip, "/data/strip.pc2").ok());
  EXPECT_EQ(log.Take(), (Names{"original", "decoded"}));
  EXPECT_EQ(session.original(), strip);
  EXPECT_EQ(session.decoded(), strip);
  EXPECT_EQ(session.path(), QString("/data/strip.pc2"));
  EXPECT_FALSE(session.originalWasReloaded());
  EXPECT_FALSE(session.showsOutcome());
}

TEST(InspectionSessionTest, NewOriginalDropsOutcomeFrameAndSelection) {
  InspectionSession session;
  const auto strip = testing::MakeStrip();
  ASSERT_TRUE(session.setOriginal(strip).ok());
  ASSERT_TRUE(session.setOutcome(testing::MakeOutcome(strip)).ok());
  session.setFrame(2);
  session.setSelectedVertex(3);
  SignalLog log(session);
  // Subscribers see the whole new state whichever signal they handle.
  bool consistent = false;
  QObject::connect(&session, &InspectionSession::originalChanged, [&] {
    consistent = session.outcome() == nullptr && session.frame() == 0 &&
                 session.selectedVertex() == -1 && session.decoded() == session.original();
  });
  const auto other = testing::MakeStrip(8, 5);
  ASSERT_TRUE(session.setOriginal(other, "/data/other.pc2", /*reloaded=*/true).ok());
  EXPECT_TRUE(consistent);
  EXPECT_EQ(log.Take(), (Names{"original", "decoded", "outcome", "frame", "range", "vertex"}));
  EXPECT_TRUE(session.originalWasReloaded());
  EXPECT_EQ(session.heatmapRange(), ScalarRange{});
}

TEST(InspectionSessionTest, RejectsNullAndInvalidOriginals) {
  InspectionSession session;
  const auto strip = testing::MakeStrip();
  ASSERT_TRUE(session.setOriginal(strip).ok());
  SignalLog log(session);
  EXPECT_EQ(session.setOriginal(nullptr).code(), StatusCode::kInvalidArgument);
  Animation broken = *strip;
  broken.positions.resize(broken.positions.size() - 3);  // one vertex short in the last frame
  EXPECT_FALSE(session.setOriginal(std::make_shared<const Animation>(broken)).ok());
  EXPECT_TRUE(log.Take().empty());
  EXPECT_EQ(session.original(), strip);
}

TEST(InspectionSessionTest, OutcomeShowsItsDecodedAnimationBeforeOutcomeChanged) {
  InspectionSession session;
  const auto strip = testing::MakeStrip();
  ASSERT_TRUE(session.setOriginal(strip).ok());
  SignalLog log(session);
  const auto decoded = testing::MakeStrip();  // same size, another animation
  const auto outcome = testing::MakeOutcome(decoded);
  ASSERT_TRUE(session.setOutcome(outcome).ok());
  EXPECT_EQ(log.Take(), (Names{"decoded", "outcome", "range"}));
  EXPECT_EQ(session.decoded(), decoded);
  EXPECT_TRUE(session.showsOutcome());
  ASSERT_TRUE(session.setOutcome(outcome).ok());  // the same outcome again: nothing
  EXPECT_TRUE(log.Take().empty());
  ASSERT_TRUE(session.setOutcome(nullptr).ok());
  EXPECT_EQ(log.Take(), (Names{"decoded", "outcome", "range"}));
  EXPECT_EQ(session.decoded(), strip);
}

TEST(InspectionSessionTest, RejectsOutcomesThatDoNotFitTheOriginal) {
  InspectionSession session;
  const auto strip = testing::MakeStrip();
  EXPECT_EQ(session.setOutcome(testing::MakeOutcome(strip)).code(), StatusCode::kInvalidArgument);
  ASSERT_TRUE(session.setOriginal(strip).ok());
  SignalLog log(session);
  const Status wrong_size = session.setOutcome(testing::MakeOutcome(testing::MakeStrip(7, 4)));
  EXPECT_EQ(wrong_size.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(wrong_size.message().find("vertices"), std::string::npos);
  auto no_decoded = testing::MakeOutcome(strip);
  no_decoded->decoded = nullptr;
  EXPECT_EQ(session.setOutcome(no_decoded).code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(log.Take().empty());
  EXPECT_EQ(session.outcome(), nullptr);
}

TEST(InspectionSessionTest, SetDecodedKeepsTheOutcomeButDoesNotShowIt) {
  InspectionSession session;
  const auto strip = testing::MakeStrip();
  EXPECT_EQ(session.setDecoded(strip).code(), StatusCode::kInvalidArgument);  // no original
  ASSERT_TRUE(session.setOriginal(strip).ok());
  const auto outcome = testing::MakeOutcome(strip);
  ASSERT_TRUE(session.setOutcome(outcome).ok());
  SignalLog log(session);
  const auto decoded = testing::MakeStrip();
  ASSERT_TRUE(session.setDecoded(decoded).ok());
  EXPECT_EQ(log.Take(), (Names{"decoded"}));
  EXPECT_EQ(session.outcome(), outcome);
  EXPECT_FALSE(session.showsOutcome());
  const Status mismatch = session.setDecoded(testing::MakeStrip(9, 4));
  EXPECT_EQ(mismatch.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(mismatch.message().find("vertices"), std::string::npos);
  EXPECT_EQ(session.decoded(), decoded);
}

TEST(InspectionSessionTest, FrameIsClampedAndEmittedOncePerChange) {
  InspectionSession session;
  session.setFrame(3);  // no original: stays 0
  EXPECT_EQ(session.frame(), 0);
  ASSERT_TRUE(session.setOriginal(testing::MakeStrip(6, 4)).ok());
  SignalLog log(session);
  session.setFrame(2);
  session.setFrame(2);
  session.setFrame(99);
  EXPECT_EQ(session.frame(), 3);
  session.setFrame(-5);
  EXPECT_EQ(session.frame(), 0);
  EXPECT_EQ(log.Take(), (Names{"frame", "frame", "frame"}));
}

TEST(InspectionSessionTest, GlobalRangeIgnoresTheFramePerFrameRangeFollowsIt) {
  InspectionSession session;
  const auto strip = testing::MakeStrip(6, 4);
  ASSERT_TRUE(session.setOriginal(strip).ok());
  ASSERT_TRUE(session.setOutcome(testing::MakeOutcome(strip)).ok());
  HeatmapSettings settings;
  settings.quantity = HeatmapQuantity::kDisplacement;
  session.setHeatmap(settings);
  EXPECT_EQ(session.heatmapRange(), (ScalarRange{1, 24}));  // (v + 1) * (f + 1) over all frames
  SignalLog log(session);
  session.setFrame(1);
  EXPECT_EQ(log.Take(), (Names{"frame"}));
  settings.range = RangePolicy::kPerFrame;
  session.setHeatmap(settings);
  EXPECT_EQ(log.Take(), (Names{"heatmap", "range"}));
  EXPECT_EQ(session.heatmapRange(), (ScalarRange{2, 12}));
  session.setFrame(2);
  EXPECT_EQ(log.Take(), (Names{"frame", "range"}));
  EXPECT_EQ(session.heatmapRange(), (ScalarRange{3, 18}));
  session.setHeatmap(settings);  // unchanged: nothing
  EXPECT_TRUE(log.Take().empty());
}

TEST(InspectionSessionTest, WithoutAHeatmapTheDisplacementIsInspected) {
  InspectionSession session;
  const auto strip = testing::MakeStrip(6, 4);
  ASSERT_TRUE(session.setOriginal(strip).ok());
  EXPECT_TRUE(session.inspectedValues().empty());  // no outcome yet
  const auto outcome = testing::MakeOutcome(strip);
  ASSERT_TRUE(session.setOutcome(outcome).ok());
  session.setFrame(1);
  ASSERT_EQ(session.heatmap().quantity, HeatmapQuantity::kNone);
  EXPECT_EQ(session.inspectedValues(), HeatmapValues(*outcome, HeatmapQuantity::kDisplacement, 1));
  EXPECT_EQ(session.heatmapRange(), (ScalarRange{1, 24}));
  HeatmapSettings sted;
  sted.quantity = HeatmapQuantity::kLocalSted;
  session.setHeatmap(sted);
  EXPECT_LT(session.heatmapRange().min, 0.25);  // constant 0.25, widened
  EXPECT_GT(session.heatmapRange().max, 0.25);
}

TEST(InspectionSessionTest, SelectionOutsideTheOriginalIsNone) {
  InspectionSession session;
  session.setSelectedVertex(2);
  EXPECT_EQ(session.selectedVertex(), -1);  // no original
  ASSERT_TRUE(session.setOriginal(testing::MakeStrip(6, 4)).ok());
  SignalLog log(session);
  session.setSelectedVertex(5);
  session.setSelectedVertex(5);
  session.setSelectedVertex(6);
  EXPECT_EQ(session.selectedVertex(), -1);
  EXPECT_EQ(log.Take(), (Names{"vertex", "vertex"}));
}

}  // namespace
}  // namespace famc::widgets
