// InspectorStatusBar: describes the session's original, shows the load's progress and falls back
// to the description when a load fails, and shows the live encode's progress, summary and errors.
#include <QApplication>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>

#include "famc/widgets/animation_opener.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/inspector_status_bar.h"
#include "gui_test_support.h"

using namespace famc::widgets;

class InspectorStatusBarTest : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<const famc::Animation> sphere_ =
      famc::testing::Shared(famc::testing::MakeRipplingSphere(8, 12, 4));

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("famc-tests");
    QApplication::setApplicationName("inspector-status-bar-test");
    QSettings().clear();
  }

  void describesTheSessionsOriginal() {
    InspectionSession session;
    InspectorStatusBar bar;
    bar.followSession(&session);
    QVERIFY(bar.infoLabel()->text().contains("Open an animation"));
    QVERIFY(session.setOriginal(sphere_).ok());
    QVERIFY(bar.infoLabel()->text().contains(QString("%1 vertices").arg(sphere_->vertex_count)));
    QVERIFY(bar.infoLabel()->text().contains("4 frames at 10 fps"));
  }

  void aFailedLoadFallsBackToTheDescription() {
    QWidget parent;
    InspectionSession session;
    QVERIFY(session.setOriginal(sphere_).ok());
    AnimationOpener opener(famc::testing::FixedLoader(famc::NotFoundError("no such file")),
                           &session, &parent);
    InspectorStatusBar bar;
    bar.followSession(&session);
    bar.followLoading(&opener);
    QSignalSpy finished(&opener, &AnimationOpener::loadFinished);
    QVERIFY(opener.open("/tmp/missing.obj"));
    QVERIFY(bar.infoLabel()->text().contains("Loading /tmp/missing.obj"));
    QVERIFY(!bar.loadProgressBar()->isHidden());
    QVERIFY(finished.wait(10000));
    QVERIFY(bar.loadProgressBar()->isHidden());
    QVERIFY(bar.infoLabel()->text().contains("vertices"));
    if (auto* box = parent.findChild<QMessageBox*>("loadErrorBox")) box->close();
  }

  void showsTheEncodeSummaryOnceTheSessionShowsTheResult() {
    InspectionSession session;
    QVERIFY(session.setOriginal(sphere_).ok());
    EncodeController controller;
    InspectorStatusBar bar;
    bar.followSession(&session);
    bar.followEncoding(&controller);
    controller.setOriginal(sphere_);
    QSignalSpy ready(&controller, &EncodeController::resultReady);
    QVERIFY(controller.requestEncode(famc::EncoderOptions{}) > 0);
    QVERIFY(bar.encodeStatusLabel()->text().startsWith("Encoding"));
    QVERIFY(!bar.encodeProgressBar()->isHidden());
    QVERIFY(ready.wait(60000));
    QVERIFY(bar.encodeProgressBar()->isHidden());
    QVERIFY(!bar.encodeStatusLabel()->text().startsWith("Encoded in"));  // not shown yet
    QVERIFY(session.setOutcome(controller.lastResult()).ok());
    QVERIFY(bar.encodeStatusLabel()->text().startsWith("Encoded in"));
    bar.notify("Saved /tmp/x.png");
    QCOMPARE(bar.encodeStatusLabel()->text(), QString("Saved /tmp/x.png"));
  }

  void progressIsCoalescedToAFewRepaintsPerSecond() {
    // A burst of progress (as the encoder reports it) reaches the bar once, with the latest value,
    // after the interval: not one synchronous repaint per report.
    EncodeController controller;
    InspectorStatusBar bar;
    bar.followEncoding(&controller);
    emit controller.encodeStarted(1);
    QVERIFY(!bar.encodeProgressBar()->isHidden());
    for (int percent = 1; percent <= 40; ++percent)
      emit controller.progressChanged(percent, percent < 40 ? "transforms" : "residuals");
    QCOMPARE(bar.encodeProgressBar()->value(), 0);
    QTRY_COMPARE_WITH_TIMEOUT(bar.encodeProgressBar()->value(), 40,
                              10 * InspectorStatusBar::progressIntervalMs());
    QCOMPARE(bar.encodeStatusLabel()->text(), QString("Encoding: residuals"));
    // Progress that arrives after the result does not overwrite the result's summary.
    emit controller.progressChanged(90, "error analysis");
    bar.notify("Encoded");
    bar.encodeProgressBar()->setVisible(false);
    QTest::qWait(2 * InspectorStatusBar::progressIntervalMs());
    QCOMPARE(bar.encodeStatusLabel()->text(), QString("Encoded"));
  }

  void showsTheCodecsError() {
    EncodeController controller;
    InspectorStatusBar bar;
    bar.followEncoding(&controller);
    controller.setOriginal(sphere_);
    famc::EncoderOptions bad;
    bad.dct_block = 1;
    QSignalSpy failed(&controller, &EncodeController::encodeFailed);
    QVERIFY(controller.requestEncode(bad) > 0);
    QVERIFY(failed.wait(60000));
    QVERIFY(bar.encodeStatusLabel()->text().startsWith("Encode failed"));
    QVERIFY(bar.encodeStatusLabel()->toolTip().contains("dct_block"));
  }
};

QTEST_MAIN(InspectorStatusBarTest)
#include "inspector_status_bar_test.moc"
