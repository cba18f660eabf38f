#include "headless_report.h"

#include <QApplication>
#include <QFileInfo>
#include <QTimer>
#include <cstdio>

#include "famc/widgets/encode_controller.h"
#include "famc/widgets/encode_panel.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/rd_chart.h"
#include "famc/widgets/session_export.h"

namespace famc::inspector {

using famc::widgets::EncodeController;
using famc::widgets::InspectorWindow;
using famc::widgets::RdChart;

namespace {

void Fail(const QString& message) {
  std::fprintf(stderr, "%s\n", qPrintable(message));
  QApplication::exit(1);
}

void CollectAndWrite(InspectorWindow& window, const QString& path,
                     const famc::widgets::ReportOptions& options) {
  // Let the views paint the new result once before rendering them.
  QTimer::singleShot(300, &window, [&window, path, options] {
    const famc::Status status = window.exporter()->exportReport(path, options);
    if (!status.ok()) return Fail(QString::fromStdString(status.ToString()));
    std::printf("wrote %s\n", qPrintable(path));
    QApplication::exit(0);
  });
}

}  // namespace

famc::Status CheckReportPath(const QString& path) {
  const QString extension = QFileInfo(path).suffix().toLower();
  if (extension == "pdf" || extension == "html" || extension == "htm") return famc::Status::Ok();
  return famc::InvalidArgumentError("--report " + path.toStdString() + ": the extension '" +
                                    extension.toStdString() + "' is neither .pdf nor .html/.htm");
}

void ScheduleHeadlessReport(InspectorWindow& window, const QString& path,
                            const famc::widgets::ReportOptions& options) {
  EncodeController* controller = window.encodeController();
  RdChart* chart = window.rdChart();
  QObject::connect(
      controller, &EncodeController::resultReady, &window,
      [&window, chart, path, options] {
        if (!options.include_rd_chart) return CollectAndWrite(window, path, options);
        QObject::connect(
            chart, &RdChart::computed, &window,
            [&window, path, options] { CollectAndWrite(window, path, options); },
            Qt::SingleShotConnection);
        QObject::connect(
            chart, &RdChart::failed, &window,
            [](const QString& message) { Fail("RD chart: " + message); }, Qt::SingleShotConnection);
        if (!chart->compute(window.encodePanel()->options())) Fail("RD chart: nothing to sweep");
      },
      Qt::SingleShotConnection);
  QObject::connect(controller, &EncodeController::encodeFailed, &window,
                   [](qint64, const QString& message) { Fail(message); });
}

}  // namespace famc::inspector
