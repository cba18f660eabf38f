// Two AnimationViews with one shared camera: a change through either re-renders both alike.
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QTest>

#include "famc/widgets/animation_view.h"
#include "gui_test_support.h"

using famc::widgets::AnimationView;

class SharedCameraTest : public QObject {
  Q_OBJECT

 private:
  struct Pair {
    QWidget window;
    AnimationView* left;
    AnimationView* right;
  };

  std::unique_ptr<Pair> MakePair() {
    auto pair = std::make_unique<Pair>();
    auto* layout = new QHBoxLayout(&pair->window);
    layout->setContentsMargins(0, 0, 0, 0);
    pair->left = new AnimationView(&pair->window);
    pair->right = new AnimationView(&pair->window);
    pair->left->setFixedSize(240, 200);
    pair->right->setFixedSize(240, 200);
    layout->addWidget(pair->left);
    layout->addWidget(pair->right);
    auto animation = std::make_shared<const famc::Animation>(famc::testing::MakeRipplingSphere());
    (void)pair->left->setAnimation(animation);
    (void)pair->right->setAnimation(animation);
    std::array<famc::widgets::VtkViewWidget*, 2> views = {pair->left, pair->right};
    famc::widgets::ShareCamera(views);
    std::array<AnimationView*, 2> animation_views = {pair->left, pair->right};
    famc::widgets::ResetCameraToAnimations(animation_views);
    return pair;
  }

  static void Drag(QWidget* widget, QPointF from, QPointF to) {
    auto send = [widget](QEvent::Type type, QPointF at, Qt::MouseButton button,
                         Qt::MouseButtons buttons) {
      QMouseEvent event(type, at, widget->mapToGlobal(at), button, buttons, Qt::NoModifier);
      QApplication::sendEvent(widget, &event);
    };
    send(QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
    for (int step = 1; step <= 4; ++step) {
      send(QEvent::MouseMove, from + (to - from) * step / 4.0, Qt::NoButton, Qt::LeftButton);
    }
    send(QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  }

 private slots:
  void viewsUseOneCamera() {
    auto pair = MakePair();
    QCOMPARE(pair->left->camera(), pair->right->camera());
    QCOMPARE(pair->left->renderer()->GetActiveCamera(), pair->right->renderer()->GetActiveCamera());
  }

  void sameAnimationRendersIdentically() {
    auto pair = MakePair();
    QVERIFY(famc::testing::ShowAndWait(pair->window, QSize(480, 200)));
    QCOMPARE(
        famc::testing::CountDifferentPixels(pair->left->screenshot(), pair->right->screenshot(), 0),
        0L);
  }

  void cameraChangeRerendersBothViewsIdentically() {
    auto pair = MakePair();
    QVERIFY(famc::testing::ShowAndWait(pair->window, QSize(480, 200)));
    const QImage before = pair->left->screenshot();
    QTest::qWait(100);
    const int left_renders = pair->left->renderCount();
    const int right_renders = pair->right->renderCount();
    pair->left->camera()->Elevation(35);
    pair->left->camera()->OrthogonalizeViewUp();
    QTRY_VERIFY(pair->left->renderCount() > left_renders);
    QTRY_VERIFY(pair->right->renderCount() > right_renders);
    const QImage left = pair->left->screenshot();
    const QImage right = pair->right->screenshot();
    QVERIFY(famc::testing::CountDifferentPixels(before, left, 8) > 200);
    QCOMPARE(famc::testing::CountDifferentPixels(left, right, 0), 0L);
  }

  void dragInOneViewMovesTheOther() {
    auto pair = MakePair();
    QVERIFY(famc::testing::ShowAndWait(pair->window, QSize(480, 200)));
    const QImage right_before = pair->right->screenshot();
    QTest::qWait(100);
    const int right_renders = pair->right->renderCount();
    Drag(pair->left, QPointF(120, 100), QPointF(200, 60));
    QTRY_VERIFY(pair->right->renderCount() > right_renders);
    const QImage right_after = pair->right->screenshot();
    QVERIFY(famc::testing::CountDifferentPixels(right_before, right_after, 8) > 200);
    QCOMPARE(famc::testing::CountDifferentPixels(pair->left->screenshot(), right_after, 0), 0L);
  }

  void resetCameraKeepsEveryFrameInView() {
    auto pair = MakePair();
    QVERIFY(famc::testing::ShowAndWait(pair->window, QSize(480, 200)));
    pair->left->camera()->Dolly(3.0);
    std::array<AnimationView*, 2> views = {pair->left, pair->right};
    famc::widgets::ResetCameraToAnimations(views);
    (void)pair->left->screenshot();
    vtkRenderer* renderer = pair->left->renderer();
    const auto& b = pair->left->animationBounds();
    const int* size = pair->left->renderWindow()->GetSize();
    for (int corner = 0; corner < 8; ++corner) {
      renderer->SetWorldPoint(b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + ((corner >> 2) & 1)],
                              1.0);
      renderer->WorldToDisplay();
      double display[3];
      renderer->GetDisplayPoint(display);
      QVERIFY2(
          display[0] >= 0 && display[0] <= size[0] && display[1] >= 0 && display[1] <= size[1],
          qPrintable(QString("corner %1 at %2,%3").arg(corner).arg(display[0]).arg(display[1])));
    }
  }
};

QTEST_MAIN(SharedCameraTest)
#include "shared_camera_test.moc"
