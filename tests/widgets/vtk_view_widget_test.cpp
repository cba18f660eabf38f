// The Qt6 <-> VTK bridge: rendering into the widget's framebuffer, sizes, render-on-demand and
// event forwarding.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <QMouseEvent>
#include <QTest>
#include <QWheelEvent>
#include <QWindow>

#include "famc/widgets/vtk_view_widget.h"
#include "gui_test_support.h"

using famc::widgets::VtkViewWidget;

class VtkViewWidgetTest : public QObject {
  Q_OBJECT

 private:
  static constexpr double kBackground[3] = {0.1, 0.2, 0.3};

  // A widget showing a sphere of radius 1 at the origin, camera fitted.
  static std::unique_ptr<VtkViewWidget> MakeSphereView() {
    auto view = std::make_unique<VtkViewWidget>();
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(32);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    view->renderer()->AddActor(actor);
    view->renderer()->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
    view->renderer()->ResetCamera();
    return view;
  }

  static void SendMouse(QWidget* widget, QEvent::Type type, QPointF position,
                        Qt::MouseButton button, Qt::MouseButtons buttons) {
    QMouseEvent event(type, position, widget->mapToGlobal(position), button, buttons,
                      Qt::NoModifier);
    QApplication::sendEvent(widget, &event);
  }

 private slots:
  void rendersMeshOverBackground() {
    auto view = MakeSphereView();
    QVERIFY(famc::testing::ShowAndWait(*view));
    const QImage image = view->screenshot();
    QVERIFY(!image.isNull());
    const QColor background = famc::testing::BackgroundColour(kBackground);
    const long mesh_pixels = famc::testing::CountPixelsUnlike(image, background, 3);
    QVERIFY2(mesh_pixels > image.width() * image.height() / 10,
             qPrintable(QString("only %1 mesh pixels").arg(mesh_pixels)));
    for (const QPoint corner :
         {QPoint(0, 0), QPoint(image.width() - 1, 0), QPoint(0, image.height() - 1),
          QPoint(image.width() - 1, image.height() - 1)}) {
      const QRgb pixel = image.pixel(corner);
      QVERIFY2(famc::testing::MaxChannelDifference(pixel | 0xff000000u, background.rgb()) <= 3,
               qPrintable(QString("corner %1,%2 is %3, background %4")
                              .arg(corner.x())
                              .arg(corner.y())
                              .arg(QColor(pixel).name(), background.name())));
    }
    // The centre of the view shows the sphere.
    QVERIFY(famc::testing::MaxChannelDifference(image.pixel(image.width() / 2, image.height() / 2),
                                                background.rgb()) > 3);
  }

  void alphaIsOpaqueEverywhere() {
    auto view = MakeSphereView();
    QVERIFY(famc::testing::ShowAndWait(*view));
    const QImage image = view->screenshot();
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        if (qAlpha(image.pixel(x, y)) != 255) {
          QFAIL(qPrintable(
              QString("alpha %1 at %2,%3").arg(qAlpha(image.pixel(x, y))).arg(x).arg(y)));
        }
      }
    }
  }

  void renderWindowFollowsWidgetSizeInDevicePixels() {
    auto view = MakeSphereView();
    QVERIFY(famc::testing::ShowAndWait(*view, QSize(300, 200)));
    const qreal ratio = view->devicePixelRatioF();
    (void)view->screenshot();
    QCOMPARE(view->renderWindow()->GetSize()[0], qRound(300 * ratio));
    QCOMPARE(view->renderWindow()->GetSize()[1], qRound(200 * ratio));
    view->resize(410, 250);
    const QImage image = view->screenshot();
    QCOMPARE(image.size(), QSize(qRound(410 * ratio), qRound(250 * ratio)));
    QCOMPARE(view->renderWindow()->GetSize()[0], qRound(410 * ratio));
    QCOMPARE(view->renderWindow()->GetSize()[1], qRound(250 * ratio));
  }

  void screenshotWorksBeforeTheViewIsShown() {
    auto view = MakeSphereView();
    view->resize(200, 120);
    QVERIFY(!view->isVisible());
    const QImage image = view->screenshot();
    QCOMPARE(image.size(), QSize(200, 120) * view->devicePixelRatioF());
    const QColor background = famc::testing::BackgroundColour(kBackground);
    QVERIFY(famc::testing::MaxChannelDifference(image.pixel(image.width() / 2, image.height() / 2),
                                                background.rgb()) > 3);
    QVERIFY(famc::testing::MaxChannelDifference(image.pixel(0, 0) | 0xff000000u,
                                                background.rgb()) <= 3);
  }

  void scaledScreenshotIsTheSamePictureLarger() {
    auto view = MakeSphereView();
    QVERIFY(famc::testing::ShowAndWait(*view, QSize(160, 100)));
    const QImage small = view->screenshot();
    const QImage large = view->screenshot(2);
    QCOMPARE(large.size(), small.size() * 2);
    QCOMPARE(view->size(), QSize(160, 100));  // the widget was not resized for it
    QVERIFY(view->screenshot(3).isNull());
    // Downsampled, the large picture matches the small one but for edge pixels.
    const QImage reduced =
        large.scaled(small.size(), Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    const long differing = famc::testing::CountDifferentPixels(reduced, small, 24);
    QVERIFY2(differing < small.width() * small.height() / 20,
             qPrintable(QString("%1 pixels differ").arg(differing)));
    // The interactor is back at the widget's size (event positions are flipped by it).
    QCOMPARE(view->interactor()->GetSize()[1], qRound(100 * view->devicePixelRatioF()));
  }

  void clickOnTheNativeWindowReachesTheWidget() {
    auto view = MakeSphereView();
    QVERIFY(famc::testing::ShowAndWait(*view));
    // The view's native child window (an OpenGL surface below the view's own window).
    QWindow* native = nullptr;
    for (QWindow* window : QGuiApplication::allWindows()) {
      if (window->surfaceType() == QSurface::OpenGLSurface &&
          view->windowHandle()->isAncestorOf(window)) {
        native = window;
      }
    }
    QVERIFY(native != nullptr);
    double before[3];
    view->camera()->GetPosition(before);
    QTest::mousePress(native, Qt::LeftButton, Qt::NoModifier, QPoint(160, 120));
    QTest::mouseMove(native, QPoint(220, 120));
    QTest::mouseRelease(native, Qt::LeftButton, Qt::NoModifier, QPoint(220, 120));
    double after[3];
    view->camera()->GetPosition(after);
    QVERIFY(std::hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]) > 0.1);
    QCOMPARE(view->window()->focusWidget(), view.get());  // keys now go to the view
  }

  void rendersOnlyOnDemand() {
    auto view = MakeSphereView();
    QVERIFY(famc::testing::ShowAndWait(*view));
    QTRY_VERIFY(view->renderCount() > 0);
    QTest::qWait(200);
    const int idle = view->renderCount();
    QTest::qWait(400);
    QCOMPARE(view->renderCount(), idle);  // no busy loop
    view->requestRender();
    view->requestRender();  // coalesced with the first
    QTRY_VERIFY(view->renderCount() > idle);
    QTest::qWait(200);
    QVERIFY(view->renderCount() <= idle + 2);
  }

  // A shrinking native window gets no expose on X11: the resize itself must render, or the
  // surface keeps the larger stale picture.
  void shrinkingTheViewRendersIt() {
    auto view = MakeSphereView();
    QVERIFY(famc::testing::ShowAndWait(*view, QSize(400, 300)));
    QTRY_VERIFY(view->renderCount() > 0);
    QTest::qWait(200);
    const int before = view->renderCount();
    view->resize(250, 180);
    QTRY_VERIFY(view->renderCount() > before);
    const qreal ratio = view->devicePixelRatioF();
    QCOMPARE(view->renderWindow()->GetSize()[0], qRound(250 * ratio));
  }

  void cameraChangeSchedulesRender() {
    auto view = MakeSphereView();
    QVERIFY(famc::testing::ShowAndWait(*view));
    QTest::qWait(100);
    const int before = view->renderCount();
    view->camera()->Azimuth(30);
    QTRY_VERIFY(view->renderCount() > before);
  }

  void mousePositionIsScaledAndFlipped() {
    auto view = MakeSphereView();
    QVERIFY(famc::testing::ShowAndWait(*view));
    const qreal ratio = view->devicePixelRatioF();
    SendMouse(view.get(), QEvent::MouseMove, QPointF(10, 20), Qt::NoButton, Qt::NoButton);
    const int* position = view->interactor()->GetEventPosition();
    QCOMPARE(position[0], qRound(10 * ratio));
    QCOMPARE(position[1], qRound(240 * ratio) - qRound(20 * ratio) - 1);
  }

  void leftDragRotatesCamera() {
    auto view = MakeSphereView();
    QVERIFY(famc::testing::ShowAndWait(*view));
    double before[3];
    view->camera()->GetPosition(before);
    const int renders = view->renderCount();
    SendMouse(view.get(), QEvent::MouseButtonPress, QPointF(160, 120), Qt::LeftButton,
              Qt::LeftButton);
    for (int step = 1; step <= 5; ++step) {
      SendMouse(view.get(), QEvent::MouseMove, QPointF(160 + 12 * step, 120), Qt::NoButton,
                Qt::LeftButton);
    }
    SendMouse(view.get(), QEvent::MouseButtonRelease, QPointF(220, 120), Qt::LeftButton,
              Qt::NoButton);
    double after[3];
    view->camera()->GetPosition(after);
    const double moved =
        std::hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]);
    QVERIFY2(moved > 0.1, qPrintable(QString("camera moved by %1").arg(moved)));
    QTRY_VERIFY(view->renderCount() > renders);
  }

  void wheelForwardZoomsIn() {
    auto view = MakeSphereView();
    QVERIFY(famc::testing::ShowAndWait(*view));
    const double before = view->camera()->GetDistance();
    QWheelEvent wheel(QPointF(160, 120), view->mapToGlobal(QPointF(160, 120)), QPoint(),
                      QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view.get(), &wheel);
    QVERIFY2(view->camera()->GetDistance() < before,
             qPrintable(QString("%1 -> %2").arg(before).arg(view->camera()->GetDistance())));
  }

  void keyRResetsCameraAndQuitKeysAreIgnored() {
    auto view = MakeSphereView();
    QVERIFY(famc::testing::ShowAndWait(*view));
    const double fitted = view->camera()->GetDistance();
    view->camera()->Dolly(2.0);
    QVERIFY(std::abs(view->camera()->GetDistance() - fitted) > 1e-3);
    QTest::keyClick(view.get(), Qt::Key_R);
    QVERIFY(std::abs(view->camera()->GetDistance() - fitted) < 1e-6 * fitted + 1e-9);
    QTest::keyClick(view.get(), Qt::Key_Q);
    QTest::keyClick(view.get(), Qt::Key_E);
    QVERIFY(view->isVisible());
    QCOMPARE(view->interactor()->GetDone(), false);
  }
};

QTEST_MAIN(VtkViewWidgetTest)
#include "vtk_view_widget_test.moc"
