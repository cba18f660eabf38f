// A stress run of the real InspectorWindow: for a fixed time a seeded random sequence of user
// actions (slider and option changes faster than encodes finish, frame seeks, play/pause,
// heat-map and range changes, opening valid, truncated, corrupt, hostile and larger files,
// exports). After every step the window must be responsive (the GUI thread never spends more than
// kMaxBlockedCpuMs of CPU between two event-loop ticks, and a queued event is served) and must show
// either the last good result or a clear error: the original is the last file that loaded, an
// outcome belongs to it, every failed load and encode says what failed. At the end the shown
// result is the encode of the options the panel shows.
//
// FAMC_STRESS_SECONDS (default 60) sets the duration, FAMC_STRESS_SEED (default 1) the sequence;
// a failure prints the seed, the step and the last actions.
#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <cstdio>
#include <random>

#include "famc/io.h"
#include "famc/widgets/animation_loader.h"
#include "famc/widgets/animation_opener.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/encode_panel.h"
#include "famc/widgets/heatmap_panel.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/session_export.h"
#include "famc/widgets/stall_meter.h"
#include "famc/widgets/timeline_widget.h"
#include "gui_test_support.h"

using famc::widgets::InspectorWindow;

namespace {

constexpr double kMaxBlockedCpuMs = 2000;  // GUI-thread CPU inside one event-loop gap
constexpr int kMaxQueuedEventMs = 20000;   // a queued event is served within this (wall clock)

int EnvInt(const char* name, int fallback) {
  const QByteArray value = qgetenv(name);
  bool ok = false;
  const int parsed = value.toInt(&ok);
  return ok && parsed > 0 ? parsed : fallback;
}

// The files the run opens: two valid ones of different sizes and the broken ones.
struct StressFiles {
  QTemporaryDir dir;
  QString small, large;            // valid
  int small_vertices = 0, large_vertices = 0;
  QStringList broken;              // each must fail with a message naming it
  QString export_png;

  bool Write() {
    const famc::Animation a = famc::testing::MakeRipplingSphere(12, 16, 10);
    const famc::Animation b = famc::testing::MakeRipplingSphere(90, 120, 12);
    small = dir.filePath("small.pc2");
    large = dir.filePath("large.pc2");
    small_vertices = a.vertex_count;
    large_vertices = b.vertex_count;
    if (!famc::WriteAnimation(a, small.toStdString()).ok()) return false;
    if (!famc::WriteAnimation(b, large.toStdString()).ok()) return false;
    QFile source(small);
    if (!source.open(QIODevice::ReadOnly)) return false;
    const QByteArray bytes = source.readAll();
    auto write = [&](const QString& name, const QByteArray& content) {
      const QString path = dir.filePath(name);
      QFile::copy(dir.filePath("small.obj"), QString(path).replace(".pc2", ".obj"));
      QFile file(path);
      if (!file.open(QIODevice::WriteOnly) || file.write(content) != content.size()) return false;
      broken << path;
      return true;
    };
    QByteArray corrupt = bytes;
    for (int i = 12; i < 20 && i < corrupt.size(); ++i) corrupt[i] = '\xff';  // counts
    QByteArray hostile = bytes.left(32);  // header only, claiming the full size
    return write("truncated.pc2", bytes.left(bytes.size() / 2)) &&
           write("corrupt.pc2", corrupt) && write("hostile.pc2", hostile) &&
           write("garbage.pc2", QByteArray(300, 'x')) &&
           (broken << dir.filePath("missing.pc2"), true) &&
           !(export_png = dir.filePath("stress.png")).isEmpty();
  }
};

// One run; the state the invariants are checked against.
class StressRun {
 public:
  StressRun(InspectorWindow& window, StressFiles& files, unsigned seed)
      : window_(window), files_(files), random_(seed), seed_(seed) {
    QObject::connect(window.opener(), &famc::widgets::AnimationOpener::loadFinished, &window,
                     [this](bool ok, const QString& path, const QString& message) {
                       OnLoadFinished(ok, path, message);
                     });
    QObject::connect(window.encodeController(), &famc::widgets::EncodeController::encodeFailed,
                     &window, [this](qint64, const QString& message) {
                       if (message.isEmpty()) Fail("an encode failed without a message");
                     });
  }

  bool failed() const { return !failure_.isEmpty(); }
  const QString& failure() const { return failure_; }
  int steps() const { return steps_; }
  double longestBlockedCpuMs() const { return longest_blocked_cpu_ms_; }
  int loadsFailed() const { return loads_failed_; }
  int loadsSucceeded() const { return loads_succeeded_; }
  int exports() const { return exports_; }

  void Step() {
    ++steps_;
    meter_.reset();
    const int action = Uniform(0, 15);
    Act(action);
    QTest::qWait(Uniform(0, 2) == 0 ? Uniform(50, 400) : Uniform(0, 30));
    CloseErrorBoxes();
    Check();
  }

  // Pauses, lets the last encode finish and checks that it is the one shown.
  void Settle() {
    window_.timeline()->pause();
    if (!QTest::qWaitFor([&] { return !window_.opener()->isLoading(); }, 60000))
      return Fail("a load did not finish within 60 s");
    CloseErrorBoxes();
    if (!window_.session()->original()) return;
    const bool idle = QTest::qWaitFor(
        [&] {
          const auto& result = window_.encodeController()->lastResult();
          return !window_.encodeController()->isBusy() && result &&
                 SameEncode(result->options, window_.encodePanel()->options());
        },
        120000);
    if (!idle) return Fail("after the run the shown result is not the encode of the panel's options");
    if (window_.session()->outcome() != window_.encodeController()->lastResult())
      Fail("the session does not show the controller's last result");
    Check();
  }

 private:
  int Uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(random_); }

  void Log(const QString& what) {
    log_.push_back(QString("%1: %2").arg(steps_).arg(what));
    if (log_.size() > 12) log_.pop_front();
  }

  void Fail(const QString& why) {
    if (failed()) return;
    failure_ = QString("seed %1, step %2: %3\nlast actions:\n  %4")
                   .arg(seed_)
                   .arg(steps_)
                   .arg(why, log_.join("\n  "));
  }

  static bool SameEncode(const famc::EncoderOptions& a, const famc::EncoderOptions& b) {
    return a.qt == b.qt && a.qw == b.qw && a.qr == b.qr &&
           a.target_clusters == b.target_clusters && a.residual_mode == b.residual_mode &&
           a.improvements == b.improvements && a.threshold == b.threshold;
  }

  void SetSlider(const char* key) {
    QSlider* slider = window_.encodePanel()->optionSlider(key);
    if (!slider || !slider->isEnabled()) return;
    const int value = Uniform(slider->minimum(), std::min(slider->maximum(), 14));
    Log(QString("%1 = %2").arg(key).arg(value));
    slider->setValue(value);
  }

  void Act(int action) {
    famc::widgets::EncodePanel* panel = window_.encodePanel();
    switch (action) {
      case 0: return SetSlider("qr");
      case 1: return SetSlider("qt");
      case 2: return SetSlider("qw");
      case 3: {
        const int clusters = Uniform(0, 3) == 0 ? 0 : Uniform(2, 80);
        Log(QString("clusters = %1").arg(clusters));
        return panel->clusterSpinBox()->setValue(clusters);
      }
      case 4: {
        const int box = Uniform(0, 4);
        Log(QString("toggle improvement %1").arg(box + 1));
        return panel->improvementBox(box)->toggle();
      }
      case 5: {
        QComboBox* modes = panel->residualModeBox();
        const int index = Uniform(0, modes->count() - 1);
        Log("residual mode " + modes->itemText(index));
        return modes->setCurrentIndex(index);
      }
      case 6: {
        const int frame = Uniform(0, std::max(0, window_.timeline()->frameCount() - 1));
        Log(QString("frame %1").arg(frame));
        return window_.timeline()->setFrame(frame);
      }
      case 7:
        Log("play/pause");
        return window_.timeline()->togglePlay();
      case 8: {
        QComboBox* quantity = window_.heatmapPanel()->quantityBox();
        const int index = Uniform(0, quantity->count() - 1);
        Log("heat map " + quantity->itemText(index));
        return quantity->setCurrentIndex(index);
      }
      case 9: {
        QComboBox* policy = window_.heatmapPanel()->rangePolicyBox();
        const int index = Uniform(0, policy->count() - 1);
        Log("range " + policy->itemText(index));
        return policy->setCurrentIndex(index);
      }
      case 10:
      case 11:
        return Open(Uniform(0, 3) == 0 ? files_.large : files_.small);
      case 12:
      case 13:
        return Open(files_.broken.at(Uniform(0, static_cast<int>(files_.broken.size()) - 1)));
      case 14:
        return Export();
      default:
        Log("wait");
        QTest::qWait(Uniform(100, 800));
    }
  }

  void Open(const QString& path) {
    const bool started = window_.opener()->open(path);
    Log(QString("open %1%2").arg(QFileInfo(path).fileName(), started ? "" : " (refused: loading)"));
  }

  void Export() {
    const bool encoded = window_.session()->showsOutcome();
    const famc::Status status = window_.exporter()->exportScreenshot(
        files_.export_png, famc::widgets::ScreenshotViews::kBoth, 1, true);
    Log(QString("export (%1)").arg(status.ok() ? "ok" : QString::fromStdString(status.ToString())));
    if (status.ok()) {
      ++exports_;
      if (!QFile::exists(files_.export_png)) Fail("export reported success but wrote no file");
    } else if (status.message().empty()) {
      Fail("a failed export says nothing");
    } else if (encoded && window_.session()->original()) {
      Fail("export failed with a result shown: " + QString::fromStdString(status.ToString()));
    }
  }

  void OnLoadFinished(bool ok, const QString& path, const QString& message) {
    if (ok) {
      ++loads_succeeded_;
      expected_vertices_ = path == files_.large ? files_.large_vertices : files_.small_vertices;
      if (path != files_.small && path != files_.large) Fail(path + " was expected to fail");
    } else {
      ++loads_failed_;
      if (!message.contains(QFileInfo(path).fileName()) && !message.contains(path))
        Fail("the error for " + path + " does not name it: " + message);
      if (path == files_.small || path == files_.large) Fail("a valid file failed: " + message);
    }
  }

  // Answers the non-blocking error boxes a failed load leaves, as a user would.
  void CloseErrorBoxes() {
    for (QWidget* widget : QApplication::topLevelWidgets())
      if (auto* box = qobject_cast<QMessageBox*>(widget); box && box->isVisible()) box->close();
  }

  void Check() {
    longest_blocked_cpu_ms_ = std::max(longest_blocked_cpu_ms_, meter_.longestCpuMs());
    if (meter_.longestCpuMs() > kMaxBlockedCpuMs)
      Fail(QString("the GUI thread was busy for %1 ms of CPU without serving events")
               .arg(meter_.longestCpuMs()));
    bool served = false;
    QTimer::singleShot(0, &window_, [&served] { served = true; });
    if (!QTest::qWaitFor([&] { return served; }, kMaxQueuedEventMs))
      Fail("a queued event was not served within 20 s");
    const auto& original = window_.session()->original();
    if (expected_vertices_ > 0 && (!original || original->vertex_count != expected_vertices_))
      Fail("the original is not the last file that loaded");
    const auto& outcome = window_.session()->outcome();
    if (outcome && original &&
        (!outcome->decoded || outcome->decoded->vertex_count != original->vertex_count))
      Fail("the outcome shown does not belong to the original");
    if (window_.session()->decoded() && original &&
        window_.session()->decoded()->vertex_count != original->vertex_count)
      Fail("the decoded view does not match the original");
  }

  InspectorWindow& window_;
  StressFiles& files_;
  std::mt19937 random_;
  unsigned seed_;
  famc::widgets::StallMeter meter_;
  QStringList log_;
  QString failure_;
  int steps_ = 0, expected_vertices_ = 0;
  int loads_failed_ = 0, loads_succeeded_ = 0, exports_ = 0;
  double longest_blocked_cpu_ms_ = 0;
};

}  // namespace

class GuiStressTest : public QObject {
  Q_OBJECT

 private slots:
  void randomActionsKeepTheWindowResponsiveAndConsistent();
};

void GuiStressTest::randomActionsKeepTheWindowResponsiveAndConsistent() {
  const int seconds = EnvInt("FAMC_STRESS_SECONDS", 60);
  const unsigned seed = static_cast<unsigned>(EnvInt("FAMC_STRESS_SEED", 1));
  StressFiles files;
  QVERIFY(files.Write());
  InspectorWindow window(famc::widgets::ReadAnimationLoader());
  QVERIFY(famc::testing::ShowAndWait(window, QSize(1200, 760)));
  StressRun run(window, files, seed);
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < seconds * 1000LL && !run.failed()) run.Step();
  if (!run.failed()) run.Settle();
  std::printf("gui stress: seed %u, %d steps in %lld s, %d loads ok, %d failed as expected, %d "
              "exports, longest GUI-thread CPU without events %.0f ms\n",
              seed, run.steps(), static_cast<long long>(clock.elapsed() / 1000),
              run.loadsSucceeded(), run.loadsFailed(), run.exports(), run.longestBlockedCpuMs());
  QVERIFY2(!run.failed(), qPrintable(run.failure()));
  // The run must have exercised what it is for.
  QVERIFY2(run.loadsSucceeded() > 0 && run.loadsFailed() > 0,
           qPrintable(QString("seed %1: too few loads").arg(seed)));
}

QTEST_MAIN(GuiStressTest)
#include "gui_stress_test.moc"
