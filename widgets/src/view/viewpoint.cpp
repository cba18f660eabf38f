#include "famc/widgets/viewpoint.h"

#include <vtkCamera.h>

namespace famc::widgets {

Viewpoint CaptureViewpoint(vtkCamera* camera) {
  Viewpoint viewpoint;
  camera->GetPosition(viewpoint.position.data());
  camera->GetFocalPoint(viewpoint.focal_point.data());
  camera->GetViewUp(viewpoint.view_up.data());
  viewpoint.view_angle = camera->GetViewAngle();
  viewpoint.parallel = camera->GetParallelProjection() != 0;
  viewpoint.parallel_scale = camera->GetParallelScale();
  return viewpoint;
}

void ApplyViewpoint(const Viewpoint& viewpoint, vtkCamera* camera) {
  camera->SetPosition(viewpoint.position.data());
  camera->SetFocalPoint(viewpoint.focal_point.data());
  camera->SetViewUp(viewpoint.view_up.data());
  camera->SetViewAngle(viewpoint.view_angle);
  camera->SetParallelProjection(viewpoint.parallel ? 1 : 0);
  camera->SetParallelScale(viewpoint.parallel_scale);
  camera->OrthogonalizeViewUp();
}

}  // namespace famc::widgets
