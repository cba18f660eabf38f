// Exporting the decoded animation and the .famc stream; the window's rate-control path.
#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <fstream>
#include <iterator>

#include "famc/io.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/decoded_export.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/encode_panel.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/session_export.h"
#include "gui_test_support.h"

using famc::widgets::DecodedExportFormat;
using famc::widgets::EncodeController;
using famc::widgets::EncodeOutcome;
using famc::widgets::InspectorWindow;

namespace {

std::vector<uint8_t> ReadBytes(const QString& path) {
  std::ifstream in(path.toStdString(), std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

famc::widgets::AnimationLoader NoLoader() {
  return famc::testing::FixedLoader(famc::NotFoundError("unused"));
}

}  // namespace

class DecodedExportTest : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<const famc::Animation> sphere_ =
      std::make_shared<const famc::Animation>(famc::testing::MakeRipplingSphere());
  std::shared_ptr<const EncodeOutcome> outcome_;

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("famc-tests");
    QApplication::setApplicationName("decoded-export-test");
    EncodeController controller;
    controller.setOriginal(sphere_);
    QSignalSpy ready(&controller, &EncodeController::resultReady);
    famc::EncoderOptions options;
    options.target_clusters = 6;
    controller.requestEncode(options);
    QVERIFY(ready.wait(30000));
    outcome_ = controller.lastResult();
    QVERIFY(outcome_ != nullptr);
  }

  void formatFollowsTheExtension() {
    using famc::widgets::DecodedExportFormatForPath;
    QCOMPARE(DecodedExportFormatForPath("/x/a.famc", false), DecodedExportFormat::kFamcStream);
    QCOMPARE(DecodedExportFormatForPath("/x/a.PC2", false), DecodedExportFormat::kPc2);
    QCOMPARE(DecodedExportFormatForPath("/x/frames", false), DecodedExportFormat::kObjFrames);
    QCOMPARE(DecodedExportFormatForPath("/x/frames", true), DecodedExportFormat::kPlyFrames);
    QCOMPARE(DecodedExportFormatForPath("/x/a.GLB", false), DecodedExportFormat::kGlb);
    QCOMPARE(DecodedExportFormatForPath("/x/a.gltf", true), DecodedExportFormat::kGltf);
  }

  void gltfExportsReadBackWithTheDecodedCounts() {
    QTemporaryDir dir;
    for (const auto& [name, format] : {std::pair{"decoded.glb", DecodedExportFormat::kGlb},
                                       std::pair{"decoded.gltf", DecodedExportFormat::kGltf}}) {
      const QString path = dir.filePath(name);
      QVERIFY(famc::widgets::ExportDecoded(*outcome_, format, path.toStdString()).ok());
      auto read = famc::ReadAnimation(path.toStdString());
      QVERIFY2(read.ok(), read.status().ToString().c_str());
      QCOMPARE(read->frame_count, outcome_->decoded->frame_count);
      QCOMPARE(read->vertex_count, outcome_->decoded->vertex_count);
      QVERIFY(read->triangles == outcome_->decoded->triangles);
      QCOMPARE(read->frame_rate, outcome_->decoded->frame_rate);
      QCOMPARE(ReadBytes(path).size() > 4 && ReadBytes(path)[0] == 'g',
               format == DecodedExportFormat::kGlb);
    }
  }

  void streamExportWritesTheEncodedBytes() {
    QTemporaryDir dir;
    const QString path = dir.filePath("out.famc");
    QVERIFY(famc::widgets::ExportDecoded(*outcome_, DecodedExportFormat::kFamcStream,
                                         path.toStdString())
                .ok());
    QVERIFY(ReadBytes(path) == outcome_->bytes);
  }

  void pc2ExportReadsBackAsTheDecodedAnimation() {
    QTemporaryDir dir;
    const QString path = dir.filePath("decoded.pc2");
    QVERIFY(famc::widgets::ExportDecoded(*outcome_, DecodedExportFormat::kPc2, path.toStdString())
                .ok());
    auto read = famc::ReadAnimation(path.toStdString());
    QVERIFY2(read.ok(), read.status().ToString().c_str());
    QCOMPARE(read->frame_count, outcome_->decoded->frame_count);
    QCOMPARE(read->vertex_count, outcome_->decoded->vertex_count);
    QCOMPARE(read->triangles.size(), outcome_->decoded->triangles.size());
    double max_difference = 0;
    for (size_t i = 0; i < read->positions.size(); ++i) {
      max_difference = std::max(
          max_difference, std::abs(double(read->positions[i]) - outcome_->decoded->positions[i]));
    }
    QVERIFY(max_difference < 1e-6);  // PC2 stores the float positions
  }

  void frameFolderExportWritesOneFilePerFrame() {
    QTemporaryDir dir;
    const QString folder = dir.filePath("frames");
    QVERIFY(famc::widgets::ExportDecoded(*outcome_, DecodedExportFormat::kPlyFrames,
                                         folder.toStdString())
                .ok());
    QCOMPARE(QDir(folder).entryList({"*.ply"}, QDir::Files).size(), outcome_->decoded->frame_count);
  }

  void refusesToOverwriteTheInput() {
    QTemporaryDir dir;
    const QString input = dir.filePath("input.pc2");
    QFile file(input);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("precious");
    file.close();
    const famc::Status status = famc::widgets::ExportDecoded(
        *outcome_, DecodedExportFormat::kPc2, input.toStdString(), input.toStdString());
    QCOMPARE(status.code(), famc::StatusCode::kInvalidArgument);
    QVERIFY(QString::fromStdString(status.message()).contains("overwrite the input"));
    QCOMPARE(ReadBytes(input), std::vector<uint8_t>({'p', 'r', 'e', 'c', 'i', 'o', 'u', 's'}));
    // A frame folder written into the input folder would mix with its frames.
    const famc::Status into =
        famc::widgets::ExportDecoded(*outcome_, DecodedExportFormat::kObjFrames,
                                     dir.filePath("sub").toStdString(), dir.path().toStdString());
    QCOMPARE(into.code(), famc::StatusCode::kInvalidArgument);
  }

  void unwritablePathIsAnError() {
    const famc::Status status = famc::widgets::ExportDecoded(
        *outcome_, DecodedExportFormat::kFamcStream, "/proc/famc-no-such-dir/out.famc");
    QVERIFY(!status.ok());
  }

  void windowExportNeedsAnEncodeResult() {
    InspectorWindow window(NoLoader());
    QTemporaryDir dir;
    const famc::Status before =
        window.exporter()->exportDecoded(dir.filePath("x.famc"), DecodedExportFormat::kFamcStream);
    QCOMPARE(before.code(), famc::StatusCode::kInvalidArgument);
    QSignalSpy ready(window.encodeController(), &EncodeController::resultReady);
    QVERIFY(window.session()->setOriginal(sphere_).ok());
    QVERIFY(ready.wait(30000));
    QVERIFY(window.exporter()
                ->exportDecoded(dir.filePath("x.famc"), DecodedExportFormat::kFamcStream)
                .ok());
    QVERIFY(ReadBytes(dir.filePath("x.famc")) == window.encodeController()->lastResult()->bytes);
  }

  void targetRateChoosesParametersAndShowsThem() {
    InspectorWindow window(NoLoader());
    QSignalSpy ready(window.encodeController(), &EncodeController::resultReady);
    QVERIFY(window.session()->setOriginal(sphere_).ok());
    QVERIFY(ready.wait(30000));
    const double fixed_bpfv = window.encodeController()->lastResult()->stats.bpfv;
    famc::widgets::EncodePanel* panel = window.encodePanel();
    const double target = fixed_bpfv * 1.25;
    panel->targetBpfvSpinBox()->setValue(target);
    panel->targetRateGroup()->setChecked(true);  // a user change: re-encodes under rate control
    QVERIFY(!panel->qrSlider()->isEnabled());
    QVERIFY(!panel->clusterSpinBox()->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(window.encodeController()->lastResult()->target_bpfv > 0, 60000);
    const auto& outcome = *window.encodeController()->lastResult();
    QVERIFY(outcome.stats.bpfv <= panel->targetBpfv() + 1e-9);
    QVERIFY(outcome.rate_candidates > 1);
    QCOMPARE(panel->qrSpinBox()->value(), outcome.options.qr);
    QCOMPARE(panel->qtSpinBox()->value(), outcome.options.qt);
    QCOMPARE(panel->clusterSpinBox()->value(), outcome.options.target_clusters);
    panel->targetRateGroup()->setChecked(false);
    QVERIFY(panel->qrSlider()->isEnabled());
    QCOMPARE(panel->targetBpfv(), 0.0);
  }

  void unreachableTargetFailsAndKeepsTheLastResult() {
    InspectorWindow window(NoLoader());
    QSignalSpy ready(window.encodeController(), &EncodeController::resultReady);
    QVERIFY(window.session()->setOriginal(sphere_).ok());
    QVERIFY(ready.wait(30000));
    const auto before = window.encodeController()->lastResult();
    QSignalSpy failed(window.encodeController(), &EncodeController::encodeFailed);
    window.encodePanel()->targetBpfvSpinBox()->setValue(0.05);
    window.encodePanel()->targetRateGroup()->setChecked(true);
    QVERIFY(failed.wait(60000));
    QCOMPARE(window.encodeController()->lastResult(), before);
  }
};

QTEST_MAIN(DecodedExportTest)
#include "decoded_export_test.moc"
