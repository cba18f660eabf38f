// famc/widgets/inspector_window.h: the main window of FAMC Inspector.
//
// Original (left) and decoded (right) animation views with one shared camera, a timeline
// below them, File > Open (file or folder). Loading runs on a worker thread (QtConcurrent) with
// a progress bar in the status bar; a failed load shows a (non-blocking) message box with the
// Status message and keeps the previous animation. Until the codec fills the decoded side it
// shows the original. Live re-encoding: the Encode dock (EncodePanel) drives an EncodeController
// on the shown original; every finished re-encode replaces the decoded side and the Read-outs
// dock (ReadoutsPanel), the progress shows in the status bar, a codec error goes to the status
// bar's encode label and the last good result stays. The Heatmap dock (HeatmapPanel) colours both
// views through a HeatmapPresenter (one range for both) and toggles cluster borders; the RD dock
// (RdChart) computes Pareto fronts on request and marks the current encode. Window geometry is
// stored with QSettings (organisation and application name of the QCoreApplication). GUI thread
// only.
#pragma once

#include <QFutureWatcher>
#include <QMainWindow>
#include <array>
#include <memory>

#include "famc/animation.h"
#include "famc/status.h"
#include "famc/widgets/animation_loader.h"
#include "famc/widgets/decoded_export.h"
#include "famc/widgets/recent_files.h"
#include "famc/widgets/screenshot_export.h"
#include "famc/widgets/screenshot_sidecar.h"

class QAction;
class QDockWidget;
class QDragEnterEvent;
class QDropEvent;
class QMenu;
class QLabel;
class QProgressBar;
class QSplitter;

namespace famc {
class CancellationToken;
}

namespace famc::widgets {

class AnimationView;
class EncodeController;
class ErrorHistogram;
class VertexInfoPanel;
class VertexPicker;
class EncodePanel;
class HeatmapPanel;
class HeatmapPresenter;
class RdChart;
class ReadoutsPanel;
class TimelineWidget;

enum class ViewMode {
  kSideBySide,  // original left, decoded right
  kFlip,        // one view at a time; flipViews() swaps original and decoded (A/B)
  kOverlay,     // the decoded view alone, the original drawn over it as edges
};

class InspectorWindow : public QMainWindow {
  Q_OBJECT

 public:
  // `loader` reads files for openPath() (usually ReadAnimationLoader()).
  explicit InspectorWindow(AnimationLoader loader, QWidget* parent = nullptr);
  // Cancels a running load and waits for it.
  ~InspectorWindow() override;

  // Shows `animation` as the original and, until setDecoded(), also as the decoded side; resets
  // the timeline and the camera. An invalid animation is refused (returned Status) and the
  // previous one stays.
  Status setOriginal(std::shared_ptr<const Animation> animation);
  Status setOriginal(const Animation& animation);
  // Shows the decoded animation on the right (same camera and timeline frame). The original
  // must be shown first and have the same vertex count; otherwise InvalidArgument.
  Status setDecoded(std::shared_ptr<const Animation> animation);
  Status setDecoded(const Animation& animation);

  // Starts loading `path` (a mesh/point-cache file or a folder of frames) in the background.
  // Returns false, doing nothing, while another load runs. Emits loadFinished when done.
  bool openPath(const QString& path);
  bool isLoading() const;

  // The whole window as an image, the OpenGL views included (device pixels).
  QImage screenshot();
  // Renders `views` (side by side for kBoth) at `scale` (1, 2 or 4) and writes `png_path` plus
  // its JSON sidecar (input, parameters, frame, camera, colour range, measures), atomically.
  // `png_path` may contain the tokens of ExpandScreenshotName (e.g. "{input}_f{frame}.png").
  Status exportScreenshot(const QString& png_path, ScreenshotViews views, int scale);
  // Writes the last encode result (decoded animation or .famc stream) to `path`; refuses to
  // overwrite the input. InvalidArgument before the first encode result.
  Status exportDecoded(const QString& path, DecodedExportFormat format);

  void setViewMode(ViewMode mode);
  ViewMode viewMode() const { return view_mode_; }
  // In kFlip mode: true while the decoded side is the one shown.
  bool flipShowsDecoded() const { return flip_shows_decoded_; }
  RecentFiles& recentFiles() { return recent_files_; }

  AnimationView* originalView() const { return original_view_; }
  AnimationView* decodedView() const { return decoded_view_; }
  TimelineWidget* timeline() const { return timeline_; }
  EncodePanel* encodePanel() const { return encode_panel_; }
  EncodeController* encodeController() const { return encode_controller_; }
  ReadoutsPanel* readoutsPanel() const { return readouts_; }
  HeatmapPanel* heatmapPanel() const { return heatmap_panel_; }
  HeatmapPresenter* heatmapPresenter() const { return heatmap_presenter_; }
  RdChart* rdChart() const { return rd_chart_; }
  ErrorHistogram* errorHistogram() const { return histogram_; }
  VertexInfoPanel* vertexInfoPanel() const { return vertex_info_; }
  VertexPicker* vertexPicker() const { return vertex_picker_; }
  // The status-bar label with the state of the live re-encode (progress, errors).
  QLabel* encodeStatusLabel() const { return encode_status_; }
  // The path of the animation shown (empty for in-memory ones).
  const QString& currentPath() const { return current_path_; }

 public slots:
  void resetCamera();
  void showOpenFileDialog();
  void showOpenFolderDialog();
  void showExportScreenshotDialog();
  void showExportDecodedDialog();
  void showExportReportDialog();
  void showShortcutCheatSheet();
  // Opens the shown path again (keeping the camera); does nothing without one.
  void reload();
  // kFlip: swaps the shown side; other modes: switches to kFlip showing the decoded side.
  void flipViews();
  // Stores the shared camera's pose in QSettings / moves the camera to the stored pose (returns
  // false when none is stored or it is invalid).
  void saveViewpoint();
  bool restoreViewpoint();

 signals:
  // ok: the animation at `path` is shown; otherwise `message` is the Status text shown.
  void loadFinished(bool ok, const QString& path, const QString& message);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  struct LoadResult;
  void CreateActions();
  void CreateFileMenu();
  void CreateViewMenu();
  void CreatePlaybackMenu();
  void AddTransportShortcut(QAction* action);
  void RebuildRecentMenu();
  void ApplyViewMode();
  void CreateEncodeDocks();
  void CreateInspectionDocks();
  void CreateHelpMenu();
  void UpdateHistogram();
  void OnVertexPicked(int vertex);
  QDockWidget* AddDock(const QString& title, const char* name, QWidget* body,
                       Qt::DockWidgetArea area);
  void OnEncodeResult();
  ScreenshotContext CurrentScreenshotContext(ScreenshotViews views, int scale) const;
  void OnLoadFinished();
  void ShowError(const QString& title, const QString& message);
  void SaveSettings() const;
  void RestoreSettings();

  AnimationLoader loader_;
  AnimationView* original_view_;
  AnimationView* decoded_view_;
  QLabel* original_title_;
  QLabel* decoded_title_;
  QSplitter* splitter_;
  TimelineWidget* timeline_;
  QProgressBar* progress_bar_;
  QLabel* info_label_;
  QLabel* encode_status_;
  QProgressBar* encode_progress_;
  EncodePanel* encode_panel_;
  ReadoutsPanel* readouts_;
  EncodeController* encode_controller_;
  HeatmapPanel* heatmap_panel_;
  HeatmapPresenter* heatmap_presenter_;
  RdChart* rd_chart_;
  ErrorHistogram* histogram_ = nullptr;
  QDockWidget* histogram_dock_ = nullptr;
  int64_t histogram_range_request_ = 0;  // EncodeOutcome::request_id histogram_range_ is of
  ScalarRange histogram_range_;
  VertexInfoPanel* vertex_info_ = nullptr;
  QDockWidget* vertex_dock_ = nullptr;
  VertexPicker* vertex_picker_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  std::array<QAction*, 3> view_mode_actions_{};
  RecentFiles recent_files_;
  ViewMode view_mode_ = ViewMode::kSideBySide;
  bool flip_shows_decoded_ = true;
  bool keep_camera_on_load_ = false;
  QString current_path_;
  QString loading_path_;
  std::shared_ptr<CancellationToken> cancel_;
  QFutureWatcher<std::shared_ptr<LoadResult>> watcher_;
};

}  // namespace famc::widgets
