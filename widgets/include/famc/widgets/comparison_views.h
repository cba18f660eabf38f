// famc/widgets/comparison_views.h: the original and the decoded animation side by side.
//
// Two titled AnimationViews in a splitter with one shared camera, the HeatmapPresenter that
// colours them and the VertexPicker that picks on them. Following an InspectionSession
// (setSession): a new original is shown on both sides (the camera is fitted to it unless the
// session says the input was reloaded), the decoded side shows the session's decoded animation
// (titled with the encode's bpfv and KG once it shows an outcome), both views show the session's
// frame, a pick selects the vertex in the session and the selection is highlighted.
//
// View modes: side by side; A/B flip (one view at a time, flipViews() swaps them); difference
// overlay (the decoded view alone, the original drawn over it as edges). The viewpoint of the
// shared camera can be saved in and restored from QSettings ("inspector/viewpoint"). GUI thread
// only.
#pragma once

#include <QWidget>
#include <memory>

#include "famc/status.h"
#include "famc/widgets/core/screenshot_sidecar.h"

class QLabel;
class QSplitter;

namespace famc::widgets {

class AnimationView;
class HeatmapPresenter;
class InspectionSession;
class VertexPicker;

enum class ViewMode {
  kSideBySide,  // original left, decoded right
  kFlip,        // one view at a time; flipViews() swaps original and decoded (A/B)
  kOverlay,     // the decoded view alone, the original drawn over it as edges
};

class ComparisonViews : public QWidget {
  Q_OBJECT

 public:
  explicit ComparisonViews(QWidget* parent = nullptr);
  // Destroys the presenter (its overlays detach from the views) before the views.
  ~ComparisonViews() override;

  // Follows `session` (not owned; must outlive this widget), the heatmap presenter too. Call once.
  void setSession(InspectionSession* session);

  void setViewMode(ViewMode mode);
  ViewMode viewMode() const { return view_mode_; }
  // In kFlip mode: true while the decoded side is the one shown.
  bool flipShowsDecoded() const { return flip_shows_decoded_; }

  // `views` rendered at `scale` (1, 2 or 4; see RenderViewAtScale), kBoth side by side with a
  // 4 * scale pixel gap. Device pixels.
  StatusOr<QImage> render(ScreenshotViews views, int scale);

  // The splitter's sizes (QSplitter::saveState / restoreState).
  QByteArray saveSplitterState() const;
  void restoreSplitterState(const QByteArray& state);

  AnimationView* originalView() const { return original_view_; }
  AnimationView* decodedView() const { return decoded_view_; }
  HeatmapPresenter* heatmapPresenter() const { return presenter_.get(); }
  VertexPicker* vertexPicker() const { return picker_; }
  QLabel* decodedTitle() const { return decoded_title_; }

 public slots:
  // Fits the shared camera to both animations over all frames.
  void resetCamera();
  // kFlip: swaps the shown side; other modes: switches to kFlip showing the decoded side.
  void flipViews();
  // Stores the shared camera's pose in QSettings / moves the camera to the stored pose (returns
  // false when none is stored or it is invalid).
  void saveViewpoint();
  bool restoreViewpoint();

 signals:
  void viewModeChanged(famc::widgets::ViewMode mode);

 private:
  void OnOriginalChanged();
  void OnDecodedChanged();
  void UpdateDecodedTitle();
  void ApplyViewMode();

  InspectionSession* session_ = nullptr;
  AnimationView* original_view_;
  AnimationView* decoded_view_;
  QLabel* original_title_;
  QLabel* decoded_title_;
  QSplitter* splitter_;
  VertexPicker* picker_;
  std::unique_ptr<HeatmapPresenter> presenter_;
  ViewMode view_mode_ = ViewMode::kSideBySide;
  bool flip_shows_decoded_ = true;
};

}  // namespace famc::widgets
