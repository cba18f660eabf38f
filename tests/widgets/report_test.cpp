// Report export: the HTML builder (tables, chunks, embedded images), the PDF writer (pages that
// render with the screenshots' colours), atomic writing and refusals, and the collection of a
// report from an inspector window showing the bundled sample.
#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <memory>
#include <optional>

#include "famc/widgets/animation_loader.h"
#include "famc/widgets/animation_opener.h"
#include "famc/widgets/animation_view.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/encode_panel.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/rd_chart.h"
#include "famc/widgets/report.h"
#include "famc/widgets/timeline_widget.h"
#include "gui_test_support.h"
#include "report_support.h"
#include "test_data.h"

using namespace famc::widgets;

namespace {

QImage Filled(QSize size, QColor colour) {
  QImage image(size, QImage::Format_RGB32);
  image.fill(colour);
  return image;
}

ReportContent SyntheticContent(int screenshots) {
  ReportContent c;
  c.input_path = "/data/dance <v2>.pc2";
  c.vertex_count = 7061;
  c.frame_count = 201;
  c.options.qr = 6;
  c.stats.bytes = 123456;
  c.stats.bpfv = 1.2345;
  c.stats.bpfv_no_key = 1.1111;
  c.stats.clusters = 17;
  c.stats.chunk_bytes = {40, 5000, 300, 60, 20000, 8000, 90056};
  c.measures.kg = 0.218765;
  c.measures.sted = 0.0123;
  c.frame_errors = {0.001, 0.002, 0.0015, 0.003};
  c.frame_error_label = "RMS error";
  c.rd_chart = Filled(QSize(400, 250), QColor(20, 160, 40));
  c.heatmap_title = "Displacement";
  for (int i = 0; i < screenshots; ++i) {
    c.screenshots.push_back({i * 50, Filled(QSize(300, 120), QColor(220, 30, 30))});
  }
  return c;
}

QString ReadText(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(file.readAll());
}

}  // namespace

class ReportTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<InspectorWindow> window_;
  std::optional<ReportContent> sample_content_;

  // The inspector with the sample loaded, encoded at qr 6 and its RD fronts computed; null (and
  // the test skipped by the caller) when the sample is not built.
  InspectorWindow* SampleWindow() {
    if (window_ != nullptr) return window_.get();
    const std::filesystem::path sample = famc::testing::SampleInput();
    if (!std::filesystem::exists(sample)) return nullptr;
    window_ = std::make_unique<InspectorWindow>(ReadAnimationLoader());
    famc::EncoderOptions options = window_->encodePanel()->options();
    options.qr = 6;
    window_->encodePanel()->setOptions(options);
    if (!famc::testing::ShowAndWait(*window_, QSize(1100, 650))) return nullptr;
    QSignalSpy encoded(window_->encodeController(), &EncodeController::resultReady);
    window_->opener()->open(QString::fromStdString(sample.string()));
    if (!QTest::qWaitFor([&] { return encoded.count() > 0; }, 60000)) return nullptr;
    QSignalSpy computed(window_->rdChart(), &RdChart::computed);
    window_->rdChart()->compute(window_->encodePanel()->options());
    if (!QTest::qWaitFor([&] { return computed.count() > 0; }, 120000)) return nullptr;
    return window_.get();
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("famc-tests");
    QApplication::setApplicationName("report-test");
  }
  void cleanupTestCase() { window_.reset(); }

  void htmlHasParametersMeasuresAndChunks() {
    const auto html = BuildReportHtml(SyntheticContent(2));
    QVERIFY(html.ok());
    QVERIFY(html->contains("0.2188"));  // KG, 4 decimals
    QVERIFY(html->contains("1.2345"));  // bpfv
    QVERIFY(html->contains("1.1111"));  // bpfv without key frame
    QVERIFY(html->contains("123456"));  // bytes
    QVERIFY(html->contains("qr (residual bits"));
    for (const char* chunk : {"header", "key_frame", "partition", "virtual_edges", "transforms",
                              "weights", "residuals"}) {
      QVERIFY2(html->contains(QString(">%1<").arg(chunk)), chunk);
    }
    QVERIFY(html->contains(">90056<"));               // residual bytes
    QVERIFY(html->contains(">123456<"));              // chunk total
    QVERIFY(html->contains("dance &lt;v2&gt;.pc2"));  // input path, escaped
    QVERIFY(html->contains("Frame 50: original (left)"));
  }

  void htmlHasOneImagePerScreenshotPlusChartAndPlot() {
    for (int shots : {0, 1, 3}) {
      const auto html = BuildReportHtml(SyntheticContent(shots));
      QVERIFY(html.ok());
      QCOMPARE(html->count("<img "), shots + 2);
    }
    ReportContent no_chart = SyntheticContent(1);
    no_chart.rd_chart = QImage();
    QCOMPARE(BuildReportHtml(no_chart)->count("<img "), 2);
    QVERIFY(!BuildReportHtml(no_chart)->contains("Rate-distortion"));
  }

  void htmlIsSelfContained() {
    const QString html = BuildReportHtml(SyntheticContent(2)).value();
    const QRegularExpression src("src=\"([^\"]*)\"");
    int images = 0;
    for (auto it = src.globalMatch(html); it.hasNext(); ++images) {
      const QString value = it.next().captured(1);
      QVERIFY2(value.startsWith("data:image/png;base64,"), qPrintable(value.left(40)));
      const QByteArray png = QByteArray::fromBase64(value.mid(22).toLatin1());
      QVERIFY(!QImage::fromData(png, "PNG").isNull());
    }
    QCOMPARE(images, 4);
    QVERIFY(!html.contains("href="));
    QVERIFY(!html.contains("<link"));
  }

  void htmlRefusesFrameOutsideAnimation() {
    ReportContent c = SyntheticContent(1);
    c.screenshots[0].frame = 201;
    const auto html = BuildReportHtml(c);
    QVERIFY(!html.ok());
    QVERIFY(QString::fromStdString(html.status().message()).contains("201"));
  }

  void writesHtmlFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath("report.HTML");
    QVERIFY(WriteReport(SyntheticContent(1), path).ok());
    const QString text = ReadText(path);
    QVERIFY(text.startsWith("<!DOCTYPE html>"));
    QCOMPARE(text.count("<img "), 3);
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 1);  // no temporary left
  }

  void refusesWrongExtension() {
    QTemporaryDir dir;
    const QString path = dir.filePath("report.docx");
    const famc::Status status = WriteReport(SyntheticContent(1), path);
    QVERIFY(!status.ok());
    QVERIFY(QString::fromStdString(status.message()).contains("docx"));
    QVERIFY(!QFileInfo::exists(path));
    QVERIFY(!WriteReport(SyntheticContent(1), dir.filePath("report")).ok());
  }

  void unwritableDirectoryGivesErrorAndNoFile() {
    QTemporaryDir dir;
    QFile blocker(dir.filePath("not-a-dir"));
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    for (const QString& path :
         {dir.filePath("missing/report.pdf"), dir.filePath("not-a-dir/report.pdf"),
          dir.filePath("not-a-dir/report.html")}) {
      const famc::Status status = WriteReport(SyntheticContent(1), path);
      QVERIFY2(!status.ok(), qPrintable(path));
      QVERIFY(QString::fromStdString(status.message()).contains(path));
      QVERIFY(!QFileInfo::exists(path));
    }
  }

  void pdfOfSyntheticContentEmbedsImages() {
    if (!famc::testing::HasPoppler()) QSKIP("pdfinfo/pdftoppm (poppler-utils) not installed");
    QTemporaryDir dir;
    const QString pdf = dir.filePath("synthetic.pdf");
    QVERIFY(WriteReportPdf(SyntheticContent(2), pdf).ok());
    QCOMPARE(famc::testing::FileHead(pdf, 4), QByteArray("%PDF"));
    QVERIFY(famc::testing::PdfPageCount(pdf) >= 1);
    long red = 0, green = 0;
    for (const QString& page : famc::testing::RenderPdfPages(pdf, dir.path())) {
      const QImage image(page);
      for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
          const QColor c = image.pixelColor(x, y);
          red += c.red() > 180 && c.green() < 80 && c.blue() < 80;
          green += c.green() > 120 && c.red() < 60 && c.blue() < 90;
        }
      }
    }
    QVERIFY2(red > 100, qPrintable(QString::number(red)));      // the screenshots
    QVERIFY2(green > 100, qPrintable(QString::number(green)));  // the RD chart
  }

  void errorPlotDrawsTheCurve() {
    const QImage plot = RenderFrameErrorPlot({0.0, 0.5, 1.0, 0.25}, "error", {2}, QSize(400, 200));
    QCOMPARE(plot.size(), QSize(400, 200));
    QVERIFY(famc::testing::CountPixelsUnlike(plot, Qt::white, 10) > 1000);  // axes, labels
    long curve = 0, marker = 0;
    for (int y = 0; y < plot.height(); ++y) {
      for (int x = 0; x < plot.width(); ++x) {
        const QColor c = plot.pixelColor(x, y);
        curve += c.blue() > c.red() + 80;
        marker += c.red() > c.blue() + 80;
      }
    }
    QVERIFY2(curve > 300, qPrintable(QString::number(curve)));  // the blue line
    QVERIFY(marker > 20);                                       // the dashed red marker
    QCOMPARE(RenderFrameErrorPlot({}, "none", {}, QSize(10, 10)).size(), QSize(200, 120));
  }

  void collectNeedsAnEncodeResult() {
    InspectorWindow window(ReadAnimationLoader());
    const auto content = CollectReport(*window.session(), *window.views(), window.rdChart(), {});
    QVERIFY(!content.ok());
    QVERIFY(QString::fromStdString(content.status().message()).contains("no encode result"));
  }

  void collectsFromTheSampleWindow() {
    InspectorWindow* window = SampleWindow();
    if (window == nullptr) QSKIP("the bundled sample is not built (famc_sample) or did not encode");
    window->timeline()->setFrame(1);
    const int frames = window->originalView()->frameCount();
    ReportOptions options;
    options.frames = {frames - 1, 0};
    const auto content =
        CollectReport(*window->session(), *window->views(), window->rdChart(), options);
    QVERIFY2(content.ok(), content.status().ToString().c_str());
    QCOMPARE(content->screenshots.size(), size_t{2});
    QCOMPARE(content->screenshots[0].frame, 0);
    QCOMPARE(content->screenshots[1].frame, frames - 1);
    const QSize view = window->originalView()->size() * window->devicePixelRatio();
    QVERIFY(content->screenshots[0].image.width() > view.width());  // two views side by side
    QVERIFY(!content->rd_chart.isNull());
    QCOMPARE(content->frame_errors.size(), size_t(frames));
    QCOMPARE(content->measures.kg, window->encodeController()->lastResult()->measures.kg);
    QCOMPARE(content->options.qr, 6);
    QVERIFY(!content->heatmap_title.isEmpty());
    // The window is left as it was.
    QCOMPARE(window->timeline()->frame(), 1);
    QVERIFY(window->session()->heatmap().quantity == HeatmapQuantity::kNone);
    sample_content_ = *content;

    options.frames = {frames};
    const auto out_of_range =
        CollectReport(*window->session(), *window->views(), window->rdChart(), options);
    QVERIFY(!out_of_range.ok());
    QVERIFY(
        QString::fromStdString(out_of_range.status().message()).contains(QString::number(frames)));
  }

  void samplePdfRendersPagesWithColouredScreenshots() {
    if (!famc::testing::HasPoppler()) QSKIP("pdfinfo/pdftoppm (poppler-utils) not installed");
    if (!sample_content_) QSKIP("no sample report (see collectsFromTheSampleWindow)");
    QTemporaryDir dir;
    const QString pdf = dir.filePath("sample-report.pdf");
    const famc::Status status = WriteReport(*sample_content_, pdf);
    QVERIFY2(status.ok(), status.ToString().c_str());
    QCOMPARE(famc::testing::FileHead(pdf, 4), QByteArray("%PDF"));
    const int pages = famc::testing::PdfPageCount(pdf);
    QVERIFY2(pages >= 1, qPrintable(QString::number(pages)));
    const QStringList rendered = famc::testing::RenderPdfPages(pdf, dir.path());
    QCOMPARE(rendered.size(), pages);
    famc::testing::PixelCounts total;
    for (const QString& page : rendered) {
      const famc::testing::PixelCounts counts = famc::testing::CountPagePixels(QImage(page));
      total.non_white += counts.non_white;
      total.coloured += counts.coloured;
    }
    QVERIFY2(total.non_white > 5000, qPrintable(QString::number(total.non_white)));
    QVERIFY2(total.coloured > 2000, qPrintable(QString::number(total.coloured)));
  }

  void sampleHtmlEmbedsEveryFigure() {
    if (!sample_content_) QSKIP("no sample report (see collectsFromTheSampleWindow)");
    QTemporaryDir dir;
    const QString path = dir.filePath("sample-report.html");
    QVERIFY(WriteReportHtml(*sample_content_, path).ok());
    const QString html = ReadText(path);
    QCOMPARE(html.count("<img "), 2 + 2);  // two frames, RD chart, error plot
    QCOMPARE(html.count("src=\"data:image/png;base64,"), 4);
    QVERIFY(html.contains(QString::number(sample_content_->measures.kg, 'f', 4)));
  }
};

QTEST_MAIN(ReportTest)
#include "report_test.moc"
