// famc/widgets/session_export.h: what the inspector writes to disk about its session.
//
// Screenshots of the views with their JSON sidecar (famc/widgets/core/screenshot_sidecar.h), the
// decoded animation or the .famc stream of the session's outcome (famc/widgets/decoded_export.h)
// and the HTML/PDF report (famc/widgets/report.h), each as a function returning a Status and as a
// File-menu dialog (errors in a non-blocking message box on the dialog parent, successes through
// saved()). Every file is written atomically. GUI thread only (rendering needs the views).
#pragma once

#include <QObject>
#include <QString>

#include "famc/status.h"
#include "famc/widgets/core/screenshot_sidecar.h"
#include "famc/widgets/decoded_export.h"
#include "famc/widgets/report.h"

class QWidget;

namespace famc::widgets {

class ComparisonViews;
class InspectionSession;
class RdChart;

class SessionExport : public QObject {
  Q_OBJECT

 public:
  // None is owned; all must outlive this object. `rd_chart` may be null (reports without it).
  SessionExport(InspectionSession* session, ComparisonViews* views, RdChart* rd_chart,
                QWidget* dialog_parent);

  // What a screenshot of `views` at `scale` records: the session's input, frame, outcome and
  // heatmap, and the views' camera.
  ScreenshotContext screenshotContext(ScreenshotViews views, int scale) const;
  // Renders `views` (side by side for kBoth) at `scale` (1, 2 or 4) and writes `png_path` plus
  // its JSON sidecar (input, parameters, frame, camera, colour range, measures), atomically.
  // `png_path` may contain the tokens of ExpandScreenshotName (e.g. "{input}_f{frame}.png").
  Status exportScreenshot(const QString& png_path, ScreenshotViews views, int scale);
  // Writes the session's encode outcome (decoded animation or .famc stream) to `path`; refuses
  // to overwrite the input. InvalidArgument before the first outcome.
  Status exportDecoded(const QString& path, DecodedExportFormat format);
  // CollectReport from the session, then WriteReport to `path` (.pdf, .html or .htm).
  Status exportReport(const QString& path, const ReportOptions& options);

 public slots:
  void showExportScreenshotDialog();
  void showExportDecodedDialog();
  void showExportReportDialog();

 signals:
  // A dialog wrote `path`.
  void saved(const QString& path);

 private:
  // Emits saved(path) or shows `status` under `title`.
  void Report(const Status& status, const QString& path, const QString& title);

  InspectionSession* session_;
  ComparisonViews* views_;
  RdChart* rd_chart_;
  QWidget* dialog_parent_;
};

}  // namespace famc::widgets
