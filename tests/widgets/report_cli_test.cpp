// famc-inspector on the command line: a .glb opens with --fps and --animation reaching the
// reader; --report: a headless run writes a valid PDF and exits 0; a missing input or a wrong
// extension exits non-zero with a message naming the problem. Runs under the X server of the
// test (xvfb-run).
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <filesystem>

#include "famc/io.h"
#include "gui_test_support.h"
#include "report_support.h"
#include "test_data.h"

namespace {

struct Run {
  int exit_code = -1;
  QString output;  // stdout + stderr
};

Run RunInspector(const QStringList& arguments, const QString& settings_dir) {
  QProcess process;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("XDG_CONFIG_HOME", settings_dir);  // leave the user's window geometry alone
  process.setProcessEnvironment(env);
  process.setProcessChannelMode(QProcess::MergedChannels);
  process.start(FAMC_INSPECTOR_PATH, arguments);
  Run run;
  if (!process.waitForFinished(240000)) {
    process.kill();
    process.waitForFinished();
    run.output = "timed out";
    return run;
  }
  run.exit_code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
  run.output = QString::fromUtf8(process.readAll());
  return run;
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
    if (!std::filesystem::exists(sample)) QSKIP("the bundled sample is not built (famc_sample)");
    QTemporaryDir dir;
    const QString pdf = dir.filePath("report.pdf");
    const Run run = RunInspector(
        {"--report", pdf, QString::fromStdString(sample.string()), "--qr", "6"}, dir.path());
    QVERIFY2(run.exit_code == 0, qPrintable(run.output));
    QCOMPARE(famc::testing::FileHead(pdf, 4), QByteArray("%PDF"));
    if (!famc::testing::HasPoppler()) QSKIP("pdfinfo/pdftoppm (poppler-utils) not installed");
    QVERIFY(famc::testing::PdfPageCount(pdf) >= 1);
    const QStringList pages = famc::testing::RenderPdfPages(pdf, dir.path());
    QVERIFY(!pages.isEmpty());
    long coloured = 0;
    for (const QString& page : pages)
      coloured += famc::testing::CountPagePixels(QImage(page)).coloured;
    QVERIFY2(coloured > 2000, qPrintable(QString::number(coloured)));
  }

  void writesHtmlReportWithChosenFrames() {
    const std::filesystem::path sample = famc::testing::SampleInput();
    if (!std::filesystem::exists(sample)) QSKIP("the bundled sample is not built (famc_sample)");
    QTemporaryDir dir;
    const QString html = dir.filePath("report.html");
    const Run run = RunInspector({"--report", html, "--report-frames", "0,2", "--report-no-rd",
                                  "--mode", "original", QString::fromStdString(sample.string())},
                                 dir.path());
    QVERIFY2(run.exit_code == 0, qPrintable(run.output));
    QFile file(html);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(file.readAll());
    QCOMPARE(text.count("<img "), 3);  // two frames and the error plot, no RD chart
    QVERIFY(text.contains("Frame 2:"));
    QVERIFY(text.contains("3.5 cross product</th><td align=\"right\">off"));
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
