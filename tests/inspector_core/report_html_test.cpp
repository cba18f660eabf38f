// The report's HTML text without widgets: tables, figures by their src, frame refusals, and the
// report frames' parsing and choice.
#include <gtest/gtest.h>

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
  EXPECT_TRUE(html->contains("0.2188"));  // KG, 4 decimals
  EXPECT_TRUE(html->contains("1.2345"));  // bpfv
  EXPECT_TRUE(html->contains("1.1111"));  // bpfv without key frame
  EXPECT_TRUE(html->contains("qr (residual bits"));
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
  EXPECT_TRUE(html->contains("Frame 50: original (left), decoded (right); heatmap: Displacement"));
  EXPECT_TRUE(html->contains("RMS error per frame"));
}

TEST(ReportHtmlTest, RefusesAViewOutsideTheAnimation) {
  ReportFigures figures;
  figures.views = {{201, Figure("f.png", 10, 10)}};
  const auto html = AssembleReportHtml(Summary(), figures, 960);
  ASSERT_FALSE(html.ok());
  EXPECT_NE(html.status().message().find("201"), std::string::npos);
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
