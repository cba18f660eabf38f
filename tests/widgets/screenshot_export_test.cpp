// Screenshot export: scaled renders, side-by-side composition, PNG + JSON sidecar written
// atomically, and the window's export with the encode's parameters and measures (the names and
// the sidecar's contents are tested without a display in tests/inspector_core).
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include "famc/widgets/animation_view.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/screenshot_export.h"
#include "famc/widgets/session_export.h"
#include "famc/widgets/timeline_widget.h"
#include "gui_test_support.h"

using namespace famc::widgets;

namespace {
QJsonObject ReadJson(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(file.readAll()).object();
}
}  // namespace

class ScreenshotExportTest : public QObject {
  Q_OBJECT

 private:
  famc::Animation sphere_ = famc::testing::MakeRipplingSphere(16, 24, 6);

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("famc-tests");
    QApplication::setApplicationName("screenshot-export-test");
  }

  void rendersAtTwiceTheSize() {
    QWidget window;  // the view is a child, as in the inspector
    auto* view_ptr = new AnimationView(&window);
    AnimationView& view = *view_ptr;
    view.setGeometry(0, 0, 200, 150);
    QVERIFY(famc::testing::ShowAndWait(window, QSize(240, 180)));
    QVERIFY(view.setAnimation(std::make_shared<const famc::Animation>(sphere_)).ok());
    view.resetCamera();
    const auto one = RenderViewAtScale(view, 1);
    const auto two = RenderViewAtScale(view, 2);
    QVERIFY(one.ok() && two.ok());
    QCOMPARE(two->size(), one->size() * 2);
    QCOMPARE(view.size(), QSize(200, 150));  // restored
    // The surface covers about the same share of both images.
    const QColor background = famc::testing::BackgroundColour(kViewBackground.data());
    const double share_one = famc::testing::CountPixelsUnlike(*one, background, 8) /
                             static_cast<double>(one->width() * one->height());
    const double share_two = famc::testing::CountPixelsUnlike(*two, background, 8) /
                             static_cast<double>(two->width() * two->height());
    QVERIFY(share_one > 0.05);
    QVERIFY(std::abs(share_one - share_two) < 0.1);
    QVERIFY(!RenderViewAtScale(view, 3).ok());
  }

  void composesSideBySide() {
    QImage left(30, 20, QImage::Format_RGBA8888);
    left.fill(Qt::red);
    QImage right(40, 10, QImage::Format_RGBA8888);
    right.fill(Qt::blue);
    const QImage both = ComposeSideBySide(left, right, 4, Qt::black);
    QCOMPARE(both.size(), QSize(74, 20));
    QCOMPARE(both.pixelColor(5, 5), QColor(Qt::red));
    QCOMPARE(both.pixelColor(32, 5), QColor(Qt::black));
    QCOMPARE(both.pixelColor(50, 10), QColor(Qt::blue));
    QCOMPARE(both.pixelColor(50, 1), QColor(Qt::black));  // shorter image centred
  }

  void savesPngAndSidecar() {
    QTemporaryDir dir;
    const QString path = dir.filePath("shot.png");
    QImage image(16, 8, QImage::Format_RGBA8888);
    image.fill(Qt::green);
    QVERIFY(SaveScreenshot(image, QJsonObject{{"frame", 3}}, path).ok());
    QCOMPARE(QImage(path).size(), QSize(16, 8));
    QCOMPARE(ReadJson(dir.filePath("shot.json"))["frame"].toInt(), 3);
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 2);  // no temporaries left
  }

  void unwritableFolderIsAnError() {
    QImage image(4, 4, QImage::Format_RGBA8888);
    image.fill(Qt::green);
    const famc::Status status =
        SaveScreenshot(image, QJsonObject{}, "/nonexistent-folder/shot.png");
    QVERIFY(!status.ok());
    QVERIFY(QString::fromStdString(status.message()).contains("/nonexistent-folder/shot.png"));
  }

  void windowExportsBothViewsWithMeasures() {
    InspectorWindow window([](const std::filesystem::path&, const famc::ProgressContext&) {
      return famc::StatusOr<famc::Animation>(famc::NotFoundError("unused"));
    });
    QVERIFY(famc::testing::ShowAndWait(window, QSize(1100, 600)));
    QVERIFY(window.session()->setOriginal(famc::testing::Shared(sphere_)).ok());
    QVERIFY(
        QTest::qWaitFor([&] { return window.encodeController()->lastResult() != nullptr; }, 60000));
    window.timeline()->setFrame(2);
    QTemporaryDir dir;
    const QString path = dir.filePath("both.png");
    const famc::Status status =
        window.exporter()->exportScreenshot(path, ScreenshotViews::kBoth, 2);
    QVERIFY2(status.ok(), status.message().c_str());
    const QImage image(path);
    const QSize left = window.originalView()->size() * 2;
    const QSize right = window.decodedView()->size() * 2;
    QCOMPARE(image.width(), left.width() + right.width() + 8);
    const QJsonObject json = ReadJson(dir.filePath("both.json"));
    QCOMPARE(json["frame"].toInt(), 2);
    QCOMPARE(json["scale"].toInt(), 2);
    QCOMPARE(json["views"].toString(), QString("both"));
    QCOMPARE(json["camera"].toObject()["position"].toArray().size(), 3);
    const auto& result = *window.encodeController()->lastResult();
    QCOMPARE(json["measures"].toObject()["kg_percent"].toDouble(), result.measures.kg);
    QCOMPARE(json["parameters"].toObject()["qr"].toInt(), result.options.qr);
    // A templated name is expanded with the same context.
    const famc::Status templated = window.exporter()->exportScreenshot(
        dir.filePath("{input}_f{frame}_{views}@{scale}x_qr{qr}.png"), ScreenshotViews::kDecoded, 1);
    QVERIFY2(templated.ok(), templated.message().c_str());
    const QString expanded =
        dir.filePath(QString("animation_f0002_decoded@1x_qr%1.png").arg(result.options.qr));
    QVERIFY2(QFile::exists(expanded), qPrintable(expanded));
    QVERIFY(QFile::exists(SidecarPath(expanded)));
  }
};

QTEST_MAIN(ScreenshotExportTest)
#include "screenshot_export_test.moc"
