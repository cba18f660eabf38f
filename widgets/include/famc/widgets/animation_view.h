// famc/widgets/animation_view.h: a famc::Animation shown as a lit VTK surface.
//
// The triangles are uploaded once per setAnimation(); setFrame() only copies that frame's
// positions into the existing points array and marks it Modified() (no new actor, mapper or
// pipeline). Optional per-vertex scalars (e.g. error or cluster id) colour the surface through
// lookupTable(), with a scalar bar. GUI thread only.
#pragma once

#include <vtkNew.h>
#include <QString>
#include <array>
#include <memory>
#include <span>

#include "famc/animation.h"
#include "famc/widgets/vtk_view_widget.h"

class vtkActor;
class vtkFloatArray;
class vtkLookupTable;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkPolyDataNormals;
class vtkScalarBarActor;

namespace famc::widgets {

// Background colour of every animation view (RGB in [0, 1]).
inline constexpr std::array<double, 3> kViewBackground = {0.32, 0.34, 0.38};

class AnimationView : public VtkViewWidget {
  Q_OBJECT

 public:
  explicit AnimationView(QWidget* parent = nullptr);
  ~AnimationView() override;

  // Shows `animation` (shared, not copied; may be null to show nothing) at frame 0, keeping the
  // camera. Clears the scalars when the vertex count changes. An animation that fails
  // Animation::Validate() is not shown (the view becomes empty) and the Status is returned.
  Status setAnimation(std::shared_ptr<const Animation> animation);
  const std::shared_ptr<const Animation>& animation() const { return animation_; }

  // Shows frame `frame`, clamped to [0, frame_count - 1].
  void setFrame(int frame);
  int frame() const { return frame_; }
  int frameCount() const;

  // Colours vertices by `values` (one per vertex) mapped linearly over [min_value, max_value]
  // through lookupTable(); shows a scalar bar titled `title`. Returns InvalidArgument when the
  // size differs from the vertex count or the range is empty or not finite.
  Status setPointScalars(std::span<const float> values, double min_value, double max_value,
                         const QString& title);
  // Back to the plain surface colour; hides the scalar bar.
  void clearPointScalars();
  bool hasPointScalars() const { return has_scalars_; }
  // The table used for scalars (blue-to-red by default); callers may reconfigure it, e.g. for
  // categorical cluster colours, then call requestRender().
  vtkLookupTable* lookupTable() const;
  vtkScalarBarActor* scalarBar() const;

  // Axis-aligned bounds over all frames (xmin, xmax, ymin, ymax, zmin, zmax); all zero when empty.
  const std::array<double, 6>& animationBounds() const { return bounds_; }

  // The single surface actor, its mapper and polydata (for tests and overlays).
  vtkActor* surfaceActor() const;
  vtkPolyDataMapper* surfaceMapper() const;
  vtkPolyData* surface() const;

 private:
  void UploadConnectivity();
  void ComputeBounds();

  std::shared_ptr<const Animation> animation_;
  int frame_ = 0;
  bool has_scalars_ = false;
  std::array<double, 6> bounds_{};
  vtkNew<vtkPolyData> surface_;
  vtkNew<vtkPolyDataNormals> normals_;
  vtkNew<vtkPolyDataMapper> mapper_;
  vtkNew<vtkActor> actor_;
  vtkNew<vtkLookupTable> lookup_table_;
  vtkNew<vtkScalarBarActor> scalar_bar_;
};

// Makes every view in `views` use the camera of views[0]; null entries are skipped.
void ShareCamera(std::span<VtkViewWidget* const> views);

// Fits the (shared) camera of `views` to the union of their animations' bounds over all frames,
// so playback stays in view, and re-renders them. Views without an animation are ignored.
void ResetCameraToAnimations(std::span<AnimationView* const> views);

}  // namespace famc::widgets
