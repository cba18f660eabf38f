// famc/widgets/vertex_picker.h: clicking a vertex of an AnimationView, and highlighting it.
//
// VertexPicker watches the left button of every attached view through an event filter (the
// events still reach VTK, so dragging keeps rotating the camera). A press and release less than
// kClickSlop logical pixels apart, with no move beyond that in between, is a click: the surface
// at the view's current frame is ray-picked (vtkCellPicker against surfaceActor() only) and the
// triangle corner nearest the hit point is reported through vertexPicked(); a click on the
// background emits nothing. The highlighted vertex is drawn as a small sphere on every attached
// view and follows the view's frame (and disappears while the vertex does not exist there).
// GUI thread only. The picker may outlive its views (they detach when destroyed).
#pragma once

#include <QObject>
#include <QPoint>
#include <QPointer>
#include <memory>
#include <optional>
#include <vector>

class vtkActor;

namespace famc::widgets {

class AnimationView;

// The vertex nearest the surface point under `widget_pos` (logical widget pixels, origin top
// left, as QMouseEvent::position()) at the view's current frame; nullopt when the ray misses the
// surface or the view shows nothing. Renders nothing; the view must have been shown (its render
// window knows its size).
std::optional<int> PickVertex(AnimationView& view, QPoint widget_pos);

class VertexPicker : public QObject {
  Q_OBJECT

 public:
  // Largest press-to-release distance (logical pixels, each axis) that still counts as a click.
  static constexpr int kClickSlop = 4;

  explicit VertexPicker(QObject* parent = nullptr);
  ~VertexPicker() override;

  // Starts watching `view` (not owned; null or already attached: returns its index or -1) and
  // shows the current highlight on it. Returns the view's index, used in vertexPicked().
  int attach(AnimationView* view);
  int viewCount() const { return static_cast<int>(views_.size()); }

  // Highlights `vertex` on every attached view (-1, or any negative value, clears). A vertex
  // beyond a view's vertex count is not drawn on that view.
  void setHighlightedVertex(int vertex);
  int highlightedVertex() const { return highlighted_; }
  // When true (the default) a successful pick also highlights the picked vertex.
  void setHighlightOnPick(bool enabled) { highlight_on_pick_ = enabled; }

  // The highlight actor of view `view_index` (for tests); null when out of range or detached.
  vtkActor* highlightActor(int view_index) const;

 signals:
  // A click on the surface of view `view_index` hit vertex `vertex_id` (0-based).
  void vertexPicked(int vertex_id, int view_index);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Attached;
  void UpdateHighlight(Attached& attached);

  std::vector<std::unique_ptr<Attached>> views_;
  int highlighted_ = -1;
  bool highlight_on_pick_ = true;
};

}  // namespace famc::widgets
