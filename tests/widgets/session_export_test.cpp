// SessionExport: the screenshot context and files come from the session and the views; the
// decoded export and the report need an outcome; files are written where asked.
#include <vtkCamera.h>

#include <QApplication>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <QVBoxLayout>

#include "famc/widgets/animation_view.h"
#include "famc/widgets/comparison_views.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/session_export.h"
#include "gui_test_support.h"

using namespace famc::widgets;

class SessionExportTest : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<const famc::Animation> sphere_ =
      famc::testing::Shared(famc::testing::MakeRipplingSphere(12, 16, 5));

  // A window with the views following `session`, shown.
  struct Fixture {
    QWidget window;
    InspectionSession session;
    ComparisonViews* views = new ComparisonViews(&window);
    SessionExport exporter{&session, views, nullptr, &window};
    Fixture() {
      views->setSession(&session);
      (new QVBoxLayout(&window))->addWidget(views);
    }
  };

  static QJsonObject ReadJson(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return {};
    return QJsonDocument::fromJson(file.readAll()).object();
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("famc-tests");
    QApplication::setApplicationName("session-export-test");
  }

  void screenshotContextRecordsTheSessionAndTheCamera() {
    Fixture f;
    QVERIFY(f.session.setOriginal(sphere_, "/data/sphere.pc2").ok());
    QVERIFY(f.session.setOutcome(famc::testing::SyntheticOutcome(sphere_)).ok());
    HeatmapSettings settings;
    settings.quantity = HeatmapQuantity::kDisplacement;
    f.session.setHeatmap(settings);
    f.session.setFrame(3);
    const ScreenshotContext context = f.exporter.screenshotContext(ScreenshotViews::kDecoded, 2);
    QCOMPARE(context.input, QString("/data/sphere.pc2"));
    QCOMPARE(context.frame, 3);
    QCOMPARE(context.scale, 2);
    QCOMPARE(context.outcome, f.session.outcome().get());
    QVERIFY(context.heatmap == settings);
    QVERIFY(context.colour_range == f.session.heatmapRange());
    QVERIFY(context.camera.has_value());
    const double* position = f.views->originalView()->camera()->GetPosition();
    QCOMPARE(context.camera->position[2], position[2]);
  }

  void exportsOneViewWithItsSidecar() {
    Fixture f;
    QVERIFY(famc::testing::ShowAndWait(f.window, QSize(640, 320)));
    QVERIFY(f.session.setOriginal(sphere_).ok());
    f.session.setFrame(2);
    QTemporaryDir dir;
    const famc::Status status = f.exporter.exportScreenshot(dir.filePath("{views}_f{frame}.png"),
                                                      ScreenshotViews::kOriginal, 1);
    QVERIFY2(status.ok(), status.ToString().c_str());
    const QImage image(dir.filePath("original_f0002.png"));
    QCOMPARE(image.size(), f.views->originalView()->size() * f.views->devicePixelRatio());
    const QJsonObject json = ReadJson(dir.filePath("original_f0002.json"));
    QCOMPARE(json["frame"].toInt(), 2);
    QVERIFY(!json.contains("measures"));  // nothing encoded
  }

  void decodedExportAndReportNeedAnOutcome() {
    Fixture f;
    QVERIFY(f.session.setOriginal(sphere_, "/data/sphere.pc2").ok());
    QTemporaryDir dir;
    const famc::Status decoded =
        f.exporter.exportDecoded(dir.filePath("x.famc"), DecodedExportFormat::kFamcStream);
    QCOMPARE(decoded.code(), famc::StatusCode::kInvalidArgument);
    const famc::Status report = f.exporter.exportReport(dir.filePath("r.html"), ReportOptions{});
    QVERIFY(!report.ok());
    QVERIFY(QString::fromStdString(report.message()).contains("no encode result"));
    QVERIFY(!QFile::exists(dir.filePath("r.html")));
  }

  void writesTheReportOfTheSessionsOutcome() {
    Fixture f;
    QVERIFY(famc::testing::ShowAndWait(f.window, QSize(640, 320)));
    QVERIFY(f.session.setOriginal(sphere_).ok());
    QVERIFY(f.session.setOutcome(famc::testing::SyntheticOutcome(sphere_)).ok());
    f.session.setFrame(1);
    QTemporaryDir dir;
    ReportOptions options;
    options.frames = {0, 4};
    const famc::Status status = f.exporter.exportReport(dir.filePath("r.html"), options);
    QVERIFY2(status.ok(), status.ToString().c_str());
    QFile file(dir.filePath("r.html"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QString html = QString::fromUtf8(file.readAll());
    QCOMPARE(html.count("<img "), 2 + 1);  // two frames and the error plot (no RD chart)
    QCOMPARE(f.session.frame(), 1);        // restored
    QVERIFY(f.session.heatmap().quantity == HeatmapQuantity::kNone);
  }
};

QTEST_MAIN(SessionExportTest)
#include "session_export_test.moc"
