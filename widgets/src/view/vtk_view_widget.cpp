#include "famc/widgets/vtk_view_widget.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <QCoreApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <QWindow>
#include <algorithm>

#include "view/key_translation.h"

namespace famc::widgets {

// The native window a view renders into. It paints through its owner on exposure and on update
// requests, and hands its pointer input to the owner widget.
class VtkRenderSurface : public QWindow {
 public:
  explicit VtkRenderSurface(VtkViewWidget* owner) : owner_(owner) {
    setSurfaceType(QSurface::OpenGLSurface);
    setFormat(QSurfaceFormat::defaultFormat());
    // Keys stay with the widget hierarchy (focus, shortcuts); the view widget takes focus on a
    // click instead.
    setFlag(Qt::WindowDoesNotAcceptFocus);
  }

 protected:
  void exposeEvent(QExposeEvent*) override {
    if (isExposed()) owner_->PaintSurface();
  }

  bool event(QEvent* event) override {
    switch (event->type()) {
      case QEvent::UpdateRequest:
        owner_->PaintSurface();
        return true;
      case QEvent::MouseButtonPress:
        if (owner_->focusPolicy() & Qt::ClickFocus) owner_->setFocus(Qt::MouseFocusReason);
        [[fallthrough]];
      case QEvent::MouseButtonRelease:
      case QEvent::MouseButtonDblClick:
      case QEvent::MouseMove:
      case QEvent::Wheel:
      case QEvent::Enter:
      case QEvent::Leave:
        QCoreApplication::sendEvent(owner_, event);
        return true;
      default:
        return QWindow::event(event);
    }
  }

 private:
  VtkViewWidget* owner_;
};

VtkViewWidget::VtkViewWidget(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(64, 64);

  context_ = new QOpenGLContext(this);
  context_->setFormat(QSurfaceFormat::defaultFormat());
  context_->create();
  offscreen_ = new QOffscreenSurface(nullptr, this);
  offscreen_->setFormat(context_->format());
  offscreen_->create();
  surface_ = new VtkRenderSurface(this);
  QWidget* container = QWidget::createWindowContainer(surface_, this);
  container->setFocusPolicy(Qt::NoFocus);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(container);

  render_window_->SetOwnContext(0);
  render_window_->SetReadyForRendering(false);
  render_window_->SetFrameBlitModeToNoBlit();
  render_window_->SetMultiSamples(0);
  render_window_->AddRenderer(renderer_);
  render_window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, this,
                              &VtkViewWidget::OnRenderWindowEvent);
  render_window_->AddObserver(vtkCommand::WindowIsCurrentEvent, this,
                              &VtkViewWidget::OnRenderWindowEvent);
  render_window_->AddObserver(vtkCommand::WindowFrameEvent, this,
                              &VtkViewWidget::OnRenderWindowEvent);

  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor_->SetInteractorStyle(style);
  interactor_->SetRenderWindow(render_window_);
  // The interactor must not render by itself: its Render() becomes a repaint request.
  interactor_->EnableRenderOff();
  interactor_->AddObserver(vtkCommand::RenderEvent, this, &VtkViewWidget::OnInteractorRender);
  interactor_->Initialize();

  ObserveCamera(renderer_->GetActiveCamera());
}

VtkViewWidget::~VtkViewWidget() {
  ObserveCamera(nullptr);
  ReleaseVtkGraphics();
}

vtkRenderer* VtkViewWidget::renderer() const { return renderer_; }
vtkGenericOpenGLRenderWindow* VtkViewWidget::renderWindow() const { return render_window_; }
vtkGenericRenderWindowInteractor* VtkViewWidget::interactor() const { return interactor_; }
vtkCamera* VtkViewWidget::camera() const { return renderer_->GetActiveCamera(); }

void VtkViewWidget::setCamera(vtkCamera* camera) {
  if (camera == nullptr || camera == renderer_->GetActiveCamera()) return;
  renderer_->SetActiveCamera(camera);
  ObserveCamera(camera);
  requestRender();
}

void VtkViewWidget::resetCamera() {
  renderer_->ResetCamera();
  requestRender();
}

void VtkViewWidget::requestRender() { surface_->requestUpdate(); }

QSize VtkViewWidget::DeviceSize() const {
  const qreal ratio = devicePixelRatioF();
  return {std::max(1, qRound(width() * ratio)), std::max(1, qRound(height() * ratio))};
}

QImage VtkViewWidget::screenshot(int scale) {
  if ((scale != 1 && scale != 2 && scale != 4) || in_paint_ || !MakeCurrent()) return {};
  in_paint_ = true;
  const QSize size = DeviceSize() * scale;
  RenderVtk(size);
  // Bottom-up rows from VTK's display framebuffer (the front buffer of its pair).
  vtkNew<vtkUnsignedCharArray> pixels;
  render_window_->SetReadyForRendering(true);  // VTK reads pixels only then
  const bool read = render_window_->GetRGBACharPixelData(0, 0, size.width() - 1, size.height() - 1,
                                                         /*front=*/1, pixels,
                                                         /*right=*/0) != 0 &&
                    pixels->GetNumberOfValues() == 4 * vtkIdType{size.width()} * size.height();
  render_window_->SetReadyForRendering(false);
  QImage image;
  if (read) {
    image = QImage(pixels->GetPointer(0), size.width(), size.height(), 4 * size.width(),
                   QImage::Format_RGBA8888)
                .copy();
  }
  render_window_->GetState()->Pop();
  in_paint_ = false;
  if (scale != 1) {  // back at the widget's size, which event positions are flipped by
    interactor_->UpdateSize(DeviceSize().width(), DeviceSize().height());
    requestRender();
  }
  if (image.isNull()) return {};
  image = image.mirrored(false, true);
  for (int y = 0; y < image.height(); ++y) {
    uchar* row = image.scanLine(y);
    for (int x = 0; x < image.width(); ++x) row[4 * x + 3] = 255;
  }
  return image;
}

void VtkViewWidget::ObserveCamera(vtkCamera* camera) {
  if (observed_camera_ != nullptr) observed_camera_->RemoveObserver(camera_observer_);
  observed_camera_ = camera;
  camera_observer_ = 0;
  if (camera != nullptr) {
    camera_observer_ =
        camera->AddObserver(vtkCommand::ModifiedEvent, this, &VtkViewWidget::OnCameraModified);
  }
}

void VtkViewWidget::OnCameraModified(vtkObject*, unsigned long, void*) {
  // A camera change made by our own render (none expected) must not schedule another paint.
  if (!in_paint_) requestRender();
}

void VtkViewWidget::OnInteractorRender(vtkObject*, unsigned long, void*) {
  if (!in_paint_) requestRender();
}

void VtkViewWidget::OnRenderWindowEvent(vtkObject*, unsigned long event_id, void* call_data) {
  switch (event_id) {
    case vtkCommand::WindowMakeCurrentEvent:
      // VTK asks for this many times per render: only switch when another context is current.
      if (QOpenGLContext::currentContext() != context_) (void)MakeCurrent();
      break;
    case vtkCommand::WindowIsCurrentEvent:
      *static_cast<bool*>(call_data) = QOpenGLContext::currentContext() == context_;
      break;
    case vtkCommand::WindowFrameEvent:
      // VTK finished a frame into its display framebuffer; PaintSurface() blits it. A frame made
      // outside a paint cannot happen (ReadyForRendering is false there).
      break;
    default:
      break;
  }
}

bool VtkViewWidget::MakeCurrent() {
  if (!context_->isValid()) return false;
  const bool on_window = surface_->handle() != nullptr && surface_->isExposed();
  if (!context_->makeCurrent(on_window ? static_cast<QSurface*>(surface_) : offscreen_)) {
    return false;
  }
  if (!gl_initialized_) {
    render_window_->GetState()->Reset();
    render_window_->GetState()->vtkglDepthFunc(GL_LEQUAL);
    render_window_->SetReadyForRendering(true);
    render_window_->OpenGLInitContext();
    render_window_->SetReadyForRendering(false);
    gl_initialized_ = true;
  }
  return true;
}

void VtkViewWidget::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // UpdateSize resizes the render window too (SetSize).
  const QSize size = DeviceSize();
  interactor_->UpdateSize(size.width(), size.height());
  render_window_->SetDPI(qRound(72 * devicePixelRatioF()));
  // X11 sends no expose when a native window shrinks: without a render the surface would keep
  // the larger, stale image (the model looks zoomed and cut until the next frame).
  requestRender();
}

// Leaves VTK's state pushed: the caller pops it once done with VTK's framebuffers.
void VtkViewWidget::RenderVtk(QSize size) {
  const int* current = render_window_->GetSize();
  if (current[0] != size.width() || current[1] != size.height()) {
    interactor_->UpdateSize(size.width(), size.height());
  }
  // Other GL users may have changed state behind VTK's cache: re-read it.
  vtkOpenGLState* state = render_window_->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);
  render_window_->SetReadyForRendering(true);
  render_window_->Render();
  render_window_->SetReadyForRendering(false);
  // A render may have made another context current (e.g. a progress update).
  if (QOpenGLContext::currentContext() != context_) (void)MakeCurrent();
}

void VtkViewWidget::PaintSurface() {
  if (in_paint_ || surface_->handle() == nullptr || !surface_->isExposed()) return;
  if (!MakeCurrent()) return;
  in_paint_ = true;
  const qreal ratio = surface_->devicePixelRatio();
  const QSize size(std::max(1, qRound(surface_->width() * ratio)),
                   std::max(1, qRound(surface_->height() * ratio)));
  RenderVtk(size);
  ++render_count_;
  BlitToWindow(size);
  render_window_->GetState()->Pop();
  context_->swapBuffers(surface_);
  in_paint_ = false;
  emit frameSwapped();
}

void VtkViewWidget::BlitToWindow(QSize size) {
  QOpenGLExtraFunctions* gl = context_->extraFunctions();
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, context_->defaultFramebufferObject());
  const GLenum back = GL_BACK_LEFT;
  gl->glDrawBuffers(1, &back);
  const GLboolean scissor = gl->glIsEnabled(GL_SCISSOR_TEST);
  if (scissor) {
    render_window_->GetState()->vtkglDisable(GL_SCISSOR_TEST);
    gl->glDisable(GL_SCISSOR_TEST);
  }
  const int* source_size = render_window_->GetRenderFramebuffer()->GetLastSize();
  render_window_->BlitDisplayFramebuffer(0, 0, 0, source_size[0], source_size[1], 0, 0,
                                         size.width(), size.height(), GL_COLOR_BUFFER_BIT,
                                         GL_NEAREST);

  // Opaque alpha: write only the alpha channel (a compositor would blend the view otherwise).
  GLboolean mask[4];
  gl->glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  GLfloat clear[4];
  gl->glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  gl->glViewport(0, 0, size.width(), size.height());
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(mask[0], mask[1], mask[2], mask[3]);
  gl->glClearColor(clear[0], clear[1], clear[2], clear[3]);
  if (scissor) {
    render_window_->GetState()->vtkglEnable(GL_SCISSOR_TEST);
    gl->glEnable(GL_SCISSOR_TEST);
  }
}

void VtkViewWidget::ReleaseVtkGraphics() {
  if (!gl_initialized_ || !MakeCurrent()) return;
  gl_initialized_ = false;
  render_window_->GetState()->Reset();
  render_window_->GetState()->ResetFramebufferBindings();
  render_window_->Finalize();
  context_->doneCurrent();
}

void VtkViewWidget::SetInteractorPosition(const QPointF& position,
                                          Qt::KeyboardModifiers modifiers) {
  const qreal ratio = devicePixelRatioF();
  interactor_->SetEventInformationFlipY(qRound(position.x() * ratio), qRound(position.y() * ratio),
                                        (modifiers & Qt::ControlModifier) ? 1 : 0,
                                        (modifiers & Qt::ShiftModifier) ? 1 : 0);
  interactor_->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

void VtkViewWidget::mousePressEvent(QMouseEvent* event) {
  SetInteractorPosition(event->position(), event->modifiers());
  interactor_->SetRepeatCount(0);
  switch (event->button()) {
    case Qt::LeftButton:
      interactor_->LeftButtonPressEvent();
      break;
    case Qt::MiddleButton:
      interactor_->MiddleButtonPressEvent();
      break;
    case Qt::RightButton:
      interactor_->RightButtonPressEvent();
      break;
    default:
      return;
  }
  event->accept();
}

void VtkViewWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  SetInteractorPosition(event->position(), event->modifiers());
  interactor_->SetRepeatCount(1);
  if (event->button() == Qt::LeftButton) interactor_->LeftButtonPressEvent();
  event->accept();
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* event) {
  SetInteractorPosition(event->position(), event->modifiers());
  switch (event->button()) {
    case Qt::LeftButton:
      interactor_->LeftButtonReleaseEvent();
      break;
    case Qt::MiddleButton:
      interactor_->MiddleButtonReleaseEvent();
      break;
    case Qt::RightButton:
      interactor_->RightButtonReleaseEvent();
      break;
    default:
      return;
  }
  event->accept();
}

void VtkViewWidget::mouseMoveEvent(QMouseEvent* event) {
  SetInteractorPosition(event->position(), event->modifiers());
  interactor_->MouseMoveEvent();
  event->accept();
}

void VtkViewWidget::wheelEvent(QWheelEvent* event) {
  SetInteractorPosition(event->position(), event->modifiers());
  const QPoint delta = event->angleDelta();
  if (delta.y() > 0) {
    interactor_->MouseWheelForwardEvent();
  } else if (delta.y() < 0) {
    interactor_->MouseWheelBackwardEvent();
  } else if (delta.x() > 0) {
    interactor_->MouseWheelRightEvent();
  } else if (delta.x() < 0) {
    interactor_->MouseWheelLeftEvent();
  }
  event->accept();
}

void VtkViewWidget::keyPressEvent(QKeyEvent* event) {
  const KeyInfo key = TranslateKey(*event);
  const QPointF cursor = mapFromGlobal(QCursor::pos());
  SetInteractorPosition(cursor, event->modifiers());
  interactor_->SetKeyEventInformation((event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                      (event->modifiers() & Qt::ShiftModifier) ? 1 : 0, key.ascii,
                                      event->isAutoRepeat() ? 1 : 0,
                                      key.keysym.empty() ? nullptr : key.keysym.c_str());
  interactor_->KeyPressEvent();
  if (key.ascii != 0) interactor_->CharEvent();
  event->accept();
}

void VtkViewWidget::keyReleaseEvent(QKeyEvent* event) {
  const KeyInfo key = TranslateKey(*event);
  interactor_->SetKeyEventInformation((event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                      (event->modifiers() & Qt::ShiftModifier) ? 1 : 0, key.ascii,
                                      0, key.keysym.empty() ? nullptr : key.keysym.c_str());
  interactor_->KeyReleaseEvent();
  event->accept();
}

void VtkViewWidget::enterEvent(QEnterEvent* event) {
  SetInteractorPosition(event->position(), Qt::NoModifier);
  interactor_->EnterEvent();
}

void VtkViewWidget::leaveEvent(QEvent*) { interactor_->LeaveEvent(); }

}  // namespace famc::widgets
