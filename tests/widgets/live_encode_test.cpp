// The inspector's live re-encode flow: load the sample, move qr, toggle an improvement, see the
// read-outs and the stream change; measure the longest GUI event-loop stall during a re-encode.
#include <QApplication>
#include <QCheckBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <ctime>

#include "famc/widgets/animation_loader.h"
#include "famc/widgets/animation_view.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/encode_panel.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/readouts_panel.h"
#include "gui_test_support.h"
#include "test_data.h"

using famc::widgets::EncodeOutcome;
using famc::widgets::InspectorWindow;

namespace {

// Records the longest gap between ticks of a 5 ms timer on the GUI thread.
class StallMeter : public QObject {
 public:
  StallMeter() {
    timer_.setInterval(5);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this,
            [this] { longest_ms_ = std::max(longest_ms_, clock_.restart()); });
    clock_.start();
    timer_.start();
  }
  qint64 longestMs() const { return longest_ms_; }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 longest_ms_ = 0;
};

bool Load(InspectorWindow& window, const std::filesystem::path& path) {
  QSignalSpy finished(&window, &InspectorWindow::loadFinished);
  if (!window.openPath(QString::fromStdString(path.string()))) return false;
  if (!QTest::qWaitFor([&] { return finished.count() == 1; }, 120000)) return false;
  return finished.first().at(0).toBool();
}

// Waits until the shown result satisfies `done` and no encode is running.
template <typename Done>
bool WaitForResult(InspectorWindow& window, Done done, int timeout_ms = 120000) {
  return QTest::qWaitFor(
      [&] {
        const auto& result = window.encodeController()->lastResult();
        return result && !window.encodeController()->isBusy() && done(*result);
      },
      timeout_ms);
}

// Longest stall while the window re-encodes after a qr change (-1: no result).
Stall MeasureStallOnQrChange(InspectorWindow& window, int new_qr) {
  StallMeter meter;
  window.encodePanel()->qrSlider()->setValue(new_qr);
  if (!WaitForResult(window, [new_qr](const EncodeOutcome& r) { return r.options.qr == new_qr; }))
    return {};
  QTest::qWait(50);  // the repaint after the result
  return {meter.longestWallMs(), meter.longestCpuMs()};
}

void CheckStall(const char* input, const Stall& stall) {
  std::printf("longest GUI stall during a re-encode of %s: %lld ms wall, %.1f ms GUI-thread CPU\n",
              input, static_cast<long long>(stall.wall_ms), stall.cpu_ms);
  QVERIFY(stall.wall_ms >= 0);
  QVERIFY2(stall.cpu_ms < 100, qPrintable(QString("GUI thread busy %1 ms").arg(stall.cpu_ms)));
  // The wall figure depends on the machine's load (other processes); it must stay bounded.
  QVERIFY2(stall.wall_ms < 1000, qPrintable(QString("stall %1 ms").arg(stall.wall_ms)));
}

}  // namespace

class LiveEncodeTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("famc-tests");
    QApplication::setApplicationName("live-encode-test");
  }

  void qrChangeUpdatesReadoutsAndDecodedView() {
    InspectorWindow window(famc::widgets::ReadAnimationLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(1200, 700)));
    QVERIFY(Load(window, famc::testing::SampleInput()));
    QVERIFY(WaitForResult(window, [](const EncodeOutcome&) { return true; }));
    const auto first = window.encodeController()->lastResult();
    QCOMPARE(window.decodedView()->animation(), first->decoded);
    const QString bpfv = window.readoutsPanel()->bpfvLabel()->text();
    const QString kg = window.readoutsPanel()->kgLabel()->text();
    QCOMPARE(bpfv, QString::number(first->stats.bpfv, 'f', 3));

    const int qr = window.encodePanel()->qrSlider()->value() - 4;
    window.encodePanel()->qrSlider()->setValue(qr);
    QVERIFY(WaitForResult(window, [qr](const EncodeOutcome& r) { return r.options.qr == qr; }));
    const auto second = window.encodeController()->lastResult();
    QVERIFY(second->stats.bpfv < first->stats.bpfv);
    QVERIFY(second->measures.kg > first->measures.kg);
    QVERIFY(window.readoutsPanel()->bpfvLabel()->text() != bpfv);
    QVERIFY(window.readoutsPanel()->kgLabel()->text() != kg);
    QCOMPARE(window.decodedView()->animation(), second->decoded);
  }

  void togglingAnImprovementChangesTheStream() {
    InspectorWindow window(famc::widgets::ReadAnimationLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(1200, 700)));
    QVERIFY(Load(window, famc::testing::SampleInput()));
    QVERIFY(WaitForResult(window, [](const EncodeOutcome&) { return true; }));
    const std::vector<uint8_t> improved = window.encodeController()->lastResult()->bytes;
    window.encodePanel()->improvementBox(4)->click();  // 3.5 cross product off
    QVERIFY(WaitForResult(
        window, [](const EncodeOutcome& r) { return !r.options.improvements.cross_product; }));
    QVERIFY(window.encodeController()->lastResult()->bytes != improved);
  }

  void codecErrorGoesToStatusBarAndKeepsResult() {
    InspectorWindow window(famc::widgets::ReadAnimationLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(1200, 700)));
    QVERIFY(Load(window, famc::testing::SampleInput()));
    QVERIFY(WaitForResult(window, [](const EncodeOutcome&) { return true; }));
    const auto good = window.encodeController()->lastResult();
    famc::EncoderOptions bad = window.encodePanel()->options();
    bad.dct_block = 1;  // no control for it: only setOptions can make it invalid
    window.encodePanel()->setOptions(bad);
    window.encodePanel()->qrSlider()->setValue(bad.qr + 1);
    QTRY_VERIFY_WITH_TIMEOUT(window.encodeStatusLabel()->text().startsWith("Encode failed") &&
                                 !window.encodeController()->isBusy(),
                             60000);
    QVERIFY(window.encodeStatusLabel()->text().contains("dct_block"));
    QCOMPARE(window.encodeController()->lastResult(), good);
    QCOMPARE(window.decodedView()->animation(), good->decoded);
  }

  void reencodeDoesNotStallTheGuiOnSample() {
    InspectorWindow window(famc::widgets::ReadAnimationLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(1200, 700)));
    QVERIFY(Load(window, famc::testing::SampleInput()));
    QVERIFY(WaitForResult(window, [](const EncodeOutcome&) { return true; }));
    CheckStall("the sample", MeasureStallOnQrChange(window, 5));
  }

  void reencodeDoesNotStallTheGuiOnDance() {
    const auto dance = famc::testing::SharedSequence("dance");
    if (!dance) QSKIP("../shared/data/dance is not available (set FAMC_UNPACKED_DATA)");
    InspectorWindow window(famc::widgets::ReadAnimationLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(1200, 700)));
    QVERIFY(Load(window, *dance));
    QVERIFY(WaitForResult(
        window, [](const EncodeOutcome&) { return true; }, 300000));
    CheckStall("dance", MeasureStallOnQrChange(window, 5));
  }
};

QTEST_MAIN(LiveEncodeTest)
#include "live_encode_test.moc"
