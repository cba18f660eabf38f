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
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace famc::widgets {
namespace {

constexpr const char* kScalarsName = "famc_scalars";

}  // namespace

AnimationView::AnimationView(QWidget* parent) : VtkViewWidget(parent) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  surface_->SetPoints(points);
  surface_->SetPolys(vtkNew<vtkCellArray>());

  // Smooth vertex normals, recomputed when the points change; no splitting or re-orienting, so
  // output vertex i stays input vertex i (scalars line up).
  normals_->SetInputData(surface_);
  normals_->SplittingOff();
  normals_->ConsistencyOff();
  normals_->AutoOrientNormalsOff();
  normals_->ComputeCellNormalsOff();
  normals_->ComputePointNormalsOn();

  lookup_table_->SetHueRange(0.667, 0.0);
  lookup_table_->SetNumberOfTableValues(256);
  lookup_table_->Build();

  mapper_->SetInputConnection(normals_->GetOutputPort());
  mapper_->SetLookupTable(lookup_table_);
  mapper_->SetScalarModeToUsePointFieldData();
  mapper_->SelectColorArray(kScalarsName);
  mapper_->ScalarVisibilityOff();
  mapper_->InterpolateScalarsBeforeMappingOn();

  actor_->SetMapper(mapper_);
  vtkProperty* property = actor_->GetProperty();
  property->SetColor(0.85, 0.82, 0.74);
  property->SetAmbient(0.12);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.25);
  property->SetSpecularPower(30.0);
  actor_->VisibilityOff();

  scalar_bar_->SetLookupTable(lookup_table_);
  scalar_bar_->SetNumberOfLabels(5);
  scalar_bar_->SetMaximumWidthInPixels(90);
  scalar_bar_->SetPosition(0.86, 0.1);
  scalar_bar_->SetWidth(0.12);
  scalar_bar_->SetHeight(0.8);
  scalar_bar_->GetTitleTextProperty()->SetFontSize(12);
  scalar_bar_->VisibilityOff();

  renderer()->SetBackground(kViewBackground[0], kViewBackground[1], kViewBackground[2]);
  renderer()->AddActor(actor_);
  renderer()->AddViewProp(scalar_bar_);
}

AnimationView::~AnimationView() = default;

vtkLookupTable* AnimationView::lookupTable() const { return lookup_table_; }
vtkScalarBarActor* AnimationView::scalarBar() const { return scalar_bar_; }
vtkActor* AnimationView::surfaceActor() const { return actor_; }
vtkPolyDataMapper* AnimationView::surfaceMapper() const { return mapper_; }
vtkPolyData* AnimationView::surface() const { return surface_; }

int AnimationView::frameCount() const { return animation_ ? animation_->frame_count : 0; }

Status AnimationView::setAnimation(std::shared_ptr<const Animation> animation) {
  Status status;
  if (animation != nullptr) {
    status = animation->Validate();
    if (!status.ok()) animation = nullptr;
  }
  const int old_vertices = animation_ ? animation_->vertex_count : -1;
  animation_ = std::move(animation);
  if (animation_ == nullptr || animation_->vertex_count != old_vertices) clearPointScalars();
  UploadConnectivity();
  ComputeBounds();
  frame_ = -1;
  setFrame(0);
  return status;
}

void AnimationView::UploadConnectivity() {
  const bool empty = animation_ == nullptr || animation_->frame_count == 0;
  const vtkIdType vertices = empty ? 0 : animation_->vertex_count;
  surface_->GetPoints()->SetNumberOfPoints(vertices);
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

void AnimationView::ComputeBounds() {
  bounds_.fill(0.0);
  if (animation_ == nullptr || animation_->positions.empty()) return;
  std::array<float, 3> low, high;
  low.fill(std::numeric_limits<float>::max());
  high.fill(std::numeric_limits<float>::lowest());
  const std::vector<float>& p = animation_->positions;
  for (size_t i = 0; i < p.size(); i += 3) {
    for (int a = 0; a < 3; ++a) {
      low[a] = std::min(low[a], p[i + a]);
      high[a] = std::max(high[a], p[i + a]);
    }
  }
  for (int a = 0; a < 3; ++a) {
    bounds_[2 * a] = low[a];
    bounds_[2 * a + 1] = high[a];
  }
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
  }
  requestRender();
}

Status AnimationView::setPointScalars(std::span<const float> values, double min_value,
                                      double max_value, const QString& title) {
  if (animation_ == nullptr) return InvalidArgumentError("no animation shown; cannot set scalars");
  if (values.size() != static_cast<size_t>(animation_->vertex_count)) {
    return InvalidArgumentError("scalars hold " + std::to_string(values.size()) + " values for " +
                                std::to_string(animation_->vertex_count) + " vertices");
  }
  if (!std::isfinite(min_value) || !std::isfinite(max_value) || !(min_value < max_value)) {
    return InvalidArgumentError("scalar range [" + std::to_string(min_value) + ", " +
                                std::to_string(max_value) + "] is empty or not finite");
  }
  vtkNew<vtkFloatArray> array;
  array->SetName(kScalarsName);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  surface_->GetPointData()->AddArray(array);
  surface_->Modified();
  mapper_->SetScalarRange(min_value, max_value);
  mapper_->ScalarVisibilityOn();
  lookup_table_->SetTableRange(min_value, max_value);
  scalar_bar_->SetTitle(title.toStdString().c_str());
  scalar_bar_->VisibilityOn();
  has_scalars_ = true;
  requestRender();
  return Status::Ok();
}

void AnimationView::clearPointScalars() {
  surface_->GetPointData()->RemoveArray(kScalarsName);
  surface_->Modified();
  mapper_->ScalarVisibilityOff();
  scalar_bar_->VisibilityOff();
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
