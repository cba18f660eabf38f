// famc/widgets/animation_view.h: a famc::Animation shown as a lit VTK surface.
//
// The triangles are uploaded once per setAnimation(); setFrame() only copies that frame's
// positions into the existing points array and marks it Modified() (no new actor, mapper or
// pipeline). Optional per-vertex scalars (e.g. error or cluster id) colour the surface through
// lookupTable() (the colour bar is drawn outside the view, famc/widgets/colour_legend.h); without
// them the surface is a plain neutral grey (kPlainSurfaceColour). Vertex normals are recomputed per
// frame in one pass over the triangles into the existing normals array (unit face normals summed at
// each vertex, then normalised), so the mapper reads the surface polydata directly.
//
// Difference overlay: setOverlayAnimation() draws another animation with the same vertex count
// (e.g. the original over the decoded surface) at the same frame as unique mesh edges in
// kOverlayColour, unlit, 1.5 px wide, drawn slightly in front of coincident surface pixels;
// optionally one segment per vertex from this view's position to the overlay's, for vertices whose
// displacement exceeds a fraction of this animation's bounding-box diagonal. setFrame() updates
// the overlay's points (and segments) in place: no actor, mapper or polydata is created per
// frame. GUI thread only.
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

namespace famc::widgets {

// Background colour of every animation view (RGB in [0, 1]).
inline constexpr std::array<double, 3> kViewBackground = {0.32, 0.34, 0.38};
// Colour of a surface without scalars (RGB in [0, 1]): a neutral grey, so that the plain view
// reads as "no colour coding" next to a heat map.
inline constexpr std::array<double, 3> kPlainSurfaceColour = {0.78, 0.78, 0.78};
// Colour of the overlay mesh edges (RGB in [0, 1]): magenta contrasts with the grey background,
// the beige surface and every colour of the default blue-to-red lookup table (yellow would not).
inline constexpr std::array<double, 3> kOverlayColour = {1.0, 0.0, 1.0};
// Colour of the displacement segments (RGB in [0, 1]).
inline constexpr std::array<double, 3> kDisplacementLineColour = {1.0, 1.0, 1.0};
// Default setOverlayLineThreshold(): 0.2% of the bounding-box diagonal.
inline constexpr double kDefaultOverlayLineThreshold = 0.002;

class AnimationView : public VtkViewWidget {
  Q_OBJECT

 public:
  explicit AnimationView(QWidget* parent = nullptr);
  ~AnimationView() override;

  // Shows `animation` (shared, not copied; may be null to show nothing) at frame 0, keeping the
  // camera. Clears the scalars and the overlay when the vertex count changes. An animation that
  // fails Animation::Validate() is not shown (the view becomes empty) and the Status is returned.
  Status setAnimation(std::shared_ptr<const Animation> animation);
  const std::shared_ptr<const Animation>& animation() const { return animation_; }

  // Shows frame `frame`, clamped to [0, frame_count - 1]; the overlay shows the same frame,
  // clamped to its own frame count.
  void setFrame(int frame);
  int frame() const { return frame_; }
  int frameCount() const;

  // Colours vertices by `values` (one per vertex) mapped over [min_value, max_value] through
  // lookupTable() (linearly, or logarithmically when the table's scale is log10). Returns
  // InvalidArgument when the size differs from the vertex count or the range is empty or not
  // finite.
  Status setPointScalars(std::span<const float> values, double min_value, double max_value);
  // Back to the plain surface colour.
  void clearPointScalars();
  bool hasPointScalars() const { return has_scalars_; }
  // The table used for scalars (256 entries of the sequential map by default); callers may
  // reconfigure it, e.g. for categorical cluster colours, then call requestRender().
  vtkLookupTable* lookupTable() const;

  // Axis-aligned bounds over all frames (xmin, xmax, ymin, ymax, zmin, zmax); all zero when empty.
  const std::array<double, 6>& animationBounds() const { return bounds_; }

  // The single surface actor, its mapper and polydata (for tests and overlays).
  vtkActor* surfaceActor() const;
  vtkPolyDataMapper* surfaceMapper() const;
  vtkPolyData* surface() const;

  // Draws `other` (shared, not copied) as the difference overlay; null removes it. Returns
  // InvalidArgument (overlay unchanged) when no animation is shown, when `other` fails
  // Animation::Validate(), or when its vertex count differs from the view's animation.
  Status setOverlayAnimation(std::shared_ptr<const Animation> other);
  const std::shared_ptr<const Animation>& overlayAnimation() const { return overlay_animation_; }
  bool hasOverlay() const { return overlay_animation_ != nullptr; }
  // Shows (default: hidden) one segment per vertex from this view's position to the overlay's
  // when their distance exceeds overlayLineThreshold() * bounding-box diagonal (over all frames).
  void setOverlayDisplacementLines(bool shown);
  bool overlayDisplacementLines() const { return displacement_lines_shown_; }
  // `fraction` of the bounding-box diagonal (dimensionless, default 0.002). InvalidArgument when
  // negative or not finite (threshold unchanged).
  Status setOverlayLineThreshold(double fraction);
  double overlayLineThreshold() const { return line_threshold_; }
  // The overlay's edge actor and its polydata (points: the overlay's frame; lines: unique edges
  // of its triangles), and the displacement segments' actor and polydata (points: 2V, this
  // view's positions then the overlay's; one line cell per vertex above the threshold). All four
  // exist for the view's lifetime; the actors are in the renderer only while hasOverlay() (the
  // segments' actor also only while overlayDisplacementLines()).
  vtkActor* overlayActor() const;
  vtkPolyData* overlayMesh() const;
  vtkActor* displacementLinesActor() const;
  vtkPolyData* displacementLines() const;

 private:
  void UploadConnectivity();
  // Bounds of every frame's positions into `bounds`; false when a position is not finite or the
  // position or frame-name count does not fit the counts (Validate() then says what is wrong).
  static bool ScanBounds(const Animation& animation, std::array<double, 6>& bounds);
  void UpdateNormals();
  void UpdateOverlayPoints();
  void UpdateDisplacementLines();
  void AttachOverlayActors();

  std::shared_ptr<const Animation> animation_;
  int frame_ = 0;
  bool has_scalars_ = false;
  std::array<double, 6> bounds_{};
  double diagonal_ = 0;  // of bounds_, = BoundingBoxDiagonal(*animation_)
  vtkNew<vtkPolyData> surface_;
  vtkNew<vtkFloatArray> normals_;  // point normals of surface_, recomputed per frame
  vtkNew<vtkPolyDataMapper> mapper_;
  vtkNew<vtkActor> actor_;
  vtkNew<vtkLookupTable> lookup_table_;

  std::shared_ptr<const Animation> overlay_animation_;
  bool displacement_lines_shown_ = false;
  double line_threshold_ = kDefaultOverlayLineThreshold;
  vtkNew<vtkPolyData> overlay_mesh_;
  vtkNew<vtkPolyDataMapper> overlay_mapper_;
  vtkNew<vtkActor> overlay_actor_;
  vtkNew<vtkPolyData> displacement_lines_;
  vtkNew<vtkPolyDataMapper> displacement_mapper_;
  vtkNew<vtkActor> displacement_actor_;
};

// Makes every view in `views` use the camera of views[0]; null entries are skipped.
void ShareCamera(std::span<VtkViewWidget* const> views);

// Fits the (shared) camera of `views` to the union of their animations' bounds over all frames,
// so playback stays in view, and re-renders them. Views without an animation are ignored.
void ResetCameraToAnimations(std::span<AnimationView* const> views);

}  // namespace famc::widgets
