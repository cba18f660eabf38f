// famc/widgets/core/viewpoint.h: a camera pose that can be saved, restored and recorded (no VTK;
// famc/widgets/viewpoint.h captures and applies it on a vtkCamera).
//
// Positions are in the animation's units (world coordinates), the view angle in degrees. The
// text form is a small JSON object, used by the inspector's View > Save / Restore Viewpoint
// (stored with QSettings) and readable by users. Pure value type; thread-safe.
#pragma once

#include <QString>
#include <array>

#include "famc/status.h"

namespace famc::widgets {

struct Viewpoint {
  std::array<double, 3> position{0, 0, 1};
  std::array<double, 3> focal_point{0, 0, 0};
  std::array<double, 3> view_up{0, 1, 0};
  double view_angle = 30;     // degrees (perspective projection)
  bool parallel = false;      // parallel (orthographic) projection
  double parallel_scale = 1;  // half the view height in world units (parallel projection)

  bool operator==(const Viewpoint&) const = default;
};

QString ViewpointToJson(const Viewpoint& viewpoint);
// InvalidArgument naming the field when the text is not such an object, a vector is not three
// finite numbers, the position equals the focal point or the up vector is zero.
StatusOr<Viewpoint> ViewpointFromJson(const QString& text);

}  // namespace famc::widgets
