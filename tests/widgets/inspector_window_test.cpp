// InspectorWindow: in-memory and loaded animations, timeline keys and playback, load errors.
#include <QApplication>
#include <QLabel>
#include <QMessageBox>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QThread>
#include <atomic>

#include "famc/widgets/animation_loader.h"
#include "famc/widgets/animation_opener.h"
#include "famc/widgets/animation_view.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/timeline_widget.h"
#include "gui_test_support.h"
#include "test_data.h"

using famc::widgets::InspectorWindow;

class InspectorWindowTest : public QObject {
  Q_OBJECT

 private:
  famc::Animation sphere_ = famc::testing::MakeRipplingSphere();

  static famc::widgets::AnimationLoader FixedLoader(famc::StatusOr<famc::Animation> result) {
    return [result](const std::filesystem::path&, const famc::ProgressContext& progress) {
      progress.Report(0.5, "reading");
      return result;
    };
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("famc-tests");
    QApplication::setApplicationName("inspector-window-test");
  }

  void showsInMemoryAnimationInTimeline() {
    InspectorWindow window(FixedLoader(famc::NotFoundError("unused")));
    QVERIFY(famc::testing::ShowAndWait(window, QSize(900, 500)));
    QVERIFY(window.session()->setOriginal(famc::testing::Shared(sphere_)).ok());
    QCOMPARE(window.timeline()->frameCount(), sphere_.frame_count);
    QCOMPARE(window.timeline()->slider()->maximum(), sphere_.frame_count - 1);
    QVERIFY(
        window.timeline()->frameLabel()->text().contains(QString("/ %1").arg(sphere_.frame_count)));
    QCOMPARE(window.timeline()->frameIntervalMs(), 100);  // 10 fps
    QCOMPARE(window.originalView()->frameCount(), sphere_.frame_count);
    QCOMPARE(window.decodedView()->animation(), window.originalView()->animation());
  }

  void keysStepAndTogglePlayback() {
    InspectorWindow window(FixedLoader(famc::NotFoundError("unused")));
    QVERIFY(famc::testing::ShowAndWait(window, QSize(900, 500)));
    QVERIFY(window.session()->setOriginal(famc::testing::Shared(sphere_)).ok());
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QTest::keyClick(&window, Qt::Key_Right);
    QCOMPARE(window.timeline()->frame(), 1);
    QCOMPARE(window.originalView()->frame(), 1);
    QCOMPARE(window.decodedView()->frame(), 1);
    QTest::keyClick(&window, Qt::Key_Left);
    QTest::keyClick(&window, Qt::Key_Left);
    QCOMPARE(window.timeline()->frame(), sphere_.frame_count - 1);  // wraps
    QTest::keyClick(&window, Qt::Key_Space);
    QVERIFY(window.timeline()->isPlaying());
    QTest::keyClick(&window, Qt::Key_Space);
    QVERIFY(!window.timeline()->isPlaying());
  }

  void playbackAdvancesFrames() {
    InspectorWindow window(FixedLoader(famc::NotFoundError("unused")));
    QVERIFY(famc::testing::ShowAndWait(window, QSize(900, 500)));
    QVERIFY(window.session()->setOriginal(famc::testing::Shared(sphere_)).ok());
    window.timeline()->play();
    QTRY_VERIFY_WITH_TIMEOUT(window.originalView()->frame() >= 2, 3000);
    window.timeline()->pause();
  }

  void setDecodedShowsOnTheRight() {
    InspectorWindow window(FixedLoader(famc::NotFoundError("unused")));
    QVERIFY(window.session()->setOriginal(famc::testing::Shared(sphere_)).ok());
    famc::Animation decoded = sphere_;
    for (float& x : decoded.positions) x *= 1.1f;
    QVERIFY(window.session()->setDecoded(famc::testing::Shared(decoded)).ok());
    QVERIFY(window.decodedView()->animation() != window.originalView()->animation());
    QCOMPARE(window.decodedView()->animation()->positions[0], decoded.positions[0]);
    famc::Animation other = famc::testing::MakeRipplingSphere(10, 12, 3);
    const famc::Status status = window.session()->setDecoded(famc::testing::Shared(other));
    QCOMPARE(status.code(), famc::StatusCode::kInvalidArgument);
    QVERIFY(QString::fromStdString(status.message()).contains("vertices"));
  }

  void loadsThroughLoaderOffTheGuiThread() {
    std::atomic<bool> on_gui_thread{true};
    QThread* gui = QThread::currentThread();
    famc::Animation animation = sphere_;
    InspectorWindow window([&](const std::filesystem::path&, const famc::ProgressContext&) {
      on_gui_thread = QThread::currentThread() == gui;
      return famc::StatusOr<famc::Animation>(animation);
    });
    QSignalSpy finished(window.opener(), &famc::widgets::AnimationOpener::loadFinished);
    QVERIFY(window.opener()->open("/in/memory/sphere"));
    QTRY_COMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toBool(), true);
    QVERIFY(!on_gui_thread);
    QCOMPARE(window.timeline()->frameCount(), sphere_.frame_count);
    QCOMPARE(window.session()->path(), QString("/in/memory/sphere"));
  }

  void failedLoadShowsMessageAndKeepsPrevious() {
    InspectorWindow window(FixedLoader(famc::ParseError("bad.obj:3: expected 3 coordinates")));
    QVERIFY(famc::testing::ShowAndWait(window, QSize(900, 500)));
    QVERIFY(window.session()->setOriginal(famc::testing::Shared(sphere_)).ok());
    const auto previous = window.originalView()->animation();
    QSignalSpy finished(window.opener(), &famc::widgets::AnimationOpener::loadFinished);
    QVERIFY(window.opener()->open("/tmp/bad.obj"));
    QTRY_COMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    auto* box = window.findChild<QMessageBox*>("loadErrorBox");
    QVERIFY(box != nullptr);
    QVERIFY(box->text().contains("bad.obj:3"));
    QCOMPARE(window.originalView()->animation(), previous);
    QCOMPARE(window.timeline()->frameCount(), sphere_.frame_count);
    box->close();
  }

  void loadsBundledSample() {
    const std::filesystem::path sample = famc::testing::SampleInput();
    if (!std::filesystem::exists(sample)) QSKIP("the bundled sample is not built (famc_sample)");
    InspectorWindow window(famc::widgets::ReadAnimationLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(900, 500)));
    QSignalSpy finished(window.opener(), &famc::widgets::AnimationOpener::loadFinished);
    QVERIFY(window.opener()->open(QString::fromStdString(sample.string())));
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 20000);
    QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(2).toString()));
    const int frames = window.originalView()->frameCount();
    QVERIFY(frames > 1);
    QVERIFY(window.timeline()->frameLabel()->text().contains(QString("/ %1").arg(frames)));
  }

  void geometryIsPersisted() {
    {
      InspectorWindow window(FixedLoader(famc::NotFoundError("unused")));
      QVERIFY(famc::testing::ShowAndWait(window, QSize(1011, 611)));
      window.close();
    }
    InspectorWindow again(FixedLoader(famc::NotFoundError("unused")));
    QCOMPARE(again.size(), QSize(1011, 611));
  }
};

QTEST_MAIN(InspectorWindowTest)
#include "inspector_window_test.moc"
