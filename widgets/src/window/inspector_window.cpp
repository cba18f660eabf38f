// InspectorWindow: assembling the session, the views, the timeline, the docks and the status
// bar; settings, drag and drop, the window screenshot. The menus are in inspector_window_menus.
#include "famc/widgets/inspector_window.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QMimeData>
#include <QPainter>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStyle>
#include <QUrl>
#include <QVBoxLayout>

#include "famc/widgets/animation_opener.h"
#include "famc/widgets/animation_view.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/encode_panel.h"
#include "famc/widgets/error_histogram.h"
#include "famc/widgets/heatmap_panel.h"
#include "famc/widgets/inspector_status_bar.h"
#include "famc/widgets/live_encoding.h"
#include "famc/widgets/rd_chart.h"
#include "famc/widgets/readouts_panel.h"
#include "famc/widgets/session_export.h"
#include "famc/widgets/timeline_widget.h"
#include "famc/widgets/vertex_info_panel.h"

namespace famc::widgets {

namespace {

constexpr const char* kGeometryKey = "inspector/geometry";
constexpr const char* kSplitterKey = "inspector/splitter";
constexpr const char* kDockStateKey = "inspector/docks";
// Bumped when the default dock layout changes, so that a layout stored by an older version is
// not restored over the new one.
constexpr int kDockStateVersion = 2;
constexpr const char* kViewModeKey = "inspector/viewMode";
constexpr const char* kCameraModeKey = "inspector/cameraMode";
// The default layout's sizes (pixels at 1x), for a window of about 1440 x 900.
constexpr int kLeftDockWidth = 372;
constexpr int kHeatmapDockWidth = 280;
constexpr int kRdDockWidth = 500;
constexpr int kHistogramDockWidth = 280;
constexpr int kBottomDockHeight = 290;
// The share of the screen's available area a new window takes.
constexpr double kScreenShare = 0.9;

// The first local file or folder among the URLs of a drag, or empty.
QString FirstLocalPath(const QMimeData* mime) {
  if (mime == nullptr || !mime->hasUrls()) return {};
  for (const QUrl& url : mime->urls()) {
    if (url.isLocalFile() && QFileInfo::exists(url.toLocalFile())) return url.toLocalFile();
  }
  return {};
}

}  // namespace

InspectorWindow::InspectorWindow(AnimationLoader loader, QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("FAMC Inspector"));
  session_ = new InspectionSession(this);
  views_ = new ComparisonViews(this);
  views_->setSession(session_);
  timeline_ = new TimelineWidget(this);
  timeline_->setSession(session_);
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(4, 4, 4, 0);
  layout->addWidget(views_, 1);
  layout->addWidget(timeline_);
  setCentralWidget(central);

  opener_ = new AnimationOpener(std::move(loader), session_, this);
  status_bar_ = new InspectorStatusBar(this);
  setStatusBar(status_bar_);
  status_bar_->followSession(session_);
  status_bar_->followLoading(opener_);
  connect(session_, &InspectionSession::originalChanged, this, [this] {
    const QString name = QString::fromStdString(session_->original()->name);
    setWindowTitle(name.isEmpty() ? tr("FAMC Inspector") : tr("FAMC Inspector - %1").arg(name));
  });

  CreateDocks();
  exporter_ = new SessionExport(session_, views_, rd_chart_, this);
  connect(exporter_, &SessionExport::saved, status_bar_,
          [this](const QString& path) { status_bar_->notify(tr("Saved %1").arg(path)); });
  CreateFileMenu();
  CreateViewMenu();
  CreatePlaybackMenu();
  CreateHelpMenu();
  setAcceptDrops(true);
  views_->decodedView()->setFocus();  // the transport shortcuts work from the start
  const QRect available =
      screen() != nullptr ? screen()->availableGeometry() : QRect(0, 0, 1600, 1000);
  const QSize size(static_cast<int>(available.width() * kScreenShare),
                   static_cast<int>(available.height() * kScreenShare));
  setGeometry(QStyle::alignedRect(Qt::LeftToRight, Qt::AlignCenter, size, available));
  RestoreSettings();
}

InspectorWindow::~InspectorWindow() {
  opener_->cancel();
  encodeController()->cancel();
}

EncodeController* InspectorWindow::encodeController() const { return live_encoding_->controller(); }

QLabel* InspectorWindow::encodeStatusLabel() const { return status_bar_->encodeStatusLabel(); }

void InspectorWindow::CreateDocks() {
  encode_panel_ = new EncodePanel(this);
  encode_panel_->setObjectName("encodePanel");
  live_encoding_ = new LiveEncoding(session_, encode_panel_, this);
  status_bar_->followEncoding(live_encoding_->controller());
  connect(live_encoding_, &LiveEncoding::outcomeRejected, status_bar_, [this](const QString& why) {
    status_bar_->notify(tr("Cannot show the result: %1").arg(why));
  });
  readouts_ = new ReadoutsPanel(this);
  readouts_->setObjectName("readoutsPanel");
  readouts_->setSession(session_);
  heatmap_panel_ = new HeatmapPanel(this);
  heatmap_panel_->setObjectName("heatmapPanel");
  heatmap_panel_->setSession(session_);
  rd_chart_ = new RdChart(this);
  rd_chart_->setObjectName("rdChart");
  rd_chart_->setSession(session_);
  connect(rd_chart_, &RdChart::computeRequested, this,
          [this] { rd_chart_->compute(encode_panel_->options()); });
  histogram_ = new ErrorHistogram(this);
  histogram_->setObjectName("errorHistogram");
  histogram_->setSession(session_);
  vertex_info_ = new VertexInfoPanel(this);
  vertex_info_->setObjectName("vertexInfoPanel");
  vertex_info_->setSession(session_);

  // Left: the encoder's controls and read-outs over the whole height. Under the views: the
  // heat map, the RD chart and the histogram (or vertex) side by side, so that the views keep
  // most of the width.
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  QDockWidget* encode_dock =
      AddDock(tr("Encode"), "encodeDock", encode_panel_, Qt::LeftDockWidgetArea);
  QDockWidget* readouts_dock =
      AddDock(tr("Read-outs"), "readoutsDock", readouts_, Qt::LeftDockWidgetArea);
  QDockWidget* heatmap_dock =
      AddDock(tr("Heatmap"), "heatmapDock", heatmap_panel_, Qt::BottomDockWidgetArea);
  QDockWidget* rd_dock =
      AddDock(tr("Rate-distortion"), "rdDock", rd_chart_, Qt::BottomDockWidgetArea);
  QDockWidget* histogram_dock =
      AddDock(tr("Histogram"), "histogramDock", histogram_, Qt::BottomDockWidgetArea);
  QDockWidget* vertex_dock =
      AddDock(tr("Vertex"), "vertexDock", vertex_info_, Qt::BottomDockWidgetArea);
  splitDockWidget(heatmap_dock, rd_dock, Qt::Horizontal);
  splitDockWidget(rd_dock, histogram_dock, Qt::Horizontal);
  tabifyDockWidget(histogram_dock, vertex_dock);
  histogram_dock->raise();
  resizeDocks({encode_dock}, {kLeftDockWidth}, Qt::Horizontal);
  resizeDocks({encode_dock, readouts_dock}, {3, 1}, Qt::Vertical);
  resizeDocks({heatmap_dock, rd_dock, histogram_dock},
              {kHeatmapDockWidth, kRdDockWidth, kHistogramDockWidth}, Qt::Horizontal);
  resizeDocks({rd_dock}, {kBottomDockHeight}, Qt::Vertical);
  connect(session_, &InspectionSession::selectedVertexChanged, vertex_dock, [vertex_dock](int v) {
    if (v >= 0) vertex_dock->raise();
  });
}

QDockWidget* InspectorWindow::AddDock(const QString& title, const char* name, QWidget* body,
                                      Qt::DockWidgetArea area) {
  // In a scroll area, so that the panels never force a minimum window size.
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(body);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(name);
  dock->setWidget(scroll);
  addDockWidget(area, dock);
  return dock;
}

QImage InspectorWindow::screenshot() {
  QImage image = grab().toImage().convertToFormat(QImage::Format_RGBA8888);
  QPainter painter(&image);
  // QWidget::grab does not include the views' native windows; paint their renders over it.
  for (AnimationView* view : {originalView(), decodedView()}) {
    const QPoint origin = view->mapTo(this, QPoint(0, 0));
    painter.drawImage(QRect(origin, view->size()), view->screenshot());
  }
  return image;
}

void InspectorWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (!FirstLocalPath(event->mimeData()).isEmpty()) event->acceptProposedAction();
}

void InspectorWindow::dropEvent(QDropEvent* event) {
  const QString path = FirstLocalPath(event->mimeData());
  if (path.isEmpty()) return;
  event->acceptProposedAction();
  if (!opener_->open(path)) status_bar_->notify(tr("A file is still loading"));
}

void InspectorWindow::closeEvent(QCloseEvent* event) {
  SaveSettings();
  QMainWindow::closeEvent(event);
}

void InspectorWindow::SaveSettings() const {
  QSettings settings;
  settings.setValue(kGeometryKey, saveGeometry());
  settings.setValue(kSplitterKey, views_->saveSplitterState());
  settings.setValue(kDockStateKey, saveState(kDockStateVersion));
  settings.setValue(kViewModeKey, static_cast<int>(views_->viewMode()));
  settings.setValue(kCameraModeKey, static_cast<int>(views_->cameraMode()));
}

void InspectorWindow::RestoreSettings() {
  QSettings settings;
  // Dock layout first: restoreState() may resize the window, the stored geometry wins.
  if (settings.contains(kDockStateKey)) {
    restoreState(settings.value(kDockStateKey).toByteArray(), kDockStateVersion);
  }
  if (settings.contains(kGeometryKey)) restoreGeometry(settings.value(kGeometryKey).toByteArray());
  if (settings.contains(kSplitterKey))
    views_->restoreSplitterState(settings.value(kSplitterKey).toByteArray());
  const int mode = settings.value(kViewModeKey, 0).toInt();
  if (mode >= 0 && mode <= static_cast<int>(ViewMode::kOverlay)) {
    views_->setViewMode(static_cast<ViewMode>(mode));
  }
  const int camera = settings.value(kCameraModeKey, 0).toInt();
  if (camera >= 0 && camera <= static_cast<int>(CameraMode::kFixed)) {
    views_->setCameraMode(static_cast<CameraMode>(camera));
  }
}

}  // namespace famc::widgets
