// famc/widgets/inspector_window.h: the main window of FAMC Inspector.
//
// The window only assembles: an InspectionSession (the original, the decoded animation, the
// encode outcome, the frame, the heatmap choice, the selected vertex) that every part follows;
// the ComparisonViews (original left, decoded right, one camera) above the TimelineWidget; the
// docks Encode (EncodePanel, driven by LiveEncoding), Read-outs, Heatmap, Rate-distortion,
// Histogram and Vertex; the InspectorStatusBar; the AnimationOpener (File > Open, recent files,
// drag and drop, load errors) and the SessionExport (screenshots, decoded animation, report); the
// menus and their shortcuts. Window geometry, splitter, dock layout and view mode are stored with
// QSettings (organisation and application name of the QCoreApplication). GUI thread only.
#pragma once

#include <QMainWindow>

#include "famc/widgets/animation_loader.h"
#include "famc/widgets/comparison_views.h"

class QDockWidget;
class QDragEnterEvent;
class QDropEvent;
class QLabel;

namespace famc::widgets {

class AnimationOpener;
class AnimationView;
class EncodeController;
class EncodePanel;
class ErrorHistogram;
class HeatmapPanel;
class HeatmapPresenter;
class InspectionSession;
class InspectorStatusBar;
class LiveEncoding;
class RdChart;
class ReadoutsPanel;
class SessionExport;
class TimelineWidget;
class VertexInfoPanel;
class VertexPicker;

class InspectorWindow : public QMainWindow {
  Q_OBJECT

 public:
  // `loader` reads files for opener()->open() (usually ReadAnimationLoader()).
  explicit InspectorWindow(AnimationLoader loader, QWidget* parent = nullptr);
  // Cancels a running load and the live encode, and waits for them.
  ~InspectorWindow() override;

  // The whole window as an image, the OpenGL views included (device pixels).
  QImage screenshot();

  InspectionSession* session() const { return session_; }
  AnimationOpener* opener() const { return opener_; }
  SessionExport* exporter() const { return exporter_; }
  ComparisonViews* views() const { return views_; }
  AnimationView* originalView() const { return views_->originalView(); }
  AnimationView* decodedView() const { return views_->decodedView(); }
  HeatmapPresenter* heatmapPresenter() const { return views_->heatmapPresenter(); }
  VertexPicker* vertexPicker() const { return views_->vertexPicker(); }
  TimelineWidget* timeline() const { return timeline_; }
  EncodePanel* encodePanel() const { return encode_panel_; }
  EncodeController* encodeController() const;
  ReadoutsPanel* readoutsPanel() const { return readouts_; }
  HeatmapPanel* heatmapPanel() const { return heatmap_panel_; }
  RdChart* rdChart() const { return rd_chart_; }
  ErrorHistogram* errorHistogram() const { return histogram_; }
  VertexInfoPanel* vertexInfoPanel() const { return vertex_info_; }
  InspectorStatusBar* inspectorStatusBar() const { return status_bar_; }
  // The status-bar label with the state of the live re-encode (progress, errors).
  QLabel* encodeStatusLabel() const;

 public slots:
  void showShortcutCheatSheet();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void CreateDocks();
  QDockWidget* AddDock(const QString& title, const char* name, QWidget* body,
                       Qt::DockWidgetArea area);
  void CreateFileMenu();
  void CreateViewMenu();
  void CreatePlaybackMenu();
  void CreateHelpMenu();
  void AddTransportShortcut(QAction* action);
  void SaveSettings() const;
  void RestoreSettings();

  InspectionSession* session_;
  ComparisonViews* views_;
  TimelineWidget* timeline_;
  InspectorStatusBar* status_bar_;
  AnimationOpener* opener_;
  SessionExport* exporter_ = nullptr;
  EncodePanel* encode_panel_ = nullptr;
  LiveEncoding* live_encoding_ = nullptr;
  ReadoutsPanel* readouts_ = nullptr;
  HeatmapPanel* heatmap_panel_ = nullptr;
  RdChart* rd_chart_ = nullptr;
  ErrorHistogram* histogram_ = nullptr;
  VertexInfoPanel* vertex_info_ = nullptr;
};

}  // namespace famc::widgets
