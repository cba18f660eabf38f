// famc/widgets/vtk_view_widget.h: the Qt6 <-> VTK bridge.
//
// Debian's VTK 9.1 Qt module is built for Qt5, so this small QOpenGLWidget hosts a
// vtkGenericOpenGLRenderWindow itself. VTK renders into its own framebuffers inside paintGL();
// the widget then blits VTK's display framebuffer into defaultFramebufferObject() and clears
// alpha to 1 (Mesa would otherwise blend the view with what lies behind it).
//
// Rendering is on demand: nothing renders until Qt repaints the widget. requestRender(), a
// Modified() of the active camera (shared cameras re-render every view that uses them) and any
// interactor Render() schedule one repaint (QWidget::update(), coalesced by Qt). Calling the
// render window's Render() directly outside paintGL() does nothing; call requestRender().
//
// Mouse, wheel and key events go to a vtkGenericRenderWindowInteractor with a trackball-camera
// style; positions are in device pixels (scaled by devicePixelRatio) with y flipped to VTK's
// bottom-up convention.
//
// Requires QSurfaceFormat's default set by famc::widgets::SetDefaultSurfaceFormat() before the
// QApplication exists, and an X server (QT_QPA_PLATFORM=offscreen cannot host QOpenGLWidget).
// GUI thread only.
#pragma once

#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <QImage>
#include <QOpenGLWidget>

class vtkCamera;
class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;
class vtkRenderer;

namespace famc::widgets {

class VtkViewWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkViewWidget(QWidget* parent = nullptr);
  ~VtkViewWidget() override;

  // The widget owns these; the pointers stay valid for the widget's lifetime.
  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;

  // The renderer's active camera.
  vtkCamera* camera() const;
  // Makes `camera` (reference counted, shared) the active camera and re-renders on its changes.
  // Two views given the same camera stay linked: moving one re-renders the other.
  void setCamera(vtkCamera* camera);

  // Fits the camera to the visible props (vtkRenderer::ResetCamera) and re-renders.
  void resetCamera();

  // Schedules one repaint (coalesced); returns immediately.
  void requestRender();

  // Renders now and returns the widget's framebuffer as an RGBA image in device pixels (alpha is
  // 255 everywhere). The widget must be visible or have been shown once.
  QImage screenshot();

  // Number of VTK renders done so far (diagnostics and tests).
  int renderCount() const { return render_count_; }

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void OnRenderWindowEvent(vtkObject* caller, unsigned long event_id, void* call_data);
  void OnCameraModified(vtkObject* caller, unsigned long event_id, void* call_data);
  void OnInteractorRender(vtkObject* caller, unsigned long event_id, void* call_data);
  void ObserveCamera(vtkCamera* camera);
  void BlitToWidgetFramebuffer();
  void ReleaseVtkGraphics();
  // Sets the interactor's event position (device pixels, y flipped) and modifier keys.
  void SetInteractorPosition(const QPointF& position, Qt::KeyboardModifiers modifiers);

  vtkNew<vtkGenericOpenGLRenderWindow> render_window_;
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkCamera> observed_camera_;
  unsigned long camera_observer_ = 0;
  bool in_paint_ = false;
  bool gl_initialized_ = false;
  int render_count_ = 0;
};

}  // namespace famc::widgets
