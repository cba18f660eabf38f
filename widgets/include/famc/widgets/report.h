// famc/widgets/report.h: the inspector's report (HTML or PDF) of one encode.
//
// The page's text is famc/widgets/core/report_html.h (ReportSummary, AssembleReportHtml); this
// header adds its pictures: the rate-distortion chart, the per-frame error plot and screenshots of
// the original (left) and decoded (right) views at chosen frames with the heatmap and its colour
// bar. ReportContent is plain data: BuildReportHtml and the writers are pure functions of it
// (thread-safe; QImage is implicitly shared). CollectReport reads a session and its views and must
// run on the GUI thread.
//
// Files are written through QSaveFile (a temporary file renamed on success): a failure leaves no
// new file and any previous file untouched. Errors name the file and the reason.
#pragma once

#include <QImage>
#include <QSize>
#include <QString>
#include <vector>

#include "famc/status.h"
#include "famc/widgets/core/heatmap_values.h"
#include "famc/widgets/core/report_html.h"

namespace famc::widgets {

class ComparisonViews;
class InspectionSession;
class RdChart;

struct ReportOptions {
  // 0-based frames to screenshot; empty: the first, middle and last frame.
  std::vector<int> frames;
  // Screenshot scale: 1, 2 or 4 times the views' size.
  int scale = 1;
  // Include the RD chart (when it has points; CollectReport does not compute it).
  bool include_rd_chart = true;
  // The heatmap for the screenshots when the session shows none (kNone: plain surfaces). The
  // session's own heatmap settings are restored afterwards.
  HeatmapQuantity heatmap_if_none = HeatmapQuantity::kDisplacement;
};

// One screenshot: both views side by side at `frame` (0-based).
struct ReportScreenshot {
  int frame = 0;
  QImage image;
};

struct ReportContent : ReportSummary {
  QImage frame_error_plot;  // may be null: rendered from frame_errors by the builders then
  QImage rd_chart;          // may be null: no RD section
  std::vector<ReportScreenshot> screenshots;
};

// The whole report as one self-contained HTML page: every image is an embedded base64 PNG data
// URI (no external references). InvalidArgument when a screenshot frame is outside
// [0, frame_count) or an image cannot be encoded.
StatusOr<QString> BuildReportHtml(const ReportContent& content);

// Write BuildReportHtml(content) (UTF-8) / the same content as a paginated A4 PDF with the
// images embedded, to `path`.
Status WriteReportHtml(const ReportContent& content, const QString& path);
Status WriteReportPdf(const ReportContent& content, const QString& path);
// By extension (case-insensitive): .html/.htm -> HTML, .pdf -> PDF; any other: InvalidArgument
// naming the extension.
Status WriteReport(const ReportContent& content, const QString& path);

// A line plot of `values` (x: frame, 0-based; y: value) with axes, ticks, `y_label` and dashed
// markers at `marked_frames`, on white, `size` in pixels (at least 200 x 120).
QImage RenderFrameErrorPlot(const std::vector<double>& values, const QString& y_label,
                            const std::vector<int>& marked_frames, QSize size = QSize(720, 300));

// Gathers a report from `session`: its encode outcome (InvalidArgument "no encode result yet"
// when there is none; the codec's Status has no FailedPrecondition code), the parameters and
// measures, both of `views` rendered at each frame with the heatmap, `rd_chart` (may be null;
// included when it has points and options.include_rd_chart) and the per-frame error curve. The
// session's frame and heatmap settings are restored afterwards. InvalidArgument for a frame
// outside the animation or a bad scale. GUI thread only.
StatusOr<ReportContent> CollectReport(InspectionSession& session, ComparisonViews& views,
                                      RdChart* rd_chart, const ReportOptions& options);

}  // namespace famc::widgets
