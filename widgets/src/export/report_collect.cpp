#include <QChart>
#include <QChartView>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QLineSeries>
#include <QPainter>
#include <algorithm>
#include <string>

#include "famc/widgets/comparison_views.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/rd_chart.h"
#include "famc/widgets/report.h"

namespace famc::widgets {

namespace {

// The chart at `size` whatever the size of its dock: the QChart is resized for the render and
// restored (the QChartView only resizes it on its own resize events).
QImage RenderRdChart(RdChart& chart, QSize size) {
  if (chart.currentFrontSeries()->count() == 0 && chart.originalFrontSeries()->count() == 0) {
    return {};
  }
  auto* view = chart.findChild<QChartView*>();
  if (view == nullptr || view->chart() == nullptr) return chart.grab().toImage();
  QChart* qchart = view->chart();
  const QSizeF shown = qchart->size();
  qchart->resize(size);
  if (qchart->layout() != nullptr) qchart->layout()->activate();
  QImage image(size, QImage::Format_RGB32);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    qchart->scene()->render(&painter, QRectF(QPointF(0, 0), size),
                            qchart->mapRectToScene(qchart->rect()));
  }
  qchart->resize(shown);
  if (qchart->layout() != nullptr) qchart->layout()->activate();
  return image;
}

// Restores the session's frame and heatmap settings however CollectReport returns.
class SessionStateGuard {
 public:
  explicit SessionStateGuard(InspectionSession& session)
      : session_(session), frame_(session.frame()), settings_(session.heatmap()) {}
  ~SessionStateGuard() {
    session_.setHeatmap(settings_);
    session_.setFrame(frame_);
  }
  SessionStateGuard(const SessionStateGuard&) = delete;
  SessionStateGuard& operator=(const SessionStateGuard&) = delete;

 private:
  InspectionSession& session_;
  int frame_;
  HeatmapSettings settings_;
};

}  // namespace

StatusOr<ReportContent> CollectReport(InspectionSession& session, ComparisonViews& views,
                                      RdChart* rd_chart, const ReportOptions& options) {
  const std::shared_ptr<const EncodeOutcome> outcome = session.outcome();
  if (outcome == nullptr || outcome->decoded == nullptr) {
    return InvalidArgumentError("no encode result yet: the report needs a finished encode");
  }
  const int frame_count = outcome->decoded->frame_count;
  FAMC_ASSIGN_OR_RETURN(const std::vector<int> frames,
                        ChooseReportFrames(options.frames, frame_count));

  ReportContent content;
  content.input_path = session.path();
  content.vertex_count = outcome->decoded->vertex_count;
  content.frame_count = frame_count;
  content.options = outcome->options;
  content.stats = outcome->stats;
  content.measures = outcome->measures;
  content.frame_errors = PerFrameRmsDisplacement(outcome->maps);
  content.frame_error_label = "RMS displacement / bbox diagonal";

  {
    SessionStateGuard guard(session);
    if (session.heatmap().quantity == HeatmapQuantity::kNone &&
        options.heatmap_if_none != HeatmapQuantity::kNone) {
      HeatmapSettings settings = session.heatmap();
      settings.quantity = options.heatmap_if_none;
      session.setHeatmap(settings);
    }
    const HeatmapQuantity shown = session.heatmap().quantity;
    if (shown != HeatmapQuantity::kNone) content.heatmap_title = HeatmapTitle(shown);
    for (int frame : frames) {
      session.setFrame(frame);
      FAMC_ASSIGN_OR_RETURN(QImage both, views.render(ScreenshotViews::kBoth, options.scale));
      content.screenshots.push_back({frame, std::move(both)});
    }
    content.heatmap_range = session.heatmapRange();
  }
  if (options.include_rd_chart && rd_chart != nullptr)
    content.rd_chart = RenderRdChart(*rd_chart, QSize(720, 420));
  return content;
}

}  // namespace famc::widgets
