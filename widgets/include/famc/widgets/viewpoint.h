// famc/widgets/viewpoint.h: a Viewpoint (famc/widgets/core/viewpoint.h) taken from or put on a
// vtkCamera. GUI thread only (the camera belongs to the views).
#pragma once

#include "famc/widgets/core/viewpoint.h"

class vtkCamera;

namespace famc::widgets {

// The pose of `camera` (not null).
Viewpoint CaptureViewpoint(vtkCamera* camera);
// Moves `camera` (not null) to `viewpoint`; emits the camera's Modified (views re-render).
void ApplyViewpoint(const Viewpoint& viewpoint, vtkCamera* camera);

}  // namespace famc::widgets
