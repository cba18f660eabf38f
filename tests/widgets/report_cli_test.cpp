// famc-inspector on the command line: a .glb opens with --fps and --animation reaching the
// reader; --report: a headless run writes a valid PDF and exits 0; a missing input or a wrong
// extension exits non-zero with a message naming the problem; --benchmark-interaction measures
// every step and refuses bad arguments. Runs under the X server of the test (xvfb-run).
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <filesystem>

#include "famc/io.h"
#include "gui_test_support.h"
#include "process_support.h"
#include "report_support.h"
#include "test_data.h"

namespace {

using Run = famc::testing::ProcessRun;

Run RunInspector(const QStringList& arguments, const QString& settings_dir) {
  return famc::testing::RunProgram(famc::testing::paths::Inspector(), arguments, settings_dir);
}

}  // namespace

class ReportCliTest : public QObject {
  Q_OBJECT

 private slots:
  void opensAGlbFromTheCommandLine() {
    QTemporaryDir dir;
    const QString glb = dir.filePath("sphere.glb");
    QVERIFY(famc::WriteGltf(famc::testing::MakeRipplingSphere(), glb.toStdString()).ok());
    const QString png = dir.filePath("shot.png");
    Run run = RunInspector({glb, "--fps", "20", "--screenshot", png}, dir.path());
    QVERIFY2(run.exit_code == 0, qPrintable(run.output));
    QVERIFY(QImage(png).width() > 100);
    // The glTF options reach the reader: an unknown animation fails the load, a bad rate the
    // command line.
    run = RunInspector({glb, "--animation", "jump", "--screenshot", png}, dir.path());
    QCOMPARE(run.exit_code, 1);
    QVERIFY2(run.output.contains("no animation 'jump'"), qPrintable(run.output));
    run = RunInspector({glb, "--fps", "-3", "--screenshot", png}, dir.path());
    QCOMPARE(run.exit_code, 2);
    QVERIFY2(run.output.contains("--fps"), qPrintable(run.output));
  }

  void writesPdfReportHeadless() {
    const std::filesystem::path sample = famc::testing::SampleInput();
    if (!std::filesystem::exists(sample))
      FAMC_QSKIP_OR_FAIL("the bundled sample is not built (famc_sample)");
    QTemporaryDir dir;
    const QString pdf = dir.filePath("report.pdf");
    const Run run = RunInspector(
        {"--report", pdf, QString::fromStdString(sample.string()), "--qr", "6"}, dir.path());
    QVERIFY2(run.exit_code == 0, qPrintable(run.output));
    QCOMPARE(famc::testing::FileHead(pdf, 4), QByteArray("%PDF"));
    if (!famc::testing::HasPoppler())
      FAMC_QSKIP_OR_FAIL("pdfinfo/pdftoppm (poppler-utils) not installed");
    // Page 1, the worst frame, the median frame and the curve, the RD chart: one page each (page
    // 1's tables once overflowed onto a page of their own).
    QCOMPARE(famc::testing::PdfPageCount(pdf), 4);
    const QStringList pages = famc::testing::RenderPdfPages(pdf, dir.path());
    QVERIFY(!pages.isEmpty());
    long coloured = 0;
    for (const QString& page : pages)
      coloured += famc::testing::CountPagePixels(QImage(page)).coloured;
    QVERIFY2(coloured > 2000, qPrintable(QString::number(coloured)));
  }

  // --benchmark-interaction drives the window through every step and prints each figure; the
  // figures are times (not asserted), but each must have been measured and be consistent.
  void benchmarkInteractionPrintsEveryFigure() {
    const std::filesystem::path sample = famc::testing::SampleInput();
    if (!std::filesystem::exists(sample)) QSKIP("the bundled sample is not built (famc_sample)");
    QTemporaryDir dir;
    const Run run = RunInspector({"--benchmark-interaction", "--json", "--benchmark-repeats", "2",
                                  QString::fromStdString(sample.string())},
                                 dir.path());
    QVERIFY2(run.exit_code == 0, qPrintable(run.output));
    const qsizetype open = run.output.indexOf('{'), close = run.output.lastIndexOf('}');
    QVERIFY2(open >= 0 && close > open, qPrintable(run.output));
    const QJsonObject j =
        QJsonDocument::fromJson(run.output.mid(open, close - open + 1).toUtf8()).object();
    QCOMPARE(j["vertices"].toInt(), 2204);
    QVERIFY(j["first_view_s"].toDouble() >= j["load_s"].toDouble());
    QVERIFY(j["load_s"].toDouble() > 0);
    for (const char* change : {"qr", "qt", "clusters"}) {
      const QString key = QString(change) + "_change_s";
      QVERIFY2(j[key].toDouble() > 0, qPrintable(key));
      const QJsonObject runs = j[QString(change) + "_change_runs"].toObject();
      QCOMPARE(runs["seconds"].toArray().size(), 2);
      // From the change to the view: at least the encode of that outcome.
      QVERIFY(runs["seconds"].toArray()[0].toDouble() >= runs["encode_s"].toArray()[0].toDouble());
    }
    QVERIFY(j["max_stall_ms"].toDouble() >= 0);
    // The longest stall of each step; max_stall_ms is the largest after the first view.
    const QJsonObject stalls = j["stall_ms_by_step"].toObject();
    double largest = 0;
    for (const char* step : {"load", "qr", "qt", "clusters", "cancel", "playback"}) {
      QVERIFY2(stalls.contains(step), step);
      if (QString(step) != "load") largest = std::max(largest, stalls[step]["wall"].toDouble());
    }
    QCOMPARE(j["max_stall_ms"].toDouble(), largest);
    QVERIFY(j["playback_fps"].toDouble() > 0);
    QVERIFY(j["cancel_ms"].toDouble() >= 0);
  }

  void benchmarkInteractionRejectsBadArguments() {
    QTemporaryDir dir;
    const Run no_path = RunInspector({"--benchmark-interaction"}, dir.path());
    QCOMPARE(no_path.exit_code, 2);
    QVERIFY2(no_path.output.contains("needs a PATH"), qPrintable(no_path.output));
    const Run repeats = RunInspector(
        {"--benchmark-interaction", "--benchmark-repeats", "0", "sample.pc2"}, dir.path());
    QCOMPARE(repeats.exit_code, 2);
    QVERIFY2(repeats.output.contains("--benchmark-repeats"), qPrintable(repeats.output));
    const Run missing =
        RunInspector({"--benchmark-interaction", dir.filePath("missing.pc2")}, dir.path());
    QCOMPARE(missing.exit_code, 1);
    QVERIFY2(missing.output.contains("missing.pc2"), qPrintable(missing.output));
  }

  void writesHtmlReportWithChosenFrames() {
    const std::filesystem::path sample = famc::testing::SampleInput();
    if (!std::filesystem::exists(sample))
      FAMC_QSKIP_OR_FAIL("the bundled sample is not built (famc_sample)");
    QTemporaryDir dir;
    const QString html = dir.filePath("report.html");
    const Run run = RunInspector({"--report", html, "--report-frames", "0,2", "--report-no-rd",
                                  "--mode", "original", QString::fromStdString(sample.string())},
                                 dir.path());
    QVERIFY2(run.exit_code == 0, qPrintable(run.output));
    QFile file(html);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(file.readAll());
    // The thumbnail, the worst, magnified and median views, the error plot and the two frames
    // asked for; no RD chart.
    QCOMPARE(text.count("<img "), 4 + 1 + 2);
    QVERIFY(text.contains("Frame 2:"));
    QVERIFY(text.contains("3.5 Cross product</th><td align=\"right\">off"));
  }

  void missingInputExitsOneNamingTheFile() {
    QTemporaryDir dir;
    const QString missing = dir.filePath("no-such-animation.pc2");
    const QString pdf = dir.filePath("report.pdf");
    const Run run = RunInspector({"--report", pdf, missing}, dir.path());
    QCOMPARE(run.exit_code, 1);
    QVERIFY2(run.output.contains("no-such-animation.pc2"), qPrintable(run.output));
    QVERIFY(!QFile::exists(pdf));
  }

  void wrongExtensionIsRefusedBeforeLoading() {
    QTemporaryDir dir;
    const Run run =
        RunInspector({"--report", dir.filePath("report.docx"), "whatever.pc2"}, dir.path());
    QCOMPARE(run.exit_code, 2);
    QVERIFY2(run.output.contains("docx"), qPrintable(run.output));
  }

  void badEncoderOptionIsRefused() {
    QTemporaryDir dir;
    const Run run =
        RunInspector({"--report", dir.filePath("r.pdf"), "--qr", "many", "x.pc2"}, dir.path());
    QCOMPARE(run.exit_code, 2);
    QVERIFY2(run.output.contains("--qr"), qPrintable(run.output));
  }
};

QTEST_GUILESS_MAIN(ReportCliTest)
#include "report_cli_test.moc"
