// AnimationOpener: loads off the GUI thread into the session, reports progress, errors (message
// box, loadFinished(false), previous animation kept), refuses a second load meanwhile, cancels,
// reloads, and keeps the recent files.
#include <QApplication>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QThread>
#include <QWidget>
#include <atomic>
#include <stdexcept>

#include "famc/widgets/animation_opener.h"
#include "famc/widgets/core/inspection_session.h"
#include "gui_test_support.h"

using famc::widgets::AnimationLoader;
using famc::widgets::AnimationOpener;
using famc::widgets::InspectionSession;

class AnimationOpenerTest : public QObject {
  Q_OBJECT

 private:
  famc::Animation sphere_ = famc::testing::MakeRipplingSphere(8, 12, 4);

  static bool WaitFinished(QSignalSpy& finished) {
    return finished.count() > 0 || finished.wait(10000);
  }

 private slots:
  void init() {
    QApplication::setOrganizationName("famc-tests");
    QApplication::setApplicationName("animation-opener-test");
    QSettings().clear();
  }

  void loadsOffTheGuiThreadIntoTheSession() {
    std::atomic<bool> on_gui_thread{true};
    QThread* gui = QThread::currentThread();
    famc::Animation unnamed = sphere_;
    unnamed.name.clear();
    QWidget parent;
    InspectionSession session;
    AnimationOpener opener(
        [&](const std::filesystem::path&, const famc::ProgressContext& progress) {
          on_gui_thread = QThread::currentThread() == gui;
          progress.Report(0.5, "reading");
          return famc::StatusOr<famc::Animation>(unnamed);
        },
        &session, &parent);
    QSignalSpy started(&opener, &AnimationOpener::loadStarted);
    QSignalSpy progress(&opener, &AnimationOpener::progressChanged);
    QSignalSpy finished(&opener, &AnimationOpener::loadFinished);
    QVERIFY(opener.open("/in/memory/sphere.obj"));
    QCOMPARE(started.count(), 1);
    QVERIFY(WaitFinished(finished));
    QVERIFY(finished.at(0).at(0).toBool());
    QVERIFY(!on_gui_thread);
    QTRY_VERIFY(progress.count() >= 1);
    QCOMPARE(progress.at(0).at(0).toInt(), 50);
    QVERIFY(session.original() != nullptr);
    QCOMPARE(session.original()->name, std::string("sphere.obj"));  // named after the file
    QCOMPARE(session.path(), QString("/in/memory/sphere.obj"));
    QVERIFY(!session.originalWasReloaded());
    QCOMPARE(opener.recentFiles().paths().value(0), QString("/in/memory/sphere.obj"));
    bool listed = false;
    for (QAction* action : opener.recentMenu()->actions())
      listed |= action->text().contains("sphere");
    QVERIFY(listed);
  }

  void failedLoadShowsTheErrorAndKeepsThePrevious() {
    QWidget parent;
    InspectionSession session;
    QVERIFY(session.setOriginal(famc::testing::Shared(sphere_)).ok());
    const auto previous = session.original();
    AnimationOpener opener(famc::testing::FixedLoader(famc::ParseError("bad.obj:3: expected 3")),
                           &session, &parent);
    QSignalSpy finished(&opener, &AnimationOpener::loadFinished);
    QVERIFY(opener.open("/tmp/bad.obj"));
    QVERIFY(WaitFinished(finished));
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QCOMPARE(finished.at(0).at(1).toString(), QString("/tmp/bad.obj"));
    QVERIFY(finished.at(0).at(2).toString().contains("bad.obj:3"));
    auto* box = parent.findChild<QMessageBox*>("loadErrorBox");
    QVERIFY(box != nullptr);
    QVERIFY(box->text().contains("bad.obj:3"));
    QCOMPARE(session.original(), previous);
    QVERIFY(opener.recentFiles().paths().isEmpty());
    box->close();
  }

  void anInvalidAnimationIsAnError() {
    famc::Animation broken = sphere_;
    broken.triangles.push_back({0, 1, broken.vertex_count});  // an index beyond the vertices
    QWidget parent;
    InspectionSession session;
    AnimationOpener opener(famc::testing::FixedLoader(broken), &session, &parent);
    QSignalSpy finished(&opener, &AnimationOpener::loadFinished);
    QVERIFY(opener.open("/in/memory/broken"));
    QVERIFY(WaitFinished(finished));
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QVERIFY(finished.at(0).at(2).toString().contains("outside"));
    QVERIFY(session.original() == nullptr);
  }

  void aThrowingLoaderIsAnError() {
    QWidget parent;
    InspectionSession session;
    AnimationOpener opener(
        [](const std::filesystem::path&, const famc::ProgressContext&)
            -> famc::StatusOr<famc::Animation> { throw std::runtime_error("disk on fire"); },
        &session, &parent);
    QSignalSpy finished(&opener, &AnimationOpener::loadFinished);
    QVERIFY(opener.open("/in/memory/x"));
    QVERIFY(WaitFinished(finished));
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QVERIFY(finished.at(0).at(2).toString().contains("disk on fire"));
  }

  void refusesASecondLoadAndCancels() {
    QWidget parent;
    InspectionSession session;
    std::atomic<bool> entered{false};
    AnimationOpener opener(
        [&](const std::filesystem::path&, const famc::ProgressContext& progress) {
          entered = true;
          while (!progress.cancelled()) QThread::msleep(2);
          return famc::StatusOr<famc::Animation>(famc::CancelledError("load cancelled"));
        },
        &session, &parent);
    QSignalSpy finished(&opener, &AnimationOpener::loadFinished);
    QVERIFY(opener.open("/in/memory/slow"));
    QTRY_VERIFY(entered.load());
    QVERIFY(opener.isLoading());
    QVERIFY(!opener.open("/in/memory/other"));
    opener.cancel();
    QVERIFY(WaitFinished(finished));
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QVERIFY(!opener.isLoading());
  }

  void reloadReadsTheSessionsPathAgain() {
    QWidget parent;
    InspectionSession session;
    AnimationOpener opener(famc::testing::FixedLoader(sphere_), &session, &parent);
    QVERIFY(!opener.reload());  // nothing loaded yet
    QSignalSpy finished(&opener, &AnimationOpener::loadFinished);
    QVERIFY(opener.open("/in/memory/a"));
    QVERIFY(WaitFinished(finished));
    QVERIFY(opener.reload());
    QVERIFY(finished.wait(10000));
    QVERIFY(finished.at(1).at(0).toBool());
    QCOMPARE(session.path(), QString("/in/memory/a"));
    QVERIFY(session.originalWasReloaded());
  }

  void aVanishedRecentFileIsDroppedWithAnError() {
    QWidget parent;
    InspectionSession session;
    AnimationOpener opener(famc::testing::FixedLoader(sphere_), &session, &parent);
    QSignalSpy finished(&opener, &AnimationOpener::loadFinished);
    QVERIFY(opener.open("/nonexistent/famc-test/gone.obj"));  // the fixed loader succeeds
    QVERIFY(WaitFinished(finished));
    QAction* entry = nullptr;
    for (QAction* action : opener.recentMenu()->actions()) {
      if (action->text().contains("gone.obj")) entry = action;
    }
    QVERIFY(entry != nullptr);
    entry->trigger();
    QVERIFY(!opener.isLoading());
    QVERIFY(opener.recentFiles().paths().isEmpty());
    QVERIFY(parent.findChild<QMessageBox*>("loadErrorBox") != nullptr);
  }
};

QTEST_MAIN(AnimationOpenerTest)
#include "animation_opener_test.moc"
