// The report's pictures stored for the page (data URIs or document resources) and the HTML file.
#include <QBuffer>
#include <QSaveFile>

#include "export/report_internal.h"
#include "famc/widgets/report.h"

namespace famc::widgets {

namespace report_internal {

namespace {

StatusOr<ReportFigure> Stored(const QImage& image, const QString& name,
                              const ImageSource& image_source) {
  const QString src = image_source(name, image);
  if (src.isEmpty()) {
    return InvalidArgumentError("cannot encode the report image " + name.toStdString());
  }
  return ReportFigure{src, image.size()};
}

// The error plot of `content`: its own image, or one rendered from frame_errors (null when
// there are no values).
QImage FrameErrorPlotOf(const ReportContent& content) {
  if (!content.frame_error_plot.isNull()) return content.frame_error_plot;
  if (content.frame_errors.empty()) return {};
  std::vector<int> marked;
  for (const ReportScreenshot& shot : content.screenshots) marked.push_back(shot.frame);
  return RenderFrameErrorPlot(content.frame_errors, content.frame_error_label, marked);
}

}  // namespace

StatusOr<QString> BuildHtml(const ReportContent& content, const ImageSource& image_source,
                            int max_width_px) {
  ReportFigures figures;
  if (!content.rd_chart.isNull()) {
    FAMC_ASSIGN_OR_RETURN(figures.rd_chart, Stored(content.rd_chart, "rd-chart.png", image_source));
  }
  if (const QImage plot = FrameErrorPlotOf(content); !plot.isNull()) {
    FAMC_ASSIGN_OR_RETURN(figures.frame_errors, Stored(plot, "frame-errors.png", image_source));
  }
  for (const ReportScreenshot& shot : content.screenshots) {
    FAMC_ASSIGN_OR_RETURN(
        ReportFigure figure,
        Stored(shot.image, QString("frame-%1.png").arg(shot.frame), image_source));
    figures.views.emplace_back(shot.frame, std::move(figure));
  }
  return AssembleReportHtml(content, figures, max_width_px);
}

}  // namespace report_internal

StatusOr<QString> BuildReportHtml(const ReportContent& content) {
  auto data_uri = [](const QString&, const QImage& image) -> QString {
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    if (image.isNull() || !image.save(&buffer, "PNG")) return {};
    return "data:image/png;base64," + QString::fromLatin1(png.toBase64());
  };
  return report_internal::BuildHtml(content, data_uri, 960);
}

Status WriteReportHtml(const ReportContent& content, const QString& path) {
  FAMC_ASSIGN_OR_RETURN(const QString html, BuildReportHtml(content));
  const QByteArray bytes = html.toUtf8();
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
    return IoError("cannot write the report " + path.toStdString() + ": " +
                   file.errorString().toStdString());
  }
  return Status::Ok();
}

Status WriteReport(const ReportContent& content, const QString& path) {
  const int dot = path.lastIndexOf('.');
  const int slash = path.lastIndexOf('/');
  const QString extension = dot > slash ? path.mid(dot + 1).toLower() : QString();
  if (extension == "html" || extension == "htm") return WriteReportHtml(content, path);
  if (extension == "pdf") return WriteReportPdf(content, path);
  return InvalidArgumentError("report " + path.toStdString() + ": the extension '" +
                              extension.toStdString() + "' is neither .pdf nor .html/.htm");
}

}  // namespace famc::widgets
