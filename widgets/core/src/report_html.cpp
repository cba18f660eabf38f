#include "famc/widgets/core/report_html.h"

#include <QStringList>
#include <algorithm>
#include <string>

#include "famc/option_table.h"

namespace famc::widgets {

namespace {

QString Escaped(const QString& text) { return text.toHtmlEscaped(); }

// One name/value pair: a header cell and a right-aligned value cell.
QString Cells(const QString& name, const QString& value) {
  return QString("<th align=\"left\">%1</th><td align=\"right\">%2</td>")
      .arg(Escaped(name), Escaped(value));
}

QString Row(const QString& name, const QString& value) {
  return "<tr>" + Cells(name, value) + "</tr>\n";
}

QString Number(double value, int decimals) { return QString::number(value, 'f', decimals); }

// Every option of the table: its GUI label and value (as `famc options` prints it), two options
// per row so that the table stays short enough for page 1 beside the measures.
QString ParametersTable(const ReportSummary& c) {
  auto cells = [&c](const OptionSpec& spec) {
    return Cells(spec.label, QString::fromStdString(FormatOptionValue(spec.get(c.options))));
  };
  const auto& table = OptionTable();
  QString rows;
  for (size_t i = 0; i < table.size(); i += 2) {
    rows += "<tr>" + cells(table[i]);
    rows += i + 1 < table.size() ? cells(table[i + 1]) : QString("<td></td><td></td>");
    rows += "</tr>\n";
  }
  return "<h2>Parameters</h2>\n<table border=\"1\" cellspacing=\"0\" cellpadding=\"3\" "
         "width=\"100%\">\n" +
         rows + "</table>\n";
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
  return "<h2>Measures</h2>\n<table border=\"1\" cellspacing=\"0\" cellpadding=\"3\" "
         "width=\"100%\">\n" +
         rows + "</table>\n";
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

// The widest the page-1 thumbnail is shown (CSS pixels): half an A4 page.
constexpr int kThumbnailWidth = 300;

// Starts a section on a new printed page (QTextDocument and browsers honour the CSS).
QString NewPageHeading(const QString& text) {
  return "<h2 style=\"page-break-before: always\">" + Escaped(text) + "</h2>\n";
}

QString HeatmapCaption(const ReportSummary& summary) {
  if (summary.heatmap_title.isEmpty()) return "no heat map";
  return QString(
             "decoded view coloured by %1 over %2 .. %3 (values above in the out-of-range "
             "colour)")
      .arg(summary.heatmap_title, QString::number(summary.heatmap_range.min, 'g', 4),
           QString::number(summary.heatmap_range.max, 'g', 4));
}

QString Headline(const ReportSummary& s) {
  QString line = QString("%1 bpfv without the key frame (%2 for the whole file), KG %3 %, STED %4")
                     .arg(Number(s.stats.bpfv_no_key, 3), Number(s.stats.bpfv, 3),
                          Number(s.measures.kg, 3), QString::number(s.measures.sted, 'g', 4));
  if (s.worst_frame >= 0) {
    line += QString("; worst frame %1 (KG %2 %)").arg(s.worst_frame).arg(Number(s.worst_kg, 3));
  }
  return "<p><b>" + Escaped(line) + "</b></p>\n";
}

// Page 1: the measures on the left, the thumbnail and the chunk table on the right, the
// parameters across the page below them.
QString FirstPage(const ReportSummary& summary, const ReportFigures& figures) {
  const QString input = summary.input_path.isEmpty() ? "(in-memory animation)" : summary.input_path;
  QString html =
      QString("<p>Input: <code>%1</code><br>%2 vertices, %3 frames (numbered from 0)</p>\n")
          .arg(Escaped(input))
          .arg(summary.vertex_count)
          .arg(summary.frame_count);
  html += Headline(summary);
  // Smaller text, so that both tables and the thumbnail fit on one A4 page.
  html +=
      "<table width=\"100%\" cellspacing=\"0\" cellpadding=\"4\" style=\"font-size: 8pt\">"
      "<tr>\n<td valign=\"top\">\n";
  html += MeasuresTable(summary);
  html += "</td>\n<td valign=\"top\">\n";
  if (figures.thumbnail) {
    html += "<h2>Worst frame</h2>\n";
    html +=
        Figure(*figures.thumbnail,
               QString("Decoded, frame %1; %2").arg(summary.worst_frame).arg(summary.heatmap_title),
               kThumbnailWidth);
  }
  html += ChunkTable(summary.stats.chunk_bytes);
  html +=
      "</td></tr>\n<tr><td colspan=\"2\">\n" + ParametersTable(summary) + "</td></tr></table>\n";
  return html;
}

}  // namespace

StatusOr<QString> AssembleReportHtml(const ReportSummary& summary, const ReportFigures& figures,
                                     int max_width_px) {
  auto check = [&summary](int frame, const char* what) -> Status {
    if (frame >= 0 && frame < summary.frame_count) return Status::Ok();
    return InvalidArgumentError(std::string("report ") + what + " frame " + std::to_string(frame) +
                                " is outside 0.." + std::to_string(summary.frame_count - 1));
  };
  for (const auto& [frame, figure] : figures.views)
    FAMC_RETURN_IF_ERROR(check(frame, "screenshot"));
  if (figures.worst_view || figures.magnified || figures.thumbnail) {
    FAMC_RETURN_IF_ERROR(check(summary.worst_frame, "worst"));
  }
  if (figures.median_view) FAMC_RETURN_IF_ERROR(check(summary.median_frame, "median"));

  QString html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\">"
      "<title>FAMC Inspector report</title></head><body>\n<h1>FAMC Inspector report</h1>\n";
  html += FirstPage(summary, figures);
  const QString heatmap = HeatmapCaption(summary);
  if (figures.worst_view) {
    html += NewPageHeading(QString("Worst frame: frame %1 (KG %2 %)")
                               .arg(summary.worst_frame)
                               .arg(Number(summary.worst_kg, 3)));
    html += Figure(*figures.worst_view,
                   QString("Frame %1: original (left, plain), decoded (right); %2")
                       .arg(summary.worst_frame)
                       .arg(heatmap),
                   max_width_px);
  }
  if (figures.magnified) {
    html += QString("<h2>The largest error, magnified %1x</h2>\n")
                .arg(QString::number(summary.magnification, 'g', 3));
    html += Figure(*figures.magnified,
                   QString("Frame %1 around vertex %2 (at the centre; displacement %3 of the "
                           "bbox diagonal): original (left), decoded (right)")
                       .arg(summary.worst_frame)
                       .arg(summary.magnified_vertex)
                       .arg(QString::number(summary.magnified_error, 'g', 3)),
                   max_width_px);
  }
  if (figures.median_view) {
    html += NewPageHeading(QString("Median frame: frame %1 (KG %2 %)")
                               .arg(summary.median_frame)
                               .arg(Number(summary.median_kg, 3)));
    html += Figure(*figures.median_view,
                   QString("Frame %1: original (left, plain), decoded (right); %2")
                       .arg(summary.median_frame)
                       .arg(heatmap),
                   max_width_px);
  }
  if (figures.frame_errors) {
    const QString heading = summary.frame_error_label + " per frame";
    html += figures.median_view ? "<h2>" + Escaped(heading) + "</h2>\n" : NewPageHeading(heading);
    html +=
        Figure(*figures.frame_errors,
               summary.frame_error_label + " per frame (dashed: the frames shown)", max_width_px);
  }
  if (figures.rd_chart) {
    html += NewPageHeading("Rate-distortion");
    html += Figure(*figures.rd_chart,
                   "Pareto fronts, KG (%) over bpfv without the key frame: current settings and "
                   "original FAMC; the marked point is this encode.",
                   max_width_px);
  }
  if (!figures.views.empty()) {
    html += NewPageHeading("Further frames");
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
