// The report's HTML text without widgets: tables, figures by their src, frame refusals, and the
// report frames' parsing and choice.
#include <gtest/gtest.h>

#include "famc/option_table.h"
#include "famc/widgets/core/report_html.h"

namespace famc::widgets {
namespace {

ReportSummary Summary() {
  ReportSummary s;
  s.input_path = "/data/dance <v2>.pc2";
  s.vertex_count = 7061;
  s.frame_count = 201;
  s.options.qr = 6;
  s.stats.bytes = 123456;
  s.stats.bpfv = 1.2345;
  s.stats.bpfv_no_key = 1.1111;
  s.stats.clusters = 17;
  s.stats.chunk_bytes = {40, 5000, 300, 60, 20000, 8000, 90056};
  s.measures.kg = 0.218765;
  s.frame_error_label = "RMS error";
  s.heatmap_title = "Displacement";
  s.heatmap_range = {0, 0.5};
  return s;
}

ReportFigure Figure(const char* src, int width, int height) { return {src, QSize(width, height)}; }

TEST(ReportHtmlTest, TablesHoldParametersMeasuresAndChunks) {
  const auto html = AssembleReportHtml(Summary(), {}, 960);
  ASSERT_TRUE(html.ok());
  EXPECT_TRUE(html->contains("0.2188"));        // KG, 4 decimals
  EXPECT_TRUE(html->contains("1.2345"));        // bpfv
  EXPECT_TRUE(html->contains("1.1111"));        // bpfv without key frame
  for (const OptionSpec& spec : OptionTable())  // every option of the table, by its label
    EXPECT_TRUE(html->contains(QString("<th align=\"left\">%1</th>").arg(spec.label))) << spec.key;
  EXPECT_TRUE(html->contains("Residuals qr</th><td align=\"right\">6<"));
  for (const char* chunk : {"header", "key_frame", "partition", "virtual_edges", "transforms",
                            "weights", "residuals"}) {
    EXPECT_TRUE(html->contains(QString(">%1<").arg(chunk))) << chunk;
  }
  EXPECT_TRUE(html->contains(">90056<"));   // residual bytes
  EXPECT_TRUE(html->contains(">123456<"));  // chunk total
  EXPECT_TRUE(html->contains("dance &lt;v2&gt;.pc2"));
  EXPECT_FALSE(html->contains("<img "));
  EXPECT_FALSE(html->contains("Rate-distortion"));
}

TEST(ReportHtmlTest, FiguresAreReferredToBySrcAndScaledToTheWidth) {
  ReportFigures figures;
  figures.rd_chart = Figure("rd.png", 400, 250);
  figures.frame_errors = Figure("plot.png", 720, 300);
  figures.views = {{0, Figure("f0.png", 1920, 600)}, {50, Figure("f50.png", 300, 120)}};
  const auto html = AssembleReportHtml(Summary(), figures, 960);
  ASSERT_TRUE(html.ok());
  EXPECT_EQ(html->count("<img "), 4);
  EXPECT_TRUE(html->contains("src=\"rd.png\" width=\"400\" height=\"250\""));
  EXPECT_TRUE(html->contains("src=\"f0.png\" width=\"960\" height=\"300\""));  // halved
  EXPECT_TRUE(html->contains("Frame 50: original (left), decoded (right); decoded view coloured by Displacement"));
  EXPECT_TRUE(html->contains("RMS error per frame"));
}

TEST(ReportHtmlTest, RefusesAViewOutsideTheAnimation) {
  ReportFigures figures;
  figures.views = {{201, Figure("f.png", 10, 10)}};
  const auto html = AssembleReportHtml(Summary(), figures, 960);
  ASSERT_FALSE(html.ok());
  EXPECT_NE(html.status().message().find("201"), std::string::npos);
}

TEST(ReportHtmlTest, FirstPageStandsAloneAndTheWorstAndMedianFramesFollowOnNewPages) {
  ReportSummary summary = Summary();
  summary.worst_frame = 150;
  summary.worst_kg = 0.432;
  summary.median_frame = 80;
  summary.median_kg = 0.123;
  summary.magnified_vertex = 4242;
  summary.magnified_error = 0.0125;
  summary.magnification = 4;
  ReportFigures figures;
  figures.thumbnail = Figure("thumb.png", 600, 400);
  figures.worst_view = Figure("worst.png", 1200, 500);
  figures.magnified = Figure("zoom.png", 1200, 500);
  figures.median_view = Figure("median.png", 1200, 500);
  figures.rd_chart = Figure("rd.png", 900, 500);
  const auto html = AssembleReportHtml(summary, figures, 960);
  ASSERT_TRUE(html.ok());
  // Page 1: the headline with the worst frame, the tables and the thumbnail before any new page.
  const qsizetype first_break = html->indexOf("page-break-before");
  ASSERT_GT(first_break, 0);
  for (const char* text : {"worst frame 150 (KG 0.432 %)", "Residuals qr", ">90056<",
                           "src=\"thumb.png\" width=\"300\""}) {  // the thumbnail: half a page
    const qsizetype at = html->indexOf(text);
    EXPECT_GE(at, 0) << text;
    EXPECT_LT(at, first_break) << text;
  }
  // Then the worst frame, its magnified crop, the median frame and the RD chart, each a section.
  EXPECT_EQ(html->count("page-break-before: always"), 3);
  EXPECT_TRUE(html->contains("Worst frame: frame 150 (KG 0.432 %)"));
  EXPECT_TRUE(html->contains("magnified 4x"));
  EXPECT_TRUE(html->contains("around vertex 4242"));
  EXPECT_TRUE(html->contains("Median frame: frame 80 (KG 0.123 %)"));
  EXPECT_LT(html->indexOf("worst.png"), html->indexOf("median.png"));
  EXPECT_LT(html->indexOf("median.png"), html->indexOf("rd.png"));
  EXPECT_TRUE(html->contains("original (left, plain)"));
}

TEST(ReportHtmlTest, RefusesAWorstOrMedianFrameOutsideTheAnimation) {
  ReportSummary summary = Summary();
  summary.worst_frame = 201;
  summary.median_frame = 3;
  ReportFigures figures;
  figures.worst_view = Figure("worst.png", 10, 10);
  const auto worst = AssembleReportHtml(summary, figures, 960);
  ASSERT_FALSE(worst.ok());
  EXPECT_NE(worst.status().message().find("worst frame 201"), std::string::npos);
  summary.worst_frame = 3;
  summary.median_frame = -1;
  figures.median_view = Figure("median.png", 10, 10);
  const auto median = AssembleReportHtml(summary, figures, 960);
  ASSERT_FALSE(median.ok());
  EXPECT_NE(median.status().message().find("median frame -1"), std::string::npos);
}

TEST(ReportHtmlTest, ParsesFrameLists) {
  EXPECT_EQ(ParseReportFrames("0,10, 20").value(), (std::vector<int>{0, 10, 20}));
  const auto bad = ParseReportFrames("0,x");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("'x'"), std::string::npos);
  EXPECT_FALSE(ParseReportFrames("-1").ok());
  EXPECT_FALSE(ParseReportFrames("").ok());
}

TEST(ReportHtmlTest, ChoosesFirstMiddleLastOrTheRequestedFramesInOrder) {
  EXPECT_EQ(ChooseReportFrames({}, 11).value(), (std::vector<int>{0, 5, 10}));
  EXPECT_EQ(ChooseReportFrames({}, 1).value(), (std::vector<int>{0}));
  EXPECT_EQ(ChooseReportFrames({7, 2, 7}, 11).value(), (std::vector<int>{2, 7}));
  const auto outside = ChooseReportFrames({3, 11}, 11);
  ASSERT_FALSE(outside.ok());
  EXPECT_NE(outside.status().message().find("11"), std::string::npos);
}

}  // namespace
}  // namespace famc::widgets
