// famc/widgets/report.h: the inspector's report (HTML or PDF) of one encode.
//
// A report shows the input, the encoder parameters, the measures (bytes, bpfv with and without
// the key frame, KG in percent, STED with its s and t parts, RMS/max displacement), the bytes of
// each chunk of the stream, the rate-distortion chart, the per-frame error plot and screenshots of
// the original (left) and decoded (right) views at chosen frames with the heatmap and its colour
// bar. ReportContent is plain data: BuildReportHtml and the writers are pure functions of it
// (thread-safe; QImage is implicitly shared). CollectReport reads an InspectorWindow and must run
// on the GUI thread.
//
// Files are written through QSaveFile (a temporary file renamed on success): a failure leaves no
// new file and any previous file untouched. Errors name the file and the reason.
#pragma once

#include <QImage>
#include <QSize>
#include <QString>
#include <vector>

#include "famc/encoder.h"
#include "famc/metrics.h"
#include "famc/options.h"
#include "famc/status.h"
#include "famc/widgets/heatmap.h"

namespace famc::widgets {

class InspectorWindow;

struct ReportOptions {
  // 0-based frames to screenshot; empty: the first, middle and last frame.
  std::vector<int> frames;
  // Screenshot scale: 1, 2 or 4 times the views' size.
  int scale = 1;
  // Include the window's RD chart (when it has points; CollectReport does not compute it).
  bool include_rd_chart = true;
  // The heatmap for the screenshots when the window shows none (kNone: plain surfaces). The
  // window's own heatmap settings are restored afterwards.
  HeatmapQuantity heatmap_if_none = HeatmapQuantity::kDisplacement;
};

// One screenshot: both views side by side at `frame` (0-based).
struct ReportScreenshot {
  int frame = 0;
  QImage image;
};

struct ReportContent {
  QString input_path;  // may be empty (in-memory animation)
  int32_t vertex_count = 0;
  int32_t frame_count = 0;
  EncoderOptions options;
  EncodeStats stats;  // includes the per-chunk bytes
  ErrorMeasures measures;
  // The per-frame error curve (one value per frame) and what it is, with units.
  std::vector<double> frame_errors;
  QString frame_error_label;
  QImage frame_error_plot;  // may be null: rendered from frame_errors by the builders then
  QImage rd_chart;          // may be null: no RD section
  QString heatmap_title;    // colour bar title of the screenshots (empty: no heatmap)
  ScalarRange heatmap_range;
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

// The per-frame RMS of the displacement map (|p - p̂| / bbox diagonal), one value per frame;
// empty when the maps are empty.
std::vector<double> PerFrameRmsDisplacement(const VertexErrorMaps& maps);

// A line plot of `values` (x: frame, 0-based; y: value) with axes, ticks, `y_label` and dashed
// markers at `marked_frames`, on white, `size` in pixels (at least 200 x 120).
QImage RenderFrameErrorPlot(const std::vector<double>& values, const QString& y_label,
                            const std::vector<int>& marked_frames, QSize size = QSize(720, 300));

// "0,10,20" -> {0, 10, 20}; InvalidArgument naming the bad item (empty, not an integer, < 0).
StatusOr<std::vector<int>> ParseReportFrames(const QString& text);

// Gathers a report from `window`: its last encode result (InvalidArgument "no encode result yet"
// when there is none; the codec's Status has no FailedPrecondition code), the parameters and
// measures, both views rendered at each frame with the heatmap, the RD chart (when it has points
// and options.include_rd_chart) and the per-frame error curve. The window's frame and heatmap
// settings are restored afterwards. InvalidArgument for a frame outside the animation or a bad
// scale. GUI thread only.
StatusOr<ReportContent> CollectReport(InspectorWindow& window, const ReportOptions& options);

}  // namespace famc::widgets
