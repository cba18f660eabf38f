// famc/widgets/core/report_html.h: the text of the inspector's report of one encode, as HTML,
// around pictures rendered elsewhere (no widgets; famc/widgets/report.h renders the pictures,
// collects them from the window and writes HTML or PDF files).
//
// The page shows the input, the encoder parameters, the measures (bytes, bpfv with and without
// the key frame, KG in percent, STED with its s and t parts, RMS/max displacement), the bytes of
// each chunk of the stream, then the figures: the rate-distortion chart, the per-frame error plot
// and both views side by side at chosen frames. A figure is referred to by its `src` (a data
// URI, or a resource name of the document that embeds it). Pure functions; thread-safe.
#pragma once

#include <QSize>
#include <QString>
#include <optional>
#include <utility>
#include <vector>

#include "famc/encoder.h"
#include "famc/metrics.h"
#include "famc/options.h"
#include "famc/status.h"
#include "famc/widgets/core/heatmap_values.h"

namespace famc::widgets {

// Everything in the report but its pictures.
struct ReportSummary {
  QString input_path;  // may be empty (in-memory animation)
  int32_t vertex_count = 0;
  int32_t frame_count = 0;
  EncoderOptions options;
  EncodeStats stats;  // includes the per-chunk bytes
  ErrorMeasures measures;
  // The per-frame error curve (one value per frame) and what it is, with units.
  std::vector<double> frame_errors;
  QString frame_error_label;
  QString heatmap_title;  // colour bar title of the view figures (empty: no heatmap)
  ScalarRange heatmap_range;
};

// An image already stored where the page can refer to it; `size` in pixels.
struct ReportFigure {
  QString src;
  QSize size;
};

struct ReportFigures {
  std::optional<ReportFigure> rd_chart;             // none: no rate-distortion section
  std::optional<ReportFigure> frame_errors;         // none: no per-frame error section
  std::vector<std::pair<int, ReportFigure>> views;  // (0-based frame, both views side by side)
};

// The whole page. Images wider than `max_width_px` are shown scaled down to it (CSS pixels).
// InvalidArgument when a view's frame is outside [0, summary.frame_count).
StatusOr<QString> AssembleReportHtml(const ReportSummary& summary, const ReportFigures& figures,
                                     int max_width_px);

// "0,10,20" -> {0, 10, 20}; InvalidArgument naming the bad item (empty, not an integer, < 0).
StatusOr<std::vector<int>> ParseReportFrames(const QString& text);
// The frames to show: `requested` sorted without repeats, or the first, middle and last frame
// when it is empty. InvalidArgument naming a frame outside [0, frame_count).
StatusOr<std::vector<int>> ChooseReportFrames(const std::vector<int>& requested, int frame_count);

}  // namespace famc::widgets
