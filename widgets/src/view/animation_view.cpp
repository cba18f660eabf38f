#include "famc/widgets/animation_view.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "famc/widgets/core/colour_maps.h"

namespace famc::widgets {
namespace {

constexpr const char* kScalarsName = "famc_scalars";
constexpr float kOverlayLineWidth = 1.5f;

// Each undirected edge of `triangles` once, as (low, high) vertex pairs in sorted order.
std::vector<std::array<vtkIdType, 2>> UniqueEdges(std::span<const Triangle> triangles) {
  std::vector<std::array<vtkIdType, 2>> edges;
  edges.reserve(triangles.size() * 3);
  for (const Triangle& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const vtkIdType a = t[k], b = t[(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b)});
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// A float points array of `count` points (contents undefined).
vtkNew<vtkPoints> FloatPoints(vtkIdType count) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(count);
  return points;
}

void CopyIntoPoints(vtkPoints* points, vtkIdType first, std::span<const float> xyz) {
  auto* data = vtkFloatArray::SafeDownCast(points->GetData());
  std::memcpy(data->GetPointer(first * 3), xyz.data(), xyz.size_bytes());
  data->Modified();
  points->Modified();
}

void StyleOverlayActor(vtkActor* actor, vtkPolyDataMapper* mapper,
                       const std::array<double, 3>& colour) {
  mapper->ScalarVisibilityOff();
  // Lines lying on the surface win the depth test against it.
  mapper->SetResolveCoincidentTopologyToPolygonOffset();
  mapper->SetRelativeCoincidentTopologyLineOffsetParameters(-2, -2);
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetColor(colour[0], colour[1], colour[2]);
  property->SetLineWidth(kOverlayLineWidth);
  property->LightingOff();
  actor->PickableOff();
}

}  // namespace

AnimationView::AnimationView(QWidget* parent) : VtkViewWidget(parent) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  surface_->SetPoints(points);
  surface_->SetPolys(vtkNew<vtkCellArray>());

  // Smooth vertex normals, written by UpdateNormals() into this array each frame (a
  // vtkPolyDataNormals filter would build a new output, cell links and index buffers per frame).
  normals_->SetName("Normals");
  normals_->SetNumberOfComponents(3);
  surface_->GetPointData()->SetNormals(normals_);

  lookup_table_->SetNumberOfTableValues(256);
  for (int i = 0; i < 256; ++i) {
    const Rgb colour = SampleColourMap(ColourMap::kSequential, i / 255.0);
    lookup_table_->SetTableValue(i, colour.r, colour.g, colour.b, 1.0);
  }

  mapper_->SetInputData(surface_);
  mapper_->SetLookupTable(lookup_table_);
  mapper_->SetScalarModeToUsePointFieldData();
  mapper_->SelectColorArray(kScalarsName);
  mapper_->ScalarVisibilityOff();
  mapper_->InterpolateScalarsBeforeMappingOn();

  actor_->SetMapper(mapper_);
  vtkProperty* property = actor_->GetProperty();
  property->SetColor(kPlainSurfaceColour[0], kPlainSurfaceColour[1], kPlainSurfaceColour[2]);
  property->SetAmbient(0.12);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.25);
  property->SetSpecularPower(30.0);
  actor_->VisibilityOff();

  overlay_mesh_->SetPoints(FloatPoints(0));
  overlay_mesh_->SetLines(vtkNew<vtkCellArray>());
  overlay_mapper_->SetInputData(overlay_mesh_);
  StyleOverlayActor(overlay_actor_, overlay_mapper_, kOverlayColour);
  displacement_lines_->SetPoints(FloatPoints(0));
  displacement_lines_->SetLines(vtkNew<vtkCellArray>());
  displacement_mapper_->SetInputData(displacement_lines_);
  StyleOverlayActor(displacement_actor_, displacement_mapper_, kDisplacementLineColour);

  renderer()->SetBackground(kViewBackground[0], kViewBackground[1], kViewBackground[2]);
  renderer()->AddActor(actor_);
}

AnimationView::~AnimationView() = default;

vtkLookupTable* AnimationView::lookupTable() const { return lookup_table_; }
vtkActor* AnimationView::surfaceActor() const { return actor_; }
vtkPolyDataMapper* AnimationView::surfaceMapper() const { return mapper_; }
vtkPolyData* AnimationView::surface() const { return surface_; }
vtkActor* AnimationView::overlayActor() const { return overlay_actor_; }
vtkPolyData* AnimationView::overlayMesh() const { return overlay_mesh_; }
vtkActor* AnimationView::displacementLinesActor() const { return displacement_actor_; }
vtkPolyData* AnimationView::displacementLines() const { return displacement_lines_; }

int AnimationView::frameCount() const { return animation_ ? animation_->frame_count : 0; }

Status AnimationView::setAnimation(std::shared_ptr<const Animation> animation) {
  // A new outcome brings the same mesh with new positions: one pass over the positions then
  // finds the bounds and any bad value, and the connectivity stays uploaded. The full
  // Validate() (for its message) runs only when something is new or wrong.
  const bool same_mesh = animation != nullptr && animation_ != nullptr &&
                         animation->frame_count > 0 && animation_->frame_count > 0 &&
                         animation->vertex_count == animation_->vertex_count &&
                         animation->triangles == animation_->triangles;
  Status status;
  std::array<double, 6> bounds{};
  if (animation != nullptr) {
    const bool finite = ScanBounds(*animation, bounds);
    if (!same_mesh || !finite) status = animation->Validate();
    if (!status.ok()) animation = nullptr;
  }
  const int old_vertices = animation_ ? animation_->vertex_count : -1;
  animation_ = std::move(animation);
  if (animation_ == nullptr || animation_->vertex_count != old_vertices) {
    clearPointScalars();
    (void)setOverlayAnimation(nullptr);
  }
  if (animation_ == nullptr || !same_mesh) UploadConnectivity();
  bounds_ = animation_ ? bounds : std::array<double, 6>{};
  double squared = 0;
  for (int a = 0; a < 3; ++a)
    squared += (bounds_[2 * a + 1] - bounds_[2 * a]) * (bounds_[2 * a + 1] - bounds_[2 * a]);
  diagonal_ = std::sqrt(squared);
  frame_ = -1;
  setFrame(0);
  return status;
}

void AnimationView::UploadConnectivity() {
  const bool empty = animation_ == nullptr || animation_->frame_count == 0;
  const vtkIdType vertices = empty ? 0 : animation_->vertex_count;
  surface_->GetPoints()->SetNumberOfPoints(vertices);
  normals_->SetNumberOfTuples(vertices);
  vtkNew<vtkIdTypeArray> connectivity;
  vtkNew<vtkIdTypeArray> offsets;
  if (!empty) {
    const auto& triangles = animation_->triangles;
    connectivity->SetNumberOfValues(static_cast<vtkIdType>(triangles.size()) * 3);
    offsets->SetNumberOfValues(static_cast<vtkIdType>(triangles.size()) + 1);
    vtkIdType* ids = connectivity->GetPointer(0);
    vtkIdType* starts = offsets->GetPointer(0);
    for (size_t t = 0; t < triangles.size(); ++t) {
      starts[t] = static_cast<vtkIdType>(t) * 3;
      for (int k = 0; k < 3; ++k) ids[t * 3 + k] = triangles[t][k];
    }
    starts[triangles.size()] = static_cast<vtkIdType>(triangles.size()) * 3;
  } else {
    offsets->InsertNextValue(0);
  }
  surface_->GetPolys()->SetData(offsets, connectivity);
  surface_->Modified();
  actor_->SetVisibility(!empty && !animation_->triangles.empty());
}

bool AnimationView::ScanBounds(const Animation& animation, std::array<double, 6>& bounds) {
  bounds.fill(0.0);
  const std::vector<float>& p = animation.positions;
  const size_t expected = static_cast<size_t>(std::max(0, animation.frame_count)) *
                          static_cast<size_t>(std::max(0, animation.vertex_count)) * 3;
  if (p.size() != expected ||
      (!animation.frame_names.empty() &&
       animation.frame_names.size() != static_cast<size_t>(animation.frame_count))) {
    return false;
  }
  if (p.empty()) return true;
  std::array<float, 3> low, high;
  low.fill(std::numeric_limits<float>::infinity());
  high.fill(-std::numeric_limits<float>::infinity());
  bool finite = true;
  for (size_t i = 0; i < p.size(); i += 3) {
    for (int a = 0; a < 3; ++a) {
      const float v = p[i + a];
      finite &= std::isfinite(v);
      low[a] = std::min(low[a], v);
      high[a] = std::max(high[a], v);
    }
  }
  for (int a = 0; a < 3; ++a) {
    bounds[2 * a] = low[a];
    bounds[2 * a + 1] = high[a];
  }
  return finite;
}

void AnimationView::setFrame(int frame) {
  const int count = frameCount();
  const int clamped = count == 0 ? 0 : std::clamp(frame, 0, count - 1);
  if (clamped == frame_) return;
  frame_ = clamped;
  if (count > 0) {
    vtkPoints* points = surface_->GetPoints();
    auto* data = vtkFloatArray::SafeDownCast(points->GetData());
    const std::span<const float> source = animation_->frame(frame_);
    std::memcpy(data->GetPointer(0), source.data(), source.size_bytes());
    data->Modified();
    points->Modified();
    UpdateNormals();
  }
  UpdateOverlayPoints();
  requestRender();
}

// As vtkPolyDataNormals without splitting or re-orienting: each vertex normal is the sum of the
// unit normals of its triangles, normalised (so output vertex i stays input vertex i).
void AnimationView::UpdateNormals() {
  const std::span<const float> p = animation_->frame(frame_);
  float* n = normals_->GetPointer(0);
  std::fill(n, n + p.size(), 0.0f);
  for (const Triangle& t : animation_->triangles) {
    const float* a = &p[3 * static_cast<size_t>(t[0])];
    const float* b = &p[3 * static_cast<size_t>(t[1])];
    const float* c = &p[3 * static_cast<size_t>(t[2])];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double cross[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                       u[0] * v[1] - u[1] * v[0]};
    const double length =
        std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
    if (length == 0.0) continue;  // degenerate triangle: no direction
    for (int k = 0; k < 3; ++k) {
      float* target = n + 3 * static_cast<size_t>(t[k]);
      for (int axis = 0; axis < 3; ++axis) target[axis] += static_cast<float>(cross[axis] / length);
    }
  }
  for (size_t i = 0; i < p.size(); i += 3) {
    const float length = std::sqrt(n[i] * n[i] + n[i + 1] * n[i + 1] + n[i + 2] * n[i + 2]);
    if (length > 0.0f) {
      n[i] /= length;
      n[i + 1] /= length;
      n[i + 2] /= length;
    }
  }
  normals_->Modified();
}

Status AnimationView::setOverlayAnimation(std::shared_ptr<const Animation> other) {
  if (other != nullptr) {
    if (animation_ == nullptr) {
      return InvalidArgumentError("no animation shown; cannot set an overlay");
    }
    if (Status status = other->Validate(); !status.ok()) {
      return InvalidArgumentError("overlay animation is invalid: " + status.message());
    }
    if (other->vertex_count != animation_->vertex_count) {
      return InvalidArgumentError("overlay animation has " + std::to_string(other->vertex_count) +
                                  " vertices, the view's animation " +
                                  std::to_string(animation_->vertex_count));
    }
  }
  overlay_animation_ = std::move(other);
  // Without frames there are no positions: nothing to draw.
  const bool drawable = hasOverlay() && overlay_animation_->frame_count > 0;
  const vtkIdType vertices = drawable ? overlay_animation_->vertex_count : 0;
  overlay_mesh_->GetPoints()->SetNumberOfPoints(vertices);
  const auto edges = drawable ? UniqueEdges(overlay_animation_->triangles)
                              : std::vector<std::array<vtkIdType, 2>>{};
  vtkNew<vtkIdTypeArray> connectivity;
  vtkNew<vtkIdTypeArray> offsets;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(edges.size()) * 2);
  offsets->SetNumberOfValues(static_cast<vtkIdType>(edges.size()) + 1);
  for (size_t e = 0; e < edges.size(); ++e) {
    connectivity->SetValue(static_cast<vtkIdType>(2 * e), edges[e][0]);
    connectivity->SetValue(static_cast<vtkIdType>(2 * e + 1), edges[e][1]);
    offsets->SetValue(static_cast<vtkIdType>(e), static_cast<vtkIdType>(2 * e));
  }
  offsets->SetValue(static_cast<vtkIdType>(edges.size()), static_cast<vtkIdType>(2 * edges.size()));
  overlay_mesh_->GetLines()->SetData(offsets, connectivity);
  overlay_mesh_->Modified();
  displacement_lines_->GetPoints()->SetNumberOfPoints(2 * vertices);
  displacement_lines_->GetLines()->Reset();
  displacement_lines_->Modified();
  AttachOverlayActors();
  UpdateOverlayPoints();
  requestRender();
  return Status::Ok();
}

void AnimationView::setOverlayDisplacementLines(bool shown) {
  if (shown == displacement_lines_shown_) return;
  displacement_lines_shown_ = shown;
  AttachOverlayActors();
  UpdateDisplacementLines();
  requestRender();
}

Status AnimationView::setOverlayLineThreshold(double fraction) {
  if (!std::isfinite(fraction) || fraction < 0.0) {
    return InvalidArgumentError("overlay line threshold " + std::to_string(fraction) +
                                " is negative or not finite");
  }
  line_threshold_ = fraction;
  UpdateDisplacementLines();
  requestRender();
  return Status::Ok();
}

void AnimationView::AttachOverlayActors() {
  const bool edges = hasOverlay();
  const bool segments = edges && displacement_lines_shown_;
  if (edges != renderer()->HasViewProp(overlay_actor_)) {
    if (edges) {
      renderer()->AddActor(overlay_actor_);
    } else {
      renderer()->RemoveActor(overlay_actor_);
    }
  }
  if (segments != renderer()->HasViewProp(displacement_actor_)) {
    if (segments) {
      renderer()->AddActor(displacement_actor_);
    } else {
      renderer()->RemoveActor(displacement_actor_);
    }
  }
}

void AnimationView::UpdateOverlayPoints() {
  if (!hasOverlay() || overlay_animation_->frame_count == 0 || frameCount() == 0) return;
  const int frame = std::clamp(frame_, 0, overlay_animation_->frame_count - 1);
  CopyIntoPoints(overlay_mesh_->GetPoints(), 0, overlay_animation_->frame(frame));
  UpdateDisplacementLines();
}

void AnimationView::UpdateDisplacementLines() {
  if (!hasOverlay() || !displacement_lines_shown_ || overlay_animation_->frame_count == 0 ||
      frameCount() == 0) {
    return;
  }
  const vtkIdType vertices = animation_->vertex_count;
  const std::span<const float> mine = animation_->frame(frame_);
  const std::span<const float> theirs =
      overlay_animation_->frame(std::clamp(frame_, 0, overlay_animation_->frame_count - 1));
  vtkPoints* points = displacement_lines_->GetPoints();
  CopyIntoPoints(points, 0, mine);
  CopyIntoPoints(points, vertices, theirs);
  // Compare squared lengths: no square root per vertex.
  const double limit = line_threshold_ * diagonal_;
  const double limit_squared = limit * limit;
  // The same cell array is refilled in place (Reset keeps its storage).
  vtkCellArray* lines = displacement_lines_->GetLines();
  lines->Reset();
  for (vtkIdType v = 0; v < vertices; ++v) {
    double squared = 0;
    for (int a = 0; a < 3; ++a) {
      const double d = static_cast<double>(theirs[v * 3 + a]) - mine[v * 3 + a];
      squared += d * d;
    }
    if (squared > limit_squared) lines->InsertNextCell({v, vertices + v});
  }
  lines->Modified();
  displacement_lines_->Modified();
}

Status AnimationView::setPointScalars(std::span<const float> values, double min_value,
                                      double max_value) {
  if (animation_ == nullptr) return InvalidArgumentError("no animation shown; cannot set scalars");
  if (values.size() != static_cast<size_t>(animation_->vertex_count)) {
    return InvalidArgumentError("scalars hold " + std::to_string(values.size()) + " values for " +
                                std::to_string(animation_->vertex_count) + " vertices");
  }
  if (!std::isfinite(min_value) || !std::isfinite(max_value) || !(min_value < max_value)) {
    return InvalidArgumentError("scalar range [" + std::to_string(min_value) + ", " +
                                std::to_string(max_value) + "] is empty or not finite");
  }
  // Per-frame updates refill the existing array in place.
  vtkFloatArray* array =
      vtkFloatArray::SafeDownCast(surface_->GetPointData()->GetArray(kScalarsName));
  if (array == nullptr) {
    vtkNew<vtkFloatArray> added;
    added->SetName(kScalarsName);
    surface_->GetPointData()->AddArray(added);
    array = added;
  }
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  array->Modified();
  surface_->Modified();
  mapper_->SetScalarRange(min_value, max_value);
  mapper_->ScalarVisibilityOn();
  lookup_table_->SetTableRange(min_value, max_value);
  has_scalars_ = true;
  requestRender();
  return Status::Ok();
}

void AnimationView::clearPointScalars() {
  surface_->GetPointData()->RemoveArray(kScalarsName);
  surface_->Modified();
  mapper_->ScalarVisibilityOff();
  has_scalars_ = false;
  requestRender();
}

void ShareCamera(std::span<VtkViewWidget* const> views) {
  if (views.empty() || views[0] == nullptr) return;
  vtkCamera* camera = views[0]->camera();
  for (VtkViewWidget* view : views) {
    if (view != nullptr) view->setCamera(camera);
  }
}

void ResetCameraToAnimations(std::span<AnimationView* const> views) {
  std::array<double, 6> bounds = {1, -1, 1, -1, 1, -1};  // empty
  AnimationView* first = nullptr;
  for (AnimationView* view : views) {
    if (view == nullptr || view->frameCount() == 0) continue;
    const auto& b = view->animationBounds();
    if (first == nullptr) {
      bounds = b;
      first = view;
      continue;
    }
    for (int a = 0; a < 3; ++a) {
      bounds[2 * a] = std::min(bounds[2 * a], b[2 * a]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], b[2 * a + 1]);
    }
  }
  if (first == nullptr) return;
  first->renderer()->ResetCamera(bounds.data());
  for (AnimationView* view : views) {
    if (view == nullptr) continue;
    // Views with their own camera are fitted too.
    if (view->camera() != first->camera()) view->renderer()->ResetCamera(bounds.data());
    view->requestRender();
  }
}

}  // namespace famc::widgets
