// TimelineWidget: ±10 / Home / End steps, play modes, speed and fps, the error curve strip
// (mapping, seeking, painting) and the keys the timeline handles when it has focus.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <cmath>
#include <limits>
#include <vector>

#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/error_curve_strip.h"
#include "famc/widgets/timeline_widget.h"
#include "gui_test_support.h"

using famc::widgets::ErrorCurveStrip;
using famc::widgets::PlaybackMode;
using famc::widgets::TimelineWidget;

namespace {
constexpr int kFrames = 25;

// Calls advance() `ticks` times and returns the frame after each tick.
std::vector<int> Advance(TimelineWidget& timeline, int ticks) {
  std::vector<int> frames;
  for (int i = 0; i < ticks; ++i) {
    timeline.advance();
    frames.push_back(timeline.frame());
  }
  return frames;
}

std::vector<float> Ramp(int count) {
  std::vector<float> values;
  for (int i = 0; i < count; ++i) values.push_back(0.1f * i);
  return values;
}

void SendMouse(QWidget* widget, QEvent::Type type, int x, Qt::MouseButtons buttons) {
  const QPointF local(x, widget->height() / 2);
  QMouseEvent event(type, local, widget->mapToGlobal(local), Qt::LeftButton, buttons,
                    Qt::NoModifier);
  QApplication::sendEvent(widget, &event);
}
}  // namespace

class TimelineWidgetTest : public QObject {
  Q_OBJECT

 private slots:
  void sharesTheFrameWithTheSession() {
    famc::widgets::InspectionSession session;
    const auto sphere = famc::testing::Shared(famc::testing::MakeRipplingSphere(6, 8, 12));
    TimelineWidget timeline;
    timeline.setSession(&session);
    QVERIFY(session.setOriginal(sphere).ok());
    QCOMPARE(timeline.frameCount(), 12);
    QCOMPARE(timeline.frameIntervalMs(), 100);  // the sphere's 10 fps
    timeline.stepForward10();
    QCOMPARE(session.frame(), 10);
    session.setFrame(3);
    QCOMPARE(timeline.frame(), 3);
    timeline.play();
    QVERIFY(session.setOriginal(sphere).ok());  // a new original stops playback at frame 0
    QVERIFY(!timeline.isPlaying());
    QCOMPARE(timeline.frame(), 0);
  }

  void showsTheOutcomesPerFrameErrorCurve() {
    famc::widgets::InspectionSession session;
    const auto sphere = famc::testing::Shared(famc::testing::MakeRipplingSphere(6, 8, 5));
    QVERIFY(session.setOriginal(sphere).ok());
    TimelineWidget timeline;
    timeline.setSession(&session);
    QVERIFY(timeline.errorCurveStrip()->values().empty());
    QVERIFY(session.setOutcome(famc::testing::SyntheticOutcome(sphere)).ok());
    const std::vector<float>& curve = timeline.errorCurveStrip()->values();
    QCOMPARE(static_cast<int>(curve.size()), 5);
    QVERIFY(curve[4] > 4.9f * curve[0] && curve[4] < 5.1f * curve[0]);  // error x (f + 1)
    QVERIFY(session.setOutcome(nullptr).ok());
    QVERIFY(timeline.errorCurveStrip()->values().empty());
  }

  void defaultsToLoopAtRealTime() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 0);
    QVERIFY(timeline.playbackMode() == PlaybackMode::kLoop);
    QCOMPARE(timeline.speed(), 1.0);
    QCOMPARE(timeline.frameIntervalMs(), 40);  // 25 fps when unknown
    QCOMPARE(timeline.playbackModeBox()->currentData().toInt(),
             static_cast<int>(PlaybackMode::kLoop));
  }

  void stepForward10MovesTenFrames() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    timeline.stepForward10();
    QCOMPARE(timeline.frame(), 10);
    timeline.stepForward10();
    QCOMPARE(timeline.frame(), 20);
  }

  void stepForward10ClampsAtLastFrame() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    timeline.setFrame(20);
    timeline.stepForward10();
    QCOMPARE(timeline.frame(), kFrames - 1);
    timeline.stepForward10();
    QCOMPARE(timeline.frame(), kFrames - 1);  // no wrap
  }

  void stepBackward10ClampsAtFirstFrame() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    timeline.setFrame(15);
    timeline.stepBackward10();
    QCOMPARE(timeline.frame(), 5);
    timeline.stepBackward10();
    QCOMPARE(timeline.frame(), 0);
    timeline.stepBackward10();
    QCOMPARE(timeline.frame(), 0);  // no wrap
  }

  void goToLastAndFirst() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    QSignalSpy changed(&timeline, &TimelineWidget::frameChanged);
    timeline.goToLast();
    QCOMPARE(timeline.frame(), kFrames - 1);
    QCOMPARE(timeline.slider()->value(), kFrames - 1);
    timeline.goToFirst();
    QCOMPARE(timeline.frame(), 0);
    QCOMPARE(changed.count(), 2);
  }

  void stepsDoNothingWithoutFrames() {
    TimelineWidget timeline;
    timeline.setFrameCount(0, 25);
    timeline.stepForward10();
    timeline.goToLast();
    timeline.advance();
    QCOMPARE(timeline.frame(), 0);
    QVERIFY(!timeline.isPlaying());
  }

  void onceStopsAtLastFrame() {
    TimelineWidget timeline;
    timeline.setFrameCount(5, 25);
    timeline.setPlaybackMode(PlaybackMode::kOnce);
    QSignalSpy playing(&timeline, &TimelineWidget::playingChanged);
    timeline.play();
    QVERIFY(timeline.isPlaying());
    QCOMPARE(Advance(timeline, 4), (std::vector<int>{1, 2, 3, 4}));
    QVERIFY(!timeline.isPlaying());
    QCOMPARE(Advance(timeline, 3), (std::vector<int>{4, 4, 4}));
    QCOMPARE(playing.count(), 2);
    QCOMPARE(playing.at(1).at(0).toBool(), false);
  }

  void oncePlayFromLastFrameRestarts() {
    TimelineWidget timeline;
    timeline.setFrameCount(5, 25);
    timeline.setPlaybackMode(PlaybackMode::kOnce);
    timeline.goToLast();
    timeline.play();
    QCOMPARE(timeline.frame(), 0);
    QVERIFY(timeline.isPlaying());
  }

  void loopWrapsToFirstFrame() {
    TimelineWidget timeline;
    timeline.setFrameCount(4, 25);
    timeline.play();
    QCOMPARE(Advance(timeline, 6), (std::vector<int>{1, 2, 3, 0, 1, 2}));
    QVERIFY(timeline.isPlaying());
  }

  void pingPongReversesAtBothEnds() {
    TimelineWidget timeline;
    timeline.setFrameCount(4, 25);
    timeline.setPlaybackMode(PlaybackMode::kPingPong);
    QCOMPARE(Advance(timeline, 12), (std::vector<int>{1, 2, 3, 2, 1, 0, 1, 2, 3, 2, 1, 0}));
  }

  void pingPongVisitsEveryFrameUpAndDown() {
    constexpr int kCount = 7;
    TimelineWidget timeline;
    timeline.setFrameCount(kCount, 25);
    timeline.setPlaybackMode(PlaybackMode::kPingPong);
    std::vector<int> expected;
    for (int cycle = 0; cycle < 2; ++cycle) {
      for (int f = 1; f < kCount; ++f) expected.push_back(f);
      for (int f = kCount - 2; f >= 0; --f) expected.push_back(f);
    }
    QCOMPARE(Advance(timeline, static_cast<int>(expected.size())), expected);
  }

  void pingPongWithTwoFramesAlternates() {
    TimelineWidget timeline;
    timeline.setFrameCount(2, 25);
    timeline.setPlaybackMode(PlaybackMode::kPingPong);
    QCOMPARE(Advance(timeline, 4), (std::vector<int>{1, 0, 1, 0}));
  }

  void leavingPingPongPlaysForwardAgain() {
    TimelineWidget timeline;
    timeline.setFrameCount(4, 25);
    timeline.setPlaybackMode(PlaybackMode::kPingPong);
    Advance(timeline, 4);  // 1 2 3 2: now moving down
    QCOMPARE(timeline.playbackDirection(), -1);
    timeline.setPlaybackMode(PlaybackMode::kLoop);
    QCOMPARE(Advance(timeline, 2), (std::vector<int>{3, 0}));
  }

  void modeBoxSelectsMode() {
    TimelineWidget timeline;
    QSignalSpy changed(&timeline, &TimelineWidget::playbackModeChanged);
    QComboBox* box = timeline.playbackModeBox();
    emit box->activated(box->findData(static_cast<int>(PlaybackMode::kPingPong)));
    QVERIFY(timeline.playbackMode() == PlaybackMode::kPingPong);
    QCOMPARE(changed.count(), 1);
    timeline.setPlaybackMode(PlaybackMode::kOnce);
    QCOMPARE(box->currentData().toInt(), static_cast<int>(PlaybackMode::kOnce));
  }

  void timerPlaybackAdvances() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    timeline.setFramesPerSecond(500);
    timeline.play();
    QTRY_VERIFY_WITH_TIMEOUT(timeline.frame() >= 3, 2000);
    timeline.pause();
    QVERIFY(!timeline.isPlaying());
  }

  void speedChangesFrameInterval() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    QCOMPARE(timeline.frameIntervalMs(), 40);
    timeline.setSpeed(2);
    QCOMPARE(timeline.frameIntervalMs(), 20);
    timeline.setSpeed(0.25);
    QCOMPARE(timeline.frameIntervalMs(), 160);
    QCOMPARE(timeline.effectiveFramesPerSecond(), 6.25);
  }

  void speedIsClampedAndNonPositiveIgnored() {
    TimelineWidget timeline;
    timeline.setSpeed(100);
    QCOMPARE(timeline.speed(), TimelineWidget::kMaxSpeed);
    timeline.setSpeed(0.001);
    QCOMPARE(timeline.speed(), TimelineWidget::kMinSpeed);
    timeline.setSpeed(-2);
    timeline.setSpeed(0);
    timeline.setSpeed(std::numeric_limits<double>::quiet_NaN());
    QCOMPARE(timeline.speed(), TimelineWidget::kMinSpeed);
  }

  void intervalIsAtLeastOneMillisecond() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 1000);
    timeline.setSpeed(16);
    QCOMPARE(timeline.frameIntervalMs(), 1);
  }

  void speedBoxSelectsSpeed() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    QSignalSpy changed(&timeline, &TimelineWidget::speedChanged);
    QComboBox* box = timeline.speedBox();
    emit box->activated(box->findData(4.0));
    QCOMPARE(timeline.speed(), 4.0);
    QCOMPARE(timeline.frameIntervalMs(), 10);
    QCOMPARE(changed.count(), 1);
  }

  void unlistedSpeedGetsItsOwnEntry() {
    TimelineWidget timeline;
    timeline.setSpeed(3);
    QCOMPARE(timeline.speedBox()->currentText(), QString("3x"));
    QCOMPARE(timeline.speedBox()->currentData().toDouble(), 3.0);
  }

  void effectiveRateIsShown() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    timeline.setSpeed(2);
    QVERIFY2(timeline.effectiveRateLabel()->text().contains("50"),
             qPrintable(timeline.effectiveRateLabel()->text()));
    QVERIFY(timeline.effectiveRateLabel()->toolTip().contains("20 ms"));
  }

  void framesPerSecondOverridesAnimationRate() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    timeline.setFramesPerSecond(50);
    QVERIFY(timeline.hasFramesPerSecondOverride());
    QCOMPARE(timeline.framesPerSecond(), 50.0);
    QCOMPARE(timeline.frameIntervalMs(), 20);
    QCOMPARE(timeline.framesPerSecondBox()->value(), 50.0);
    timeline.setFramesPerSecond(0);
    QVERIFY(!timeline.hasFramesPerSecondOverride());
    QCOMPARE(timeline.frameIntervalMs(), 40);
  }

  void fpsBoxOverridesRate() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    timeline.framesPerSecondBox()->setValue(10);
    QCOMPARE(timeline.frameIntervalMs(), 100);
    QVERIFY(timeline.hasFramesPerSecondOverride());
  }

  void newFrameCountClearsOverrideButKeepsSpeedAndMode() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    timeline.setFramesPerSecond(50);
    timeline.setSpeed(2);
    timeline.setPlaybackMode(PlaybackMode::kPingPong);
    timeline.setFrameCount(10, 10);
    QVERIFY(!timeline.hasFramesPerSecondOverride());
    QCOMPARE(timeline.frameIntervalMs(), 50);  // 10 fps x 2
    QVERIFY(timeline.playbackMode() == PlaybackMode::kPingPong);
  }

  void errorCurveRejectsWrongSize() {
    TimelineWidget timeline;
    timeline.setFrameCount(5, 25);
    QVERIFY(!timeline.setErrorCurve(Ramp(4), "KG"));
    QVERIFY(timeline.errorCurveStrip()->values().empty());
    QVERIFY(timeline.setErrorCurve(Ramp(5), "KG"));
    QCOMPARE(timeline.errorCurveStrip()->values(), Ramp(5));
    QVERIFY(!timeline.setErrorCurve(Ramp(6), "other"));
    QCOMPARE(timeline.errorCurveStrip()->values(), Ramp(5));  // unchanged
    QCOMPARE(timeline.errorCurveStrip()->label(), QString("KG"));
  }

  void emptyErrorCurveClearsAndHides() {
    TimelineWidget timeline;
    timeline.setFrameCount(5, 25);
    QVERIFY(famc::testing::ShowAndWait(timeline, QSize(700, 80)));
    QVERIFY(timeline.setErrorCurve(Ramp(5), "KG"));
    QVERIFY(timeline.errorCurveStrip()->isVisible());
    QCOMPARE(timeline.errorCurveLabel()->text(), QString("KG"));
    QVERIFY(timeline.setErrorCurve({}, {}));
    QVERIFY(timeline.errorCurveStrip()->values().empty());
    QVERIFY(!timeline.errorCurveStrip()->isVisible());
  }

  void newFrameCountClearsErrorCurve() {
    TimelineWidget timeline;
    timeline.setFrameCount(5, 25);
    QVERIFY(timeline.setErrorCurve(Ramp(5), "KG"));
    timeline.setFrameCount(5, 25);
    QVERIFY(timeline.errorCurveStrip()->values().empty());
  }

  void stripFollowsCurrentFrame() {
    TimelineWidget timeline;
    timeline.setFrameCount(5, 25);
    QVERIFY(timeline.setErrorCurve(Ramp(5), "KG"));
    timeline.setFrame(3);
    QCOMPARE(timeline.errorCurveStrip()->currentFrame(), 3);
    timeline.advance();
    QCOMPARE(timeline.errorCurveStrip()->currentFrame(), 4);
  }

  void frameAtAndXForFrameAreInverse() {
    ErrorCurveStrip strip;
    strip.resize(301, ErrorCurveStrip::kPreferredHeight);
    strip.setHorizontalInsets(9, 7);
    strip.setValues(Ramp(40), "KG");
    for (int frame = 0; frame < 40; ++frame) QCOMPARE(strip.frameAt(strip.xForFrame(frame)), frame);
    QCOMPARE(strip.xForFrame(0), 9);
    QCOMPARE(strip.xForFrame(39), 300 - 7);
    const double spacing = (300.0 - 9 - 7) / 39;
    for (int x = 9; x <= 300 - 7; ++x) {
      QVERIFY2(std::abs(strip.xForFrame(strip.frameAt(x)) - x) <= spacing,
               qPrintable(QString("x %1").arg(x)));
    }
  }

  void frameAtClampsOutsideTheCurve() {
    ErrorCurveStrip strip;
    strip.resize(200, ErrorCurveStrip::kPreferredHeight);
    strip.setHorizontalInsets(10, 10);
    strip.setValues(Ramp(8), "KG");
    QCOMPARE(strip.frameAt(-50), 0);
    QCOMPARE(strip.frameAt(0), 0);
    QCOMPARE(strip.frameAt(199), 7);
    QCOMPARE(strip.frameAt(5000), 7);
  }

  void stripToolTipNamesFrameAndValue() {
    ErrorCurveStrip strip;
    strip.resize(200, ErrorCurveStrip::kPreferredHeight);
    strip.setValues({0.5f, 0.25f, 0.125f}, "KG");
    const QString text = strip.toolTipTextAt(strip.xForFrame(1));
    QVERIFY2(text.contains("frame 2") && text.contains("0.25") && text.contains("KG"),
             qPrintable(text));
    strip.setValues({}, {});
    QVERIFY(strip.toolTipTextAt(10).isEmpty());
  }

  void clickingTheStripSeeks() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    QVERIFY(timeline.setErrorCurve(Ramp(kFrames), "KG"));
    QVERIFY(famc::testing::ShowAndWait(timeline, QSize(800, 90)));
    QSignalSpy changed(&timeline, &TimelineWidget::frameChanged);
    ErrorCurveStrip* strip = timeline.errorCurveStrip();
    QTest::mouseClick(strip, Qt::LeftButton, {}, QPoint(strip->xForFrame(7), strip->height() / 2));
    QCOMPARE(timeline.frame(), 7);
    QCOMPARE(timeline.slider()->value(), 7);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(changed.at(0).at(0).toInt(), 7);
  }

  void draggingTheStripSeeks() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    QVERIFY(timeline.setErrorCurve(Ramp(kFrames), "KG"));
    QVERIFY(famc::testing::ShowAndWait(timeline, QSize(800, 90)));
    ErrorCurveStrip* strip = timeline.errorCurveStrip();
    SendMouse(strip, QEvent::MouseButtonPress, strip->xForFrame(2), Qt::LeftButton);
    QCOMPARE(timeline.frame(), 2);
    SendMouse(strip, QEvent::MouseMove, strip->xForFrame(12), Qt::LeftButton);
    QCOMPARE(timeline.frame(), 12);
    SendMouse(strip, QEvent::MouseButtonRelease, strip->xForFrame(12), Qt::NoButton);
    SendMouse(strip, QEvent::MouseMove, strip->xForFrame(20), Qt::NoButton);
    QCOMPARE(timeline.frame(), 12);  // moving without a button does not seek
  }

  void stripSpansTheSliderGroove() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    QVERIFY(timeline.setErrorCurve(Ramp(kFrames), "KG"));
    QVERIFY(famc::testing::ShowAndWait(timeline, QSize(800, 90)));
    const ErrorCurveStrip* strip = timeline.errorCurveStrip();
    const QSlider* slider = timeline.slider();
    const int first = strip->mapTo(&timeline, QPoint(strip->xForFrame(0), 0)).x();
    const int last = strip->mapTo(&timeline, QPoint(strip->xForFrame(kFrames - 1), 0)).x();
    QVERIFY(first >= slider->x() && last <= slider->geometry().right());
    QVERIFY2(last - first > slider->width() * 8 / 10,
             qPrintable(
                 QString("%1..%2 for slider width %3").arg(first).arg(last).arg(slider->width())));
  }

  void paintedCurveIsTallWhereValuesAreHigh() {
    ErrorCurveStrip strip;
    std::vector<float> values(20, 0.0f);
    for (int i = 10; i < 20; ++i) values[i] = 1.0f;
    strip.setValues(values, "KG");
    strip.setCurrentFrame(0);
    strip.resize(200, ErrorCurveStrip::kPreferredHeight);
    const QImage image = strip.grab().toImage();
    const int y = 5;  // near the top: inside the curve only where the value is high
    const QRgb low = image.pixel(strip.xForFrame(5), y);
    const QRgb high = image.pixel(strip.xForFrame(15), y);
    QVERIFY(famc::testing::MaxChannelDifference(low, high) > 30);
    QCOMPARE(QColor(low).rgb(), strip.palette().color(QPalette::Base).rgb());
  }

  void nonFiniteValuesAreDrawnAsZero() {
    ErrorCurveStrip strip;
    std::vector<float> values(20, 1.0f);
    values[5] = std::numeric_limits<float>::quiet_NaN();
    values[6] = std::numeric_limits<float>::infinity();
    strip.setValues(values, "KG");
    strip.setCurrentFrame(19);
    strip.resize(200, ErrorCurveStrip::kPreferredHeight);
    const QImage image = strip.grab().toImage();
    const int y = 5;
    QVERIFY(famc::testing::MaxChannelDifference(image.pixel(strip.xForFrame(15), y),
                                                strip.palette().color(QPalette::Base).rgb()) > 30);
    QCOMPARE(QColor(image.pixel(strip.xForFrame(5) + 2, y)).rgb(),
             strip.palette().color(QPalette::Base).rgb());
  }

  void paintedMarkerMovesWithCurrentFrame() {
    ErrorCurveStrip strip;
    strip.setValues(std::vector<float>(20, 0.0f), "KG");
    strip.resize(200, ErrorCurveStrip::kPreferredHeight);
    strip.setCurrentFrame(3);
    const QImage at3 = strip.grab().toImage();
    strip.setCurrentFrame(16);
    const QImage at16 = strip.grab().toImage();
    const int y = 8;
    QVERIFY(famc::testing::MaxChannelDifference(at3.pixel(strip.xForFrame(3), y),
                                                at16.pixel(strip.xForFrame(3), y)) > 30);
    QVERIFY(famc::testing::MaxChannelDifference(at3.pixel(strip.xForFrame(16), y),
                                                at16.pixel(strip.xForFrame(16), y)) > 30);
  }

  void keysStepWhenTimelineHasFocus() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    QVERIFY(famc::testing::ShowAndWait(timeline, QSize(800, 60)));
    timeline.setFocus();
    QTest::keyClick(&timeline, Qt::Key_Right);
    QCOMPARE(timeline.frame(), 1);
    QTest::keyClick(&timeline, Qt::Key_Left);
    QCOMPARE(timeline.frame(), 0);
    QTest::keyClick(&timeline, Qt::Key_Left);
    QCOMPARE(timeline.frame(), kFrames - 1);  // wraps like stepBackward
    QTest::keyClick(&timeline, Qt::Key_Down);
    QCOMPARE(timeline.frame(), kFrames - 11);
    QTest::keyClick(&timeline, Qt::Key_Up);
    QTest::keyClick(&timeline, Qt::Key_Up);
    QCOMPARE(timeline.frame(), kFrames - 1);  // clamped
    QTest::keyClick(&timeline, Qt::Key_Home);
    QCOMPARE(timeline.frame(), 0);
    QTest::keyClick(&timeline, Qt::Key_End);
    QCOMPARE(timeline.frame(), kFrames - 1);
  }

  void spaceTogglesPlayback() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    QVERIFY(famc::testing::ShowAndWait(timeline, QSize(800, 60)));
    timeline.setFocus();
    QTest::keyClick(&timeline, Qt::Key_Space);
    QVERIFY(timeline.isPlaying());
    QTest::keyClick(&timeline, Qt::Key_Space);
    QVERIFY(!timeline.isPlaying());
  }

  void modifiedKeysAreNotTimelineKeys() {
    TimelineWidget timeline;
    timeline.setFrameCount(kFrames, 25);
    QTest::keyClick(&timeline, Qt::Key_Right, Qt::ControlModifier);
    QTest::keyClick(&timeline, Qt::Key_End, Qt::ShiftModifier);
    QCOMPARE(timeline.frame(), 0);
  }
};

QTEST_MAIN(TimelineWidgetTest)
#include "timeline_widget_test.moc"
