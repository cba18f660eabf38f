// RdChart: background sweeps give two Pareto fronts (rate up, KG down); the current point.
#include <QComboBox>
#include <QLabel>
#include <QLineSeries>
#include <QScatterSeries>
#include <QSignalSpy>
#include <QTest>
#include <QValueAxis>
#include <cmath>

#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/rd_chart.h"
#include "gui_test_support.h"

using famc::widgets::RdChart;

class RdChartTest : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<const famc::Animation> sphere_ =
      std::make_shared<const famc::Animation>(famc::testing::MakeRipplingSphere(12, 16, 8));

  static bool IsFront(const QList<QPointF>& points) {
    for (qsizetype i = 1; i < points.size(); ++i) {
      if (!(points[i].x() > points[i - 1].x() && points[i].y() < points[i - 1].y())) return false;
    }
    return !points.isEmpty();
  }

 private slots:
  void computesBothFronts() {
    RdChart chart;
    QSignalSpy computed(&chart, &RdChart::computed);
    chart.setOriginal(sphere_);
    QVERIFY(chart.compute(famc::EncoderOptions{}));
    QVERIFY(chart.isComputing());
    QTRY_COMPARE_WITH_TIMEOUT(computed.count(), 1, 120000);
    QVERIFY(IsFront(chart.currentFrontSeries()->points()));
    QVERIFY(IsFront(chart.originalFrontSeries()->points()));
    QVERIFY(chart.statusLabel()->text().contains("Pareto"));
  }

  void newerComputeReplacesRunningOne() {
    RdChart chart;
    QSignalSpy computed(&chart, &RdChart::computed);
    chart.setOriginal(sphere_);
    QVERIFY(chart.compute(famc::EncoderOptions{}));
    famc::EncoderOptions other;
    other.qw = 6;
    QVERIFY(chart.compute(other));
    QTRY_VERIFY_WITH_TIMEOUT(!chart.isComputing(), 120000);
    QCOMPARE(computed.count(), 1);  // only the newest request is plotted
  }

  void withoutOriginalNothingStarts() {
    RdChart chart;
    QVERIFY(!chart.compute(famc::EncoderOptions{}));
    QVERIFY(!chart.isComputing());
  }

  void stedAxisPlotsItsOwnFronts() {
    RdChart chart;
    QSignalSpy computed(&chart, &RdChart::computed);
    chart.setOriginal(sphere_);
    QVERIFY(chart.compute(famc::EncoderOptions{}));
    QTRY_COMPARE_WITH_TIMEOUT(computed.count(), 1, 120000);
    const QList<QPointF> kg_front = chart.currentFrontSeries()->points();
    chart.setCurrentPoint(1.0, 0.5, 0.02);
    chart.measureBox()->setCurrentIndex(1);  // as a user would
    QCOMPARE(chart.measure(), famc::widgets::RdMeasure::kSted);
    const QList<QPointF> sted_front = chart.currentFrontSeries()->points();
    QVERIFY(IsFront(sted_front));
    QVERIFY(IsFront(chart.originalFrontSeries()->points()));
    QVERIFY(sted_front != kg_front);
    QCOMPARE(chart.currentPointSeries()->points().first(), QPointF(1.0, 0.02));
    chart.setMeasure(famc::widgets::RdMeasure::kKg);
    QCOMPARE(chart.currentFrontSeries()->points(), kg_front);
    QCOMPARE(chart.currentPointSeries()->points().first(), QPointF(1.0, 0.5));
  }

  void axesEndOnRoundTicksAboveThePoints() {
    RdChart chart;
    chart.setCurrentPoint(0.7153, 0.161, 0.015);
    const QList<QAbstractAxis*> axes = chart.currentPointSeries()->attachedAxes();
    QCOMPARE(axes.size(), 2);
    for (QAbstractAxis* abstract : axes) {
      auto* axis = qobject_cast<QValueAxis*>(abstract);
      QVERIFY(axis != nullptr);
      const double value = axis->orientation() == Qt::Horizontal ? 0.7153 : 0.161;
      QVERIFY2(axis->max() >= value, qPrintable(QString::number(axis->max())));
      QCOMPARE(axis->min(), 0.0);
      QVERIFY(axis->tickCount() >= 2);
      // The step between ticks is 1, 2 or 5 times a power of ten (up to rounding).
      const double step = (axis->max() - axis->min()) / (axis->tickCount() - 1);
      const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
      const bool round = std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                         std::abs(mantissa - 2.5) < 1e-9 || std::abs(mantissa - 5) < 1e-9 ||
                         std::abs(mantissa - 10) < 1e-9;
      QVERIFY2(round, qPrintable(QString("tick step %1").arg(step)));
    }
  }

  void unknownStedHidesTheCurrentPointOnTheStedAxis() {
    RdChart chart;
    chart.setCurrentPoint(1.5, 0.3);
    chart.setMeasure(famc::widgets::RdMeasure::kSted);
    QVERIFY(chart.currentPointSeries()->points().isEmpty());
  }

  void marksTheCurrentPoint() {
    RdChart chart;
    chart.setCurrentPoint(1.5, 0.3);
    QCOMPARE(chart.currentPointSeries()->points().size(), 1);
    QCOMPARE(chart.currentPointSeries()->points().first(), QPointF(1.5, 0.3));
    chart.setCurrentPoint(2.0, 0.2);
    QCOMPARE(chart.currentPointSeries()->points().size(), 1);
  }

  void followsTheSessionsOriginalAndOutcome() {
    famc::widgets::InspectionSession session;
    RdChart chart;
    chart.setSession(&session);
    QVERIFY(!chart.compute(famc::EncoderOptions{}));  // nothing to sweep yet
    QVERIFY(session.setOriginal(sphere_).ok());
    auto outcome = famc::testing::SyntheticOutcome(sphere_);
    outcome->stats.bpfv_no_key = 1.25;
    outcome->measures.kg = 0.5;
    QVERIFY(session.setOutcome(outcome).ok());
    QCOMPARE(chart.currentPointSeries()->points().size(), 1);
    QCOMPARE(chart.currentPointSeries()->points().first(), QPointF(1.25, 0.5));
    QVERIFY(session.setOriginal(sphere_).ok());  // a new original clears the mark
    QVERIFY(chart.currentPointSeries()->points().isEmpty());
    QSignalSpy computed(&chart, &RdChart::computed);
    QVERIFY(chart.compute(famc::EncoderOptions{}));  // sweeps the session's original
    QVERIFY(computed.wait(120000));
    QVERIFY(chart.currentFrontSeries()->count() > 0);
  }
};

QTEST_MAIN(RdChartTest)
#include "rd_chart_test.moc"
