#include "famc/widgets/camera_framing.h"

#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkRenderer.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "famc/widgets/animation_view.h"

namespace famc::widgets {

namespace {

using Vec3 = std::array<double, 3>;

Vec3 Add(const Vec3& a, const Vec3& b, double scale = 1.0) {
  return {a[0] + scale * b[0], a[1] + scale * b[1], a[2] + scale * b[2]};
}
double Dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The camera's orthonormal basis: right, up, forward (towards the focal point).
struct Basis {
  Vec3 right, up, forward;
};

Basis CameraBasis(vtkCamera* camera) {
  camera->OrthogonalizeViewUp();
  Basis basis;
  camera->GetDirectionOfProjection(basis.forward.data());
  camera->GetViewUp(basis.up.data());
  vtkMath::Cross(basis.forward.data(), basis.up.data(), basis.right.data());
  vtkMath::Normalize(basis.right.data());
  return basis;
}

// The mean of the points of all `frames` (xyz triples); the origin without points.
Vec3 Centroid(std::span<const std::span<const float>> frames) {
  Vec3 sum = {0, 0, 0};
  size_t points = 0;
  for (std::span<const float> xyz : frames) {
    for (size_t i = 0; i + 2 < xyz.size(); i += 3, ++points)
      sum = Add(sum, Vec3{xyz[i], xyz[i + 1], xyz[i + 2]});
  }
  for (double& c : sum) c /= static_cast<double>(std::max<size_t>(points, 1));
  return sum;
}

// The positions the framing must fit, each as one xyz triple.
struct Shown {
  std::vector<std::span<const float>> frames;
  double aspect = std::numeric_limits<double>::infinity();  // narrowest width / height
};

Shown CollectShown(std::span<AnimationView* const> views) {
  Shown shown;
  for (AnimationView* view : views) {
    if (view == nullptr || view->frameCount() == 0 || view->animation()->vertex_count == 0) {
      continue;
    }
    if (view->window() != nullptr && view->window()->isVisible() &&
        !view->isVisibleTo(view->window())) {
      continue;
    }
    shown.frames.push_back(view->animation()->frame(view->frame()));
    if (view->width() > 0 && view->height() > 0) {
      shown.aspect = std::min(shown.aspect, static_cast<double>(view->width()) / view->height());
    }
  }
  if (!std::isfinite(shown.aspect)) shown.aspect = 1.0;
  return shown;
}

// Moves `focal` sideways so that the silhouette seen from `distance` along `basis` is centred,
// then returns the distance at which it fills `fill` of the view (perspective, vertical
// half-angle tangent `tan_v`), or, for a parallel camera, the parallel scale.
double FitOnce(const Shown& shown, const Basis& basis, double distance, double tan_v,
               double aspect, double fill, bool parallel, Vec3& focal) {
  double x_low = std::numeric_limits<double>::max(), x_high = -x_low;
  double y_low = x_low, y_high = -x_low;
  for (std::span<const float> xyz : shown.frames) {
    for (size_t i = 0; i + 2 < xyz.size(); i += 3) {
      const Vec3 d = {xyz[i] - focal[0], xyz[i + 1] - focal[1], xyz[i + 2] - focal[2]};
      // Perspective: offsets projected onto the focal plane (scaled by distance / depth).
      const double depth = parallel ? distance : std::max(1e-9, distance + Dot(basis.forward, d));
      const double x = Dot(basis.right, d) * distance / depth;
      const double y = Dot(basis.up, d) * distance / depth;
      x_low = std::min(x_low, x), x_high = std::max(x_high, x);
      y_low = std::min(y_low, y), y_high = std::max(y_high, y);
    }
  }
  focal = Add(Add(focal, basis.right, (x_low + x_high) / 2), basis.up, (y_low + y_high) / 2);
  const double half_width = (x_high - x_low) / 2, half_height = (y_high - y_low) / 2;
  if (parallel) return std::max(half_height, half_width / aspect) / fill;
  // Each vertex at depth z towards the camera needs |x| <= (D - z) tan_h fill.
  const double tan_h = tan_v * aspect;
  double needed = 0, nearest = -std::numeric_limits<double>::max();
  for (std::span<const float> xyz : shown.frames) {
    for (size_t i = 0; i + 2 < xyz.size(); i += 3) {
      const Vec3 d = {xyz[i] - focal[0], xyz[i + 1] - focal[1], xyz[i + 2] - focal[2]};
      const double towards = -Dot(basis.forward, d);
      const double x = std::abs(Dot(basis.right, d)), y = std::abs(Dot(basis.up, d));
      needed = std::max({needed, towards + x / (tan_h * fill), towards + y / (tan_v * fill)});
      nearest = std::max(nearest, towards);
    }
  }
  const double size = std::max({half_width, half_height, 1e-9});
  return std::max(needed, nearest + 0.05 * size);
}

}  // namespace

std::array<double, 3> FrameCentroid(const Animation& animation, int frame) {
  if (animation.frame_count == 0 || animation.vertex_count == 0) return {0, 0, 0};
  const std::span<const float> xyz =
      animation.frame(std::clamp(frame, 0, animation.frame_count - 1));
  return Centroid({&xyz, 1});
}

void TranslateCamera(vtkCamera* camera, const std::array<double, 3>& delta) {
  const Vec3 position = Add(Vec3{camera->GetPosition()[0], camera->GetPosition()[1],
                                 camera->GetPosition()[2]},
                            delta);
  const Vec3 focal = Add(Vec3{camera->GetFocalPoint()[0], camera->GetFocalPoint()[1],
                              camera->GetFocalPoint()[2]},
                         delta);
  camera->SetPosition(position.data());
  camera->SetFocalPoint(focal.data());
}

void OrientCameraToAnimation(vtkCamera* camera, const Animation& animation) {
  if (animation.frame_count == 0 || animation.vertex_count == 0) return;
  std::array<float, 3> low, high;
  low.fill(std::numeric_limits<float>::max());
  high.fill(std::numeric_limits<float>::lowest());
  const std::span<const float> xyz = animation.frame(0);
  for (size_t i = 0; i + 2 < xyz.size(); i += 3) {
    for (int a = 0; a < 3; ++a) {
      low[a] = std::min(low[a], xyz[i + a]);
      high[a] = std::max(high[a], xyz[i + a]);
    }
  }
  const Vec3 centre = FrameCentroid(animation, 0);
  const double distance = std::max(camera->GetDistance(), 1e-6);
  // Look along the thinner horizontal axis: the model shows its widest side.
  const bool along_x = high[0] - low[0] <= high[2] - low[2];
  const Vec3 towards_camera = along_x ? Vec3{1, 0, 0} : Vec3{0, 0, 1};
  camera->SetFocalPoint(centre.data());
  camera->SetPosition(Add(centre, towards_camera, distance).data());
  camera->SetViewUp(0, 1, 0);
  camera->Azimuth(20);
  camera->Elevation(15);
  camera->OrthogonalizeViewUp();
}

void ZoomCameraOn(std::span<AnimationView* const> views, const std::array<double, 3>& point,
                  double magnification) {
  AnimationView* first = nullptr;
  for (AnimationView* view : views) {
    if (view != nullptr && first == nullptr) first = view;
  }
  if (first == nullptr || !(magnification > 0)) return;
  vtkCamera* camera = first->camera();
  Vec3 forward;
  camera->GetDirectionOfProjection(forward.data());
  if (camera->GetParallelProjection()) {
    camera->SetParallelScale(camera->GetParallelScale() / magnification);
  }
  const double distance = camera->GetParallelProjection()
                              ? camera->GetDistance()
                              : camera->GetDistance() / magnification;
  camera->SetFocalPoint(point.data());
  camera->SetPosition(Add(point, forward, -distance).data());
  for (AnimationView* view : views) {
    if (view == nullptr) continue;
    view->renderer()->ResetCameraClippingRange();
    view->requestRender();
  }
}

bool FrameViewsOnCurrentFrame(std::span<AnimationView* const> views, double fill) {
  const Shown shown = CollectShown(views);
  if (shown.frames.empty()) return false;
  AnimationView* first = nullptr;
  for (AnimationView* view : views) {
    if (view != nullptr) {
      first = view;
      break;
    }
  }
  vtkCamera* camera = first->camera();
  fill = std::clamp(fill, 0.05, 1.0);
  const Basis basis = CameraBasis(camera);
  // Start from the shown points' centroid: from a camera left far away (a fixed camera on a
  // travelling model) the perspective projection of the first pass would be meaningless.
  Vec3 focal = Centroid(shown.frames);
  const bool parallel = camera->GetParallelProjection() != 0;
  const double tan_v = std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2);
  double distance = camera->GetDistance();
  // Twice: the first pass centres from the current viewpoint, the second from the fitted one.
  for (int pass = 0; pass < 2; ++pass) {
    const double fitted =
        FitOnce(shown, basis, distance, tan_v, shown.aspect, fill, parallel, focal);
    if (parallel) {
      camera->SetParallelScale(fitted);
    } else {
      distance = fitted;
    }
  }
  camera->SetFocalPoint(focal.data());
  camera->SetPosition(Add(focal, basis.forward, -distance).data());
  for (AnimationView* view : views) {
    if (view == nullptr) continue;
    view->renderer()->ResetCameraClippingRange();
    view->requestRender();
  }
  return true;
}

}  // namespace famc::widgets
