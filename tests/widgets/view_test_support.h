// Helpers of the QTest suites that work with AnimationView: a view fitted to an animation and
// the screen position of a vertex.
#pragma once

#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <QPoint>
#include <QtGlobal>
#include <array>
#include <memory>

#include "famc/widgets/animation_view.h"

namespace famc::testing {

// A new (not shown) view of `animation` with the camera fitted to it; logs a refused animation.
inline std::unique_ptr<widgets::AnimationView> MakeFittedView(
    std::shared_ptr<const Animation> animation) {
  auto view = std::make_unique<widgets::AnimationView>();
  const Status status = view->setAnimation(std::move(animation));
  if (!status.ok()) qWarning("%s", status.ToString().c_str());
  std::array<widgets::AnimationView*, 1> views = {view.get()};
  widgets::ResetCameraToAnimations(views);
  return view;
}

// The widget position (logical pixels, top-left origin) where `view` shows vertex `v` of its
// animation at its current frame.
inline QPoint ScreenPosition(widgets::AnimationView& view, int v) {
  const float* p = view.animation()->position(view.frame(), v);
  vtkRenderer* renderer = view.renderer();
  renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
  renderer->WorldToDisplay();
  double display[3];
  renderer->GetDisplayPoint(display);
  const int height = view.interactor()->GetSize()[1];
  const qreal ratio = view.devicePixelRatioF();
  return QPoint(qRound(display[0] / ratio), qRound((height - 1 - display[1]) / ratio));
}

}  // namespace famc::testing
