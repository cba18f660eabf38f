// ErrorHistogram: binning over the colour range, under/overflow, NaN, tooltips, and the painted
// bars (height follows the count, colours follow the heatmap map).
#include <QImage>
#include <QTest>
#include <cmath>
#include <limits>
#include <vector>

#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/error_histogram.h"
#include "famc/widgets/heatmap.h"
#include "gui_test_support.h"

using famc::widgets::ErrorHistogram;
using famc::widgets::HeatmapColour;
using famc::widgets::ScalarRange;

namespace {

int64_t Sum(const std::vector<int64_t>& counts) {
  int64_t sum = 0;
  for (const int64_t c : counts) sum += c;
  return sum;
}

// Pixels of `image` inside `slot` that are not the widget's background colour.
long ColouredPixels(const QImage& image, const QRect& slot, QColor background) {
  return famc::testing::CountPixelsUnlike(image.copy(slot), background, 10);
}

}  // namespace

class ErrorHistogramTest : public QObject {
  Q_OBJECT

 private slots:
  void defaultsToThirtyTwoEmptyBins() {
    ErrorHistogram histogram;
    QCOMPARE(histogram.binCount(), ErrorHistogram::kDefaultBinCount);
    QCOMPARE(Sum(histogram.binCounts()), int64_t{0});
    QCOMPARE(histogram.underflow(), int64_t{0});
    QCOMPARE(histogram.overflow(), int64_t{0});
  }

  void countsSumToTheNumberOfValues() {
    ErrorHistogram histogram;
    std::vector<float> values;
    for (int i = 0; i < 1000; ++i) values.push_back(std::sin(0.37f * i) * 1.5f);
    histogram.setValues(values, {-1.0, 1.0});
    QCOMPARE(Sum(histogram.binCounts()) + histogram.underflow() + histogram.overflow(),
             int64_t{1000});
    QCOMPARE(histogram.valueCount(), int64_t{1000});
    QVERIFY(histogram.underflow() > 0);
    QVERIFY(histogram.overflow() > 0);
  }

  void knownValuesLandInTheRightBin() {
    ErrorHistogram histogram;
    histogram.setBinCount(4);
    const std::vector<float> values = {0.0f, 0.1f, 0.3f, 0.3f, 0.6f, 0.9f, 1.0f};
    histogram.setValues(values, {0.0, 1.0});
    const std::vector<int64_t> expected = {2, 2, 1, 2};  // 1.0 (the max) is in the last bin
    QCOMPARE(histogram.binCounts(), expected);
  }

  void binsSpanTheGivenRange() {
    ErrorHistogram histogram;
    histogram.setBinCount(10);
    const std::vector<float> values = {2.05f, 2.95f};
    histogram.setValues(values, {2.0, 3.0});
    QCOMPARE(histogram.binCounts().front(), int64_t{1});
    QCOMPARE(histogram.binCounts().back(), int64_t{1});
    QCOMPARE(histogram.range().min, 2.0);
    QCOMPARE(histogram.range().max, 3.0);
  }

  void outOfRangeValuesGoToUnderAndOverflow() {
    ErrorHistogram histogram;
    const float inf = std::numeric_limits<float>::infinity();
    const std::vector<float> values = {-0.5f, -inf, 0.5f, 1.5f, 2.0f, inf};
    histogram.setValues(values, {0.0, 1.0});
    QCOMPARE(histogram.underflow(), int64_t{2});
    QCOMPARE(histogram.overflow(), int64_t{3});
    QCOMPARE(Sum(histogram.binCounts()), int64_t{1});
  }

  void nanIsIgnored() {
    ErrorHistogram histogram;
    const std::vector<float> values = {0.5f, std::nanf("")};
    histogram.setValues(values, {0.0, 1.0});
    QCOMPARE(histogram.ignored(), int64_t{1});
    QCOMPARE(Sum(histogram.binCounts()), int64_t{1});
  }

  void emptyRangeIsWidened() {
    ErrorHistogram histogram;
    const std::vector<float> values = {3.0f, 3.0f};
    histogram.setValues(values, {3.0, 3.0});
    QVERIFY(histogram.range().min < histogram.range().max);
    QCOMPARE(Sum(histogram.binCounts()), int64_t{2});
    histogram.setValues(values, {std::nan(""), 1.0});
    QCOMPARE(histogram.range().min, 0.0);
    QCOMPARE(histogram.range().max, 1.0);
  }

  void setBinCountRebinsTheValues() {
    ErrorHistogram histogram;
    const std::vector<float> values = {0.1f, 0.6f, 0.7f};
    histogram.setValues(values, {0.0, 1.0});
    histogram.setBinCount(2);
    const std::vector<int64_t> expected = {1, 2};
    QCOMPARE(histogram.binCounts(), expected);
    histogram.setBinCount(0);  // clamped to one bin
    QCOMPARE(histogram.binCount(), 1);
    QCOMPARE(histogram.binCounts().front(), int64_t{3});
  }

  void clearDropsTheCounts() {
    ErrorHistogram histogram;
    const std::vector<float> values = {0.1f, 5.0f};
    histogram.setValues(values, {0.0, 1.0});
    histogram.clear();
    QCOMPARE(Sum(histogram.binCounts()) + histogram.overflow(), int64_t{0});
  }

  void tooltipNamesTheIntervalAndCount() {
    ErrorHistogram histogram;
    histogram.resize(400, 160);
    histogram.setBinCount(4);
    const std::vector<float> values = {0.3f, 0.3f, 0.4f, 7.0f};
    histogram.setValues(values, {0.0, 1.0});
    const QString bin = histogram.toolTipAt(histogram.binSlot(1).center());
    QVERIFY2(bin.contains("3 values") && bin.contains("0.25") && bin.contains("0.5"),
             qPrintable(bin));
    const QString over = histogram.toolTipAt(histogram.overflowSlot().center());
    QVERIFY2(over.contains("1 values"), qPrintable(over));
    QVERIFY(histogram.toolTipAt(QPoint(1, 1)).isEmpty());
  }

  void slotsAreOrderedAndDisjoint() {
    ErrorHistogram histogram;
    histogram.resize(400, 160);
    QVERIFY(histogram.underflowSlot().right() < histogram.binSlot(0).left());
    for (int i = 1; i < histogram.binCount(); ++i) {
      QVERIFY(histogram.binSlot(i - 1).right() < histogram.binSlot(i).left());
    }
    QVERIFY(histogram.binSlot(histogram.binCount() - 1).right() < histogram.overflowSlot().left());
    QVERIFY(histogram.binSlot(-1).isNull());
  }

  void tallBinPaintsMoreColouredPixels() {
    ErrorHistogram histogram;
    histogram.resize(400, 160);
    histogram.setBinCount(8);
    std::vector<float> values(40, 0.1f);   // bin 0: 40
    values.insert(values.end(), 5, 0.9f);  // bin 7: 5
    histogram.setValues(values, {0.0, 1.0});
    const QImage image = histogram.grab().toImage();
    const QColor background = histogram.palette().base().color();
    const long tall = ColouredPixels(image, histogram.binSlot(0), background);
    const long short_bin = ColouredPixels(image, histogram.binSlot(7), background);
    const long empty = ColouredPixels(image, histogram.binSlot(3), background);
    QVERIFY2(tall > 4 * short_bin, qPrintable(QString("%1 vs %2").arg(tall).arg(short_bin)));
    QVERIFY(short_bin > 0);
    QCOMPARE(empty, 0L);
  }

  void binsUseTheHeatmapColours() {
    ErrorHistogram histogram;
    histogram.resize(400, 160);
    histogram.setBinCount(4);
    const std::vector<float> values = {0.1f, 0.9f};
    histogram.setValues(values, {0.0, 1.0});
    const QImage image = histogram.grab().toImage();
    const auto bottom_centre = [&](const QRect& slot) {
      return image.pixelColor(slot.center().x(), slot.bottom() - 2);
    };
    const QColor low = bottom_centre(histogram.binSlot(0));
    const QColor high = bottom_centre(histogram.binSlot(3));
    QVERIFY(famc::testing::MaxChannelDifference(low.rgb(), HeatmapColour(0.125).rgb()) <= 2);
    QVERIFY(famc::testing::MaxChannelDifference(high.rgb(), HeatmapColour(0.875).rgb()) <= 2);
    QVERIFY(low.blue() > low.red());
    QVERIFY(high.red() > high.blue());
    histogram.setReversed(true);
    const QImage reversed = histogram.grab().toImage();
    const QRect slot = histogram.binSlot(0);
    const QColor reversed_low = reversed.pixelColor(slot.center().x(), slot.bottom() - 2);
    QVERIFY(reversed_low.red() > reversed_low.blue());
  }

  void followsTheSessionsValuesRangeAndFrame() {
    using famc::widgets::InspectionSession;
    const auto sphere = famc::testing::Shared(famc::testing::MakeRipplingSphere(8, 12, 4));
    InspectionSession session;
    QVERIFY(session.setOriginal(sphere).ok());
    ErrorHistogram histogram;
    histogram.setSession(&session);
    QCOMPARE(histogram.valueCount(), int64_t{0});  // no outcome yet
    QVERIFY(session.setOutcome(famc::testing::SyntheticOutcome(sphere)).ok());
    QCOMPARE(histogram.valueCount(), int64_t{sphere->vertex_count});
    QVERIFY(histogram.range().max == session.heatmapRange().max);  // displacement, all frames
    const std::vector<int64_t> frame0 = histogram.binCounts();
    session.setFrame(3);  // the error is 4x frame 0's: the counts move up the range
    QVERIFY(histogram.binCounts() != frame0);
    QCOMPARE(histogram.underflow() + histogram.overflow(), int64_t{0});
    famc::widgets::HeatmapSettings ids;
    ids.quantity = famc::widgets::HeatmapQuantity::kClusterId;
    session.setHeatmap(ids);
    QCOMPARE(histogram.range().min, -0.5);
    QCOMPARE(histogram.range().max, 1.5);
    famc::Animation other = *sphere;
    QVERIFY(session.setDecoded(famc::testing::Shared(other)).ok());  // not the outcome's
    QCOMPARE(histogram.valueCount(), int64_t{0});
  }

  void heatmapColourRunsBlueToRed() {
    QCOMPARE(HeatmapColour(0.0), QColor::fromHsvF(0.667f, 1.0f, 1.0f));
    QCOMPARE(HeatmapColour(1.0), QColor::fromHsvF(0.0f, 1.0f, 1.0f));
    QCOMPARE(HeatmapColour(-3.0), HeatmapColour(0.0));  // clamped
    QCOMPARE(HeatmapColour(0.0, true), HeatmapColour(1.0));
  }
};

QTEST_MAIN(ErrorHistogramTest)
#include "error_histogram_test.moc"
