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
#include <cstdio>
#include <ctime>

#include "famc/widgets/animation_loader.h"
#include "famc/widgets/animation_opener.h"
#include "famc/widgets/animation_view.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/encode_panel.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/readouts_panel.h"
#include "famc/widgets/stall_meter.h"
#include "gui_test_support.h"
#include "test_data.h"

using famc::widgets::EncodeOutcome;
using famc::widgets::InspectorWindow;

namespace {

struct Stall {
  double wall_ms = -1;
  double cpu_ms = -1;
  qint64 latency_ms = -1;  // from the slider change until the window has shown the new result
  double encode_ms = -1, decode_ms = -1, measure_ms = -1;  // of that result
};

bool Load(InspectorWindow& window, const std::filesystem::path& path) {
  QSignalSpy finished(window.opener(), &famc::widgets::AnimationOpener::loadFinished);
  if (!window.opener()->open(QString::fromStdString(path.string()))) return false;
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
  famc::widgets::StallMeter meter;
  QElapsedTimer since_change;
  qint64 latency_ms = -1;
  // Connected after the window's own slot, so it runs once the window has shown the result.
  QMetaObject::Connection shown =
      QObject::connect(window.encodeController(), &famc::widgets::EncodeController::resultReady,
                       &window, [&](qint64) {
                         if (window.encodeController()->lastResult()->options.qr == new_qr)
                           latency_ms = since_change.elapsed();
                       });
  since_change.start();
  window.encodePanel()->qrSlider()->setValue(new_qr);
  const bool done =
      WaitForResult(window, [new_qr](const EncodeOutcome& r) { return r.options.qr == new_qr; });
  QObject::disconnect(shown);
  if (!done) return {};
  QTest::qWait(50);  // the repaint after the result
  const auto& result = *window.encodeController()->lastResult();
  return {meter.longestWallMs(),      meter.longestCpuMs(),        latency_ms,
          result.stats.seconds * 1e3, result.decode_seconds * 1e3, result.measure_seconds * 1e3};
}

// The wall-clock stall is printed, not asserted (it counts waits for a core on a loaded machine:
// `famc-inspector --benchmark-interaction` reports it); the GUI thread's own work inside one gap
// must stay under 100 ms of its CPU time everywhere.
void CheckStall(const char* input, const Stall& stall) {
  std::printf("longest GUI stall during a re-encode of %s: %.1f ms wall, %.1f ms GUI-thread CPU\n",
              input, stall.wall_ms, stall.cpu_ms);
  std::printf(
      "quantiser-change latency on %s (qr slider to the new result shown): %lld ms (encode %.0f "
      "ms, decode %.0f ms beside measures %.0f ms)\n",
      input, static_cast<long long>(stall.latency_ms), stall.encode_ms, stall.decode_ms,
      stall.measure_ms);
  QVERIFY(stall.wall_ms >= 0);
  QVERIFY(stall.latency_ms >= 0);
  QVERIFY2(stall.cpu_ms < 100, qPrintable(QString("GUI thread busy %1 ms").arg(stall.cpu_ms)));
}

}  // namespace

class LiveEncodeTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("famc-tests");
    QApplication::setApplicationName("live-encode-test");
  }

  void stallMeterSeesABlockedEventLoop() {
    famc::widgets::StallMeter meter;
    QTest::qWait(30);
    // The GUI thread busy for 120 ms of its own CPU time (wall time is longer on a loaded machine).
    auto thread_cpu_ms = [] {
      timespec t{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
      return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
    };
    const double start = thread_cpu_ms();
    volatile double sink = 0;
    while (thread_cpu_ms() - start < 120) sink = sink + 1;
    QTest::qWait(30);
    QVERIFY2(meter.longestWallMs() >= 110, qPrintable(QString::number(meter.longestWallMs())));
    QVERIFY2(meter.longestCpuMs() >= 110, qPrintable(QString::number(meter.longestCpuMs())));
    meter.reset();
    QCOMPARE(meter.longestWallMs(), 0.0);
    QCOMPARE(meter.longestCpuMs(), 0.0);
  }

  void qrChangeUpdatesReadoutsAndDecodedView() {
    InspectorWindow window(famc::widgets::ReadAnimationLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(1200, 700)));
    QVERIFY(Load(window, famc::testing::SampleInput()));
    QVERIFY(WaitForResult(window, [](const EncodeOutcome&) { return true; }));
    const auto first = window.encodeController()->lastResult();
    QCOMPARE(window.decodedView()->animation(), first->decoded);
    const QString bpfv = window.readoutsPanel()->bpfvNoKeyLabel()->text();
    const QString kg = window.readoutsPanel()->kgLabel()->text();
    QCOMPARE(bpfv, QString::number(first->stats.bpfv_no_key, 'f', 4));

    const int qr = window.encodePanel()->qrSlider()->value() - 4;
    window.encodePanel()->qrSlider()->setValue(qr);
    QVERIFY(WaitForResult(window, [qr](const EncodeOutcome& r) { return r.options.qr == qr; }));
    const auto second = window.encodeController()->lastResult();
    QVERIFY2(second->stats.bpfv < first->stats.bpfv,
             qPrintable(QString("%1 -> %2").arg(first->stats.bpfv).arg(second->stats.bpfv)));
    QVERIFY(second->measures.kg > first->measures.kg);
    QVERIFY2(window.readoutsPanel()->bpfvNoKeyLabel()->text() != bpfv, qPrintable(bpfv));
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
    bad.dct_block = 1;  // the panel's controls clamp to the table's ranges: request it directly
    window.encodeController()->requestEncode(bad);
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
    if (!dance) FAMC_QSKIP_OR_FAIL("../shared/data/dance is not available (set FAMC_UNPACKED_DATA)");
    InspectorWindow window(famc::widgets::ReadAnimationLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(1200, 700)));
    QVERIFY(Load(window, *dance));
    QVERIFY(WaitForResult(
        window, [](const EncodeOutcome&) { return true; }, 300000));
    const Stall stall = MeasureStallOnQrChange(window, 5);
    CheckStall("dance", stall);
    // Issue 5 asks for under 1 s on an idle machine; CI shares its two cores with the suite, so
    // the bound here is looser and the figure is printed (the note quotes an idle run).
    QVERIFY2(stall.latency_ms < 3000, qPrintable(QString("latency %1 ms").arg(stall.latency_ms)));
  }
};

QTEST_MAIN(LiveEncodeTest)
#include "live_encode_test.moc"
