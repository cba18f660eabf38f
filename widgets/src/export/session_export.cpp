#include "famc/widgets/session_export.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QSettings>

#include "famc/widgets/animation_view.h"
#include "famc/widgets/comparison_views.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/screenshot_export.h"
#include "famc/widgets/viewpoint.h"
#include "window/error_box.h"

namespace famc::widgets {

SessionExport::SessionExport(InspectionSession* session, ComparisonViews* views, RdChart* rd_chart,
                             QWidget* dialog_parent)
    : QObject(dialog_parent),
      session_(session),
      views_(views),
      rd_chart_(rd_chart),
      dialog_parent_(dialog_parent) {}

ScreenshotContext SessionExport::screenshotContext(ScreenshotViews views, int scale) const {
  ScreenshotContext context;
  context.input = session_->path();
  context.frame = session_->frame();
  context.views = views;
  context.scale = scale;
  context.camera = CaptureViewpoint(views_->originalView()->camera());
  context.outcome = session_->outcome().get();
  context.heatmap = session_->heatmap();
  context.colour_range = session_->heatmapRange();
  return context;
}

Status SessionExport::exportScreenshot(const QString& png_path, ScreenshotViews views, int scale) {
  const ScreenshotContext context = screenshotContext(views, scale);
  FAMC_ASSIGN_OR_RETURN(const QString path, ExpandScreenshotName(png_path, context));
  FAMC_ASSIGN_OR_RETURN(const QImage image, views_->render(views, scale));
  return SaveScreenshot(image, ScreenshotSidecar(context), path);
}

Status SessionExport::exportDecoded(const QString& path, DecodedExportFormat format) {
  const std::shared_ptr<const EncodeOutcome>& outcome = session_->outcome();
  if (outcome == nullptr) return InvalidArgumentError("nothing is encoded yet");
  return ExportDecoded(*outcome, format, path.toStdString(), session_->path().toStdString());
}

Status SessionExport::exportReport(const QString& path, const ReportOptions& options) {
  FAMC_ASSIGN_OR_RETURN(const ReportContent content,
                        CollectReport(*session_, *views_, rd_chart_, options));
  return WriteReport(content, path);
}

void SessionExport::Report(const Status& status, const QString& path, const QString& title) {
  if (status.ok()) {
    emit saved(path);
  } else {
    ShowErrorBox(dialog_parent_, title, QString::fromStdString(status.ToString()));
  }
}

void SessionExport::showExportScreenshotDialog() {
  bool ok = false;
  const QString views = QInputDialog::getItem(dialog_parent_, tr("Export Screenshot"), tr("Views"),
                                              {"both", "original", "decoded"}, 0, false, &ok);
  if (!ok) return;
  const QString scale = QInputDialog::getItem(dialog_parent_, tr("Export Screenshot"), tr("Scale"),
                                              {"1", "2", "4"}, 0, false, &ok);
  if (!ok) return;
  // The suggested name is the stored template expanded; tokens typed into the name are expanded
  // too (ExpandScreenshotName).
  const ScreenshotViews chosen = ParseScreenshotViews(views).value();
  QSettings settings;
  const QString pattern =
      settings.value("inspector/screenshotTemplate", kDefaultScreenshotTemplate).toString();
  const QString folder = settings.value("inspector/screenshotFolder").toString();
  StatusOr<QString> suggested =
      ExpandScreenshotName(pattern, screenshotContext(chosen, scale.toInt()));
  const QString path = QFileDialog::getSaveFileName(
      dialog_parent_, tr("Export Screenshot"),
      QDir(folder).filePath(suggested.ok() ? *suggested : QString("screenshot.png")),
      tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  settings.setValue("inspector/screenshotFolder", QFileInfo(path).absolutePath());
  Report(exportScreenshot(path, chosen, scale.toInt()), path, tr("Cannot export the screenshot"));
}

void SessionExport::showExportDecodedDialog() {
  if (session_->outcome() == nullptr) {
    ShowErrorBox(dialog_parent_, tr("Cannot export"), tr("Nothing is encoded yet."));
    return;
  }
  const QString famc = tr("FAMC stream (*.famc)");
  const QString pc2 = tr("PC2 point cache + OBJ connectivity (*.pc2)");
  const QString obj = tr("Folder of OBJ frames (*)");
  const QString ply = tr("Folder of PLY frames (*)");
  const QString glb = tr("glTF binary, one morph target per frame (*.glb)");
  const QString gltf = tr("glTF JSON, one morph target per frame (*.gltf)");
  QString filter;
  const QString path = QFileDialog::getSaveFileName(
      dialog_parent_, tr("Export Decoded Animation"), QString(),
      QStringList{famc, pc2, glb, gltf, obj, ply}.join(";;"), &filter);
  if (path.isEmpty()) return;
  DecodedExportFormat format = DecodedExportFormatForPath(path.toStdString(), filter == ply);
  if (filter == famc) format = DecodedExportFormat::kFamcStream;
  if (filter == pc2) format = DecodedExportFormat::kPc2;
  if (filter == glb) format = DecodedExportFormat::kGlb;
  if (filter == gltf) format = DecodedExportFormat::kGltf;
  Report(exportDecoded(path, format), path, tr("Cannot export the decoded animation"));
}

void SessionExport::showExportReportDialog() {
  if (session_->outcome() == nullptr) {
    ShowErrorBox(dialog_parent_, tr("Cannot export the report"), tr("Nothing is encoded yet."));
    return;
  }
  const QString path = QFileDialog::getSaveFileName(dialog_parent_, tr("Export Report"), QString(),
                                                    tr("PDF (*.pdf);;HTML (*.html *.htm)"));
  if (path.isEmpty()) return;
  Report(exportReport(path, ReportOptions{}), path, tr("Cannot export the report"));
}

}  // namespace famc::widgets
