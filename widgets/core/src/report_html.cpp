#include "famc/widgets/core/report_html.h"

#include <QStringList>
#include <algorithm>
#include <string>

namespace famc::widgets {

namespace {

QString Escaped(const QString& text) { return text.toHtmlEscaped(); }

QString Row(const QString& name, const QString& value) {
  return QString("<tr><th align=\"left\">%1</th><td align=\"right\">%2</td></tr>\n")
      .arg(Escaped(name), Escaped(value));
}

QString Number(double value, int decimals) { return QString::number(value, 'f', decimals); }

QString OnOff(bool on) { return on ? "on" : "off"; }

QString ParametersTable(const ReportSummary& c) {
  const EncoderOptions& o = c.options;
  const Improvements& i = o.improvements;
  QString rows;
  rows += Row("qt (transform bits)", QString::number(o.qt));
  rows += Row("qw (weight bits)", QString::number(o.qw));
  rows += Row("qr (residual bits, 0 = none)", QString::number(o.qr));
  rows += Row("key-frame position bits", QString::number(o.key_position_bits));
  rows += Row("segmentation threshold", QString::number(o.threshold, 'g', 6));
  rows += Row("target clusters (0 = by threshold)", QString::number(o.target_clusters));
  rows += Row("segment frames (0 = one segment)", QString::number(o.segment_frames));
  rows += Row("residual mode", ResidualModeName(o.residual_mode));
  rows += Row("DCT block (frames)", QString::number(o.dct_block));
  rows += Row("3.1 closest virtual edges", OnOff(i.closest_virtual_edges));
  rows += Row("3.2 neighbour inclusion", OnOff(i.neighbour_inclusion));
  rows += Row("3.3 sum-to-one weights", OnOff(i.sum_to_one_weights));
  rows += Row("3.4 one minus w0", OnOff(i.one_minus_w0));
  rows += Row("3.5 cross product", OnOff(i.cross_product));
  rows += Row("seed", QString::number(o.seed));
  return "<h2>Parameters</h2>\n<table border=\"1\" cellspacing=\"0\" cellpadding=\"3\">\n" + rows +
         "</table>\n";
}

QString MeasuresTable(const ReportSummary& c) {
  const EncodeStats& s = c.stats;
  const ErrorMeasures& m = c.measures;
  QString rows;
  rows += Row("stream bytes", QString::number(s.bytes));
  rows += Row("bpfv (whole file)", Number(s.bpfv, 4));
  rows += Row("bpfv (without key frame)", Number(s.bpfv_no_key, 4));
  rows += Row("clusters", QString::number(s.clusters));
  rows += Row("KG (%)", Number(m.kg, 4));
  rows += Row("STED", QString::number(m.sted, 'g', 6));
  rows += Row("STED_s (spatial)", QString::number(m.sted_s, 'g', 6));
  rows += Row("STED_t (temporal)", QString::number(m.sted_t, 'g', 6));
  rows += Row("RMS displacement / bbox diagonal", QString::number(m.rms, 'g', 6));
  rows += Row("max displacement / bbox diagonal", QString::number(m.max, 'g', 6));
  rows += Row("encode time (s)", Number(s.seconds, 3));
  return "<h2>Measures</h2>\n<table border=\"1\" cellspacing=\"0\" cellpadding=\"3\">\n" + rows +
         "</table>\n";
}

QString ChunkTable(const ChunkBytes& chunks) {
  const std::pair<const char*, uint64_t> named[] = {
      {"header", chunks.header},         {"key_frame", chunks.key_frame},
      {"partition", chunks.partition},   {"virtual_edges", chunks.virtual_edges},
      {"transforms", chunks.transforms}, {"weights", chunks.weights},
      {"residuals", chunks.residuals}};
  const double total = static_cast<double>(chunks.total());
  QString rows;
  for (const auto& [name, bytes] : named) {
    const double share = total > 0 ? 100.0 * static_cast<double>(bytes) / total : 0.0;
    rows += QString(
                "<tr><th align=\"left\">%1</th><td align=\"right\">%2</td>"
                "<td align=\"right\">%3 %</td></tr>\n")
                .arg(name)
                .arg(bytes)
                .arg(Number(share, 1));
  }
  rows += QString(
              "<tr><th align=\"left\">total</th><td align=\"right\">%1</td>"
              "<td align=\"right\">100.0 %</td></tr>\n")
              .arg(chunks.total());
  return "<h2>Bytes per chunk</h2>\n<table border=\"1\" cellspacing=\"0\" cellpadding=\"3\">\n"
         "<tr><th>chunk</th><th>bytes</th><th>share</th></tr>\n" +
         rows + "</table>\n";
}

QString Figure(const ReportFigure& figure, const QString& caption, int max_width_px) {
  const int width = std::min(figure.size.width(), max_width_px);
  const int height =
      figure.size.width() > 0 ? figure.size.height() * width / figure.size.width() : 0;
  return QString("<p><img src=\"%1\" width=\"%2\" height=\"%3\" alt=\"%4\"><br>%4</p>\n")
      .arg(figure.src)
      .arg(width)
      .arg(height)
      .arg(Escaped(caption));
}

}  // namespace

StatusOr<QString> AssembleReportHtml(const ReportSummary& summary, const ReportFigures& figures,
                                     int max_width_px) {
  for (const auto& [frame, figure] : figures.views) {
    if (frame < 0 || frame >= summary.frame_count) {
      return InvalidArgumentError("report screenshot frame " + std::to_string(frame) +
                                  " is outside 0.." + std::to_string(summary.frame_count - 1));
    }
  }
  const QString input = summary.input_path.isEmpty() ? "(in-memory animation)" : summary.input_path;
  QString html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\">"
      "<title>FAMC Inspector report</title></head><body>\n<h1>FAMC Inspector report</h1>\n";
  html += QString("<p>Input: <code>%1</code><br>%2 vertices, %3 frames</p>\n")
              .arg(Escaped(input))
              .arg(summary.vertex_count)
              .arg(summary.frame_count);
  html += ParametersTable(summary) + MeasuresTable(summary) + ChunkTable(summary.stats.chunk_bytes);

  if (figures.rd_chart) {
    html += "<h2>Rate-distortion</h2>\n";
    html += Figure(*figures.rd_chart,
                   "Pareto fronts, KG (%) over bpfv without the key frame: current settings and "
                   "original FAMC; the marked point is this encode.",
                   max_width_px);
  }
  if (figures.frame_errors) {
    html += "<h2>Per-frame error</h2>\n";
    html += Figure(*figures.frame_errors,
                   summary.frame_error_label + " per frame (dashed: screenshots)", max_width_px);
  }
  if (!figures.views.empty()) {
    html += "<h2>Views</h2>\n";
    const QString heatmap =
        summary.heatmap_title.isEmpty()
            ? QString("no heatmap")
            : QString("heatmap: %1, colour range %2 .. %3")
                  .arg(summary.heatmap_title, QString::number(summary.heatmap_range.min, 'g', 4),
                       QString::number(summary.heatmap_range.max, 'g', 4));
    for (const auto& [frame, figure] : figures.views) {
      html += Figure(
          figure, QString("Frame %1: original (left), decoded (right); %2").arg(frame).arg(heatmap),
          max_width_px);
    }
  }
  html += "</body></html>\n";
  return html;
}

StatusOr<std::vector<int>> ParseReportFrames(const QString& text) {
  std::vector<int> frames;
  for (const QString& item : text.split(',')) {
    bool ok = false;
    const int frame = item.trimmed().toInt(&ok);
    if (!ok || frame < 0) {
      return InvalidArgumentError("report frames: '" + item.toStdString() +
                                  "' is not a frame number (0-based, comma-separated)");
    }
    frames.push_back(frame);
  }
  return frames;
}

StatusOr<std::vector<int>> ChooseReportFrames(const std::vector<int>& requested, int frame_count) {
  std::vector<int> frames = requested;
  if (frames.empty()) frames = {0, (frame_count - 1) / 2, frame_count - 1};
  for (int frame : frames) {
    if (frame < 0 || frame >= frame_count) {
      return InvalidArgumentError("report frame " + std::to_string(frame) +
                                  " is outside the animation (frames 0.." +
                                  std::to_string(frame_count - 1) + ")");
    }
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

}  // namespace famc::widgets
