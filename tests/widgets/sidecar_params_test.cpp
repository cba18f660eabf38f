// Tune in the inspector, batch-encode with the CLI: the sidecar of an exported screenshot
// (x.json beside x.png) given to `famc encode --params x.json` gives the stream the inspector
// encoded, byte for byte (on the sample, and on cow when the shared data is there); the same
// through the famc-inspector binary's --export and --save-stream. Runs under the
// X server of the test (xvfb-run).
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <filesystem>
#include <span>

#include "famc/decoder.h"
#include "famc/io.h"
#include "famc/metrics.h"
#include "famc/option_table.h"
#include "famc/widgets/animation_loader.h"
#include "famc/widgets/animation_opener.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/encode_panel.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/session_export.h"
#include "gui_test_support.h"
#include "process_support.h"
#include "test_data.h"

using famc::widgets::InspectorWindow;

namespace {

using famc::testing::ProcessRun;
using famc::testing::RunProgram;

QByteArray ReadAll(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

QString Sample() { return QString::fromStdString(famc::testing::SampleInput().string()); }

}  // namespace

class SidecarParamsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    if (!std::filesystem::exists(famc::testing::SampleInput()))
      FAMC_QSKIP_OR_FAIL("the bundled sample is not built (famc_sample)");
  }

  void windowSidecarRepeatsTheStreamByteForByte_data() {
    QTest::addColumn<QString>("input");
    QTest::newRow("sample") << Sample();
    const auto cow = famc::testing::SharedSequence("cow");
    QTest::newRow("cow") << (cow ? QString::fromStdString(cow->string()) : QString());
  }

  void windowSidecarRepeatsTheStreamByteForByte() {
    QFETCH(QString, input);
    if (input.isEmpty())
      FAMC_QSKIP_OR_FAIL("the shared sequence cow is not available (FAMC_UNPACKED_DATA)");
    QTemporaryDir dir;
    InspectorWindow window(famc::widgets::ReadAnimationLoader());
    famc::EncoderOptions options = window.encodePanel()->options();
    options.qt = 10;
    options.target_clusters = 40;
    options.basis = famc::ControlPointBasis::kOriginAxes;  // options the old sidecar forgot
    options.cross_product_scale = famc::CrossProductScale::kRadius;
    options.seed = 5;
    window.encodePanel()->setOptions(options);
    QVERIFY(famc::testing::ShowAndWait(window, QSize(1100, 600)));
    QSignalSpy loaded(window.opener(), &famc::widgets::AnimationOpener::loadFinished);
    QVERIFY(window.opener()->open(input));
    QVERIFY(QTest::qWaitFor([&] { return loaded.count() == 1; }, 120000));
    QVERIFY(QTest::qWaitFor(
        [&] {
          const auto& result = window.encodeController()->lastResult();
          return result && !window.encodeController()->isBusy();
        },
        120000));
    const auto result = window.encodeController()->lastResult();
    QCOMPARE(result->options.seed, uint64_t{5});
    const QString png = dir.filePath("x.png");
    const famc::Status exported =
        window.exporter()->exportScreenshot(png, famc::widgets::ScreenshotViews::kBoth, 1);
    QVERIFY2(exported.ok(), exported.message().c_str());

    const QString stream = dir.filePath("c.famc");
    const ProcessRun encode = RunProgram(
        famc::testing::paths::FamcCli(),
        {"encode", input, "-o", stream, "--params", dir.filePath("x.json"), "-q"}, dir.path());
    QVERIFY2(encode.exit_code == 0, qPrintable(encode.output));
    const QByteArray bytes = ReadAll(stream);
    QCOMPARE(static_cast<size_t>(bytes.size()), result->bytes.size());
    QVERIFY2(bytes == QByteArray(reinterpret_cast<const char*>(result->bytes.data()),
                                 static_cast<qsizetype>(result->bytes.size())),
             "the CLI's stream differs from the inspector's");
  }

  // famc-inspector PATH --qt 10 --clusters 40 --export x.png --save-stream i.famc, then the
  // sidecar's own "reproduce" command: the same bytes as the inspector's stream.
  void inspectorExportSidecarRepeatsTheStream() {
    QTemporaryDir dir;
    const QString png = dir.filePath("x.png");
    const QString inspector_stream = dir.filePath("i.famc");
    const ProcessRun inspector = RunProgram(famc::testing::paths::Inspector(),
                                            {Sample(), "--qt", "10", "--clusters", "40", "--export",
                                             png, "--save-stream", inspector_stream},
                                            dir.path());
    QVERIFY2(inspector.exit_code == 0, qPrintable(inspector.output));
    const QJsonObject sidecar = QJsonDocument::fromJson(ReadAll(dir.filePath("x.json"))).object();
    const QJsonObject params = sidecar["params"].toObject();
    QCOMPARE(params["qt"].toInt(), 10);
    QCOMPARE(params["target_clusters"].toInt(), 40);
    QCOMPARE(params.size(), static_cast<qsizetype>(famc::OptionTable().size()));
    const QByteArray expected = ReadAll(inspector_stream);
    QVERIFY(!expected.isEmpty());
    QCOMPARE(static_cast<qint64>(expected.size()),
             static_cast<qint64>(sidecar["measures"].toObject()["bytes"].toDouble()));
    // Without --frame the export shows the frame of largest KG (frame 0 is the key frame).
    {
      auto original = famc::ReadAnimation(Sample().toStdString());
      QVERIFY(original.ok());
      auto decoded = famc::Decode(std::span<const uint8_t>(
          reinterpret_cast<const uint8_t*>(expected.constData()), expected.size()));
      QVERIFY(decoded.ok());
      auto analysis = famc::AnalyzeError(*original, decoded->animation, {}, true, false);
      QVERIFY(analysis.ok());
      int worst = 0;
      for (int f = 1; f < static_cast<int>(analysis->frames.size()); ++f) {
        if (analysis->frames[f].kg > analysis->frames[worst].kg) worst = f;
      }
      QVERIFY(worst > 0);
      QCOMPARE(sidecar["frame"].toInt(), worst);
    }

    // The sidecar's "reproduce": famc encode INPUT -o x.famc --params x.json.
    QStringList reproduce = sidecar["reproduce"].toString().split(' ');
    QCOMPARE(reproduce.value(0), QString("famc"));
    reproduce.removeFirst();
    QCOMPARE(reproduce, QStringList({"encode", Sample(), "-o", dir.filePath("x.famc"), "--params",
                                     dir.filePath("x.json")}));
    ProcessRun encode = RunProgram(famc::testing::paths::FamcCli(), reproduce << "-q", dir.path());
    QVERIFY2(encode.exit_code == 0, qPrintable(encode.output));
    QVERIFY2(ReadAll(dir.filePath("x.famc")) == expected,
             "famc encode --params x.json differs from the inspector's stream");
    // And the same stream as the CLI given the inspector's flags over the inspector's starting
    // point (EncodePanel::DefaultOptions: its qr and qw; qt and the cluster count are the flags').
    const famc::EncoderOptions start = famc::widgets::EncodePanel::DefaultOptions();
    const QString from_flags = dir.filePath("d.famc");
    encode = RunProgram(famc::testing::paths::FamcCli(),
                        {"encode", Sample(), "-o", from_flags, "--qr", QString::number(start.qr),
                         "--qw", QString::number(start.qw), "--qt", "10", "--clusters", "40", "-q"},
                        dir.path());
    QVERIFY2(encode.exit_code == 0, qPrintable(encode.output));
    QVERIFY(ReadAll(from_flags) == expected);
  }

  void inspectorSaveStreamNeedsAPath() {
    QTemporaryDir dir;
    const ProcessRun inspector = RunProgram(famc::testing::paths::Inspector(),
                                            {"--save-stream", dir.filePath("i.famc")}, dir.path());
    QCOMPARE(inspector.exit_code, 2);
    QVERIFY2(inspector.output.contains("--save-stream needs a PATH"), qPrintable(inspector.output));
    QVERIFY(!QFile::exists(dir.filePath("i.famc")));
  }
};

QTEST_MAIN(SidecarParamsTest)
#include "sidecar_params_test.moc"
