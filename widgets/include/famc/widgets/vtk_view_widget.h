// famc/widgets/vtk_view_widget.h: the Qt6 <-> VTK bridge.
//
// Debian's VTK 9.1 Qt module is built for Qt5, so this small widget hosts a
// vtkGenericOpenGLRenderWindow itself. The widget holds a native child window (an OpenGL QWindow
// in a window container) with its own GL context. VTK renders into its own framebuffers; the
// widget blits VTK's display framebuffer into the window's back buffer, clears alpha to 1 and
// swaps. A native window, not a QOpenGLWidget, because a QOpenGLWidget makes Qt compose the
// whole top-level window through OpenGL at every repaint of any widget in it, which on a
// software renderer costs more than the view's own render.
//
// Rendering is on demand: nothing renders until the window is exposed or asks for an update.
// requestRender(), a Modified() of the active camera (shared cameras re-render every view that
// uses them) and any interactor Render() schedule one repaint (QWindow::requestUpdate(),
// coalesced). Calling the render window's Render() directly outside a paint does nothing; call
// requestRender(). screenshot() renders into VTK's framebuffers at any size, shown or not.
//
// Mouse, wheel, enter and leave events of the native window are forwarded to this widget (so
// event filters on it see them); keys reach it through normal widget focus (the native window
// takes no focus, so the window's shortcuts keep working). They drive a
// vtkGenericRenderWindowInteractor with a trackball-camera style; positions are in device pixels
// (scaled by devicePixelRatio) with y flipped to VTK's bottom-up convention.
//
// Requires QSurfaceFormat's default set by famc::widgets::SetDefaultSurfaceFormat() before the
// QApplication exists, and an X server (QT_QPA_PLATFORM=offscreen has no native windows). GUI
// thread only.
#pragma once

#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <QImage>
#include <QWidget>

class vtkCamera;
class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;
class vtkRenderer;
class QOffscreenSurface;
class QOpenGLContext;

namespace famc::widgets {

class VtkRenderSurface;

class VtkViewWidget : public QWidget {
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

  // Renders now, at `scale` (1, 2 or 4) times the widget's size in device pixels, and returns
  // the picture as an RGBA image (alpha 255 everywhere); a null image when OpenGL is not
  // available or scale is not 1, 2 or 4. Works whether or not the widget is shown.
  QImage screenshot(int scale = 1);

  // Number of VTK renders done so far (diagnostics and tests).
  int renderCount() const { return render_count_; }

 signals:
  // A render reached the native window (after its buffer swap).
  void frameSwapped();

 protected:
  void resizeEvent(QResizeEvent* event) override;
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
  friend class VtkRenderSurface;

  // Renders into the native window and swaps; nothing while it is not exposed.
  void PaintSurface();
  // Makes the context current on the window when exposed, else on an offscreen surface, and
  // initialises VTK's GL state on first use; false without a GL context.
  bool MakeCurrent();
  // Renders the scene into VTK's framebuffers at `size` device pixels.
  void RenderVtk(QSize size);
  QSize DeviceSize() const;
  void OnRenderWindowEvent(vtkObject* caller, unsigned long event_id, void* call_data);
  void OnCameraModified(vtkObject* caller, unsigned long event_id, void* call_data);
  void OnInteractorRender(vtkObject* caller, unsigned long event_id, void* call_data);
  void ObserveCamera(vtkCamera* camera);
  void BlitToWindow(QSize size);
  void ReleaseVtkGraphics();
  // Sets the interactor's event position (device pixels, y flipped) and modifier keys.
  void SetInteractorPosition(const QPointF& position, Qt::KeyboardModifiers modifiers);

  VtkRenderSurface* surface_ = nullptr;     // owned by its window container, a child
  QOpenGLContext* context_ = nullptr;       // child QObject
  QOffscreenSurface* offscreen_ = nullptr;  // child QObject, for renders while not exposed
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
