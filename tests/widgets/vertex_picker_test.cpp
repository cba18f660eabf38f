// VertexPicker and PickVertex on a rendered rippling sphere: the screen projection of a known
// vertex picks that vertex (or a triangle neighbour) at any frame, the background picks nothing,
// a click emits vertexPicked while a drag rotates the camera and emits nothing, and the highlight
// follows the frame on every attached view.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <QSignalSpy>
#include <QTest>
#include <array>
#include <memory>

#include "famc/widgets/animation_view.h"
#include "famc/widgets/vertex_picker.h"
#include "gui_test_support.h"
#include "view_test_support.h"

using famc::testing::ScreenPosition;
using famc::widgets::AnimationView;
using famc::widgets::PickVertex;
using famc::widgets::VertexPicker;

namespace {

// True when `a` and `b` are the same vertex or corners of one triangle.
bool SameOrAdjacent(const famc::Animation& animation, int a, int b) {
  if (a == b) return true;
  for (const famc::Triangle& t : animation.triangles) {
    const bool has_a = t[0] == a || t[1] == a || t[2] == a;
    const bool has_b = t[0] == b || t[1] == b || t[2] == b;
    if (has_a && has_b) return true;
  }
  return false;
}

// The vertex nearest the default camera (largest z) at `frame`.
int FrontVertex(const famc::Animation& animation, int frame) {
  int best = 0;
  for (int v = 1; v < animation.vertex_count; ++v) {
    if (animation.position(frame, v)[2] > animation.position(frame, best)[2]) best = v;
  }
  return best;
}

void ExpectPosition(vtkActor* actor, const float* expected) {
  const double* position = actor->GetPosition();
  for (int a = 0; a < 3; ++a) QCOMPARE(static_cast<float>(position[a]), expected[a]);
}

}  // namespace

class VertexPickerTest : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<const famc::Animation> sphere_ =
      std::make_shared<const famc::Animation>(famc::testing::MakeRipplingSphere(24, 32, 8));

  // Empty when picking at vertex v's projection gives v or a neighbour; else what went wrong.
  QString PickMismatch(AnimationView& view, int v) const {
    const std::optional<int> picked = PickVertex(view, ScreenPosition(view, v));
    if (!picked) return QString("nothing picked at vertex %1").arg(v);
    if (!SameOrAdjacent(*sphere_, *picked, v)) return QString("%1 vs %2").arg(*picked).arg(v);
    return {};
  }

  // A shown view of the sphere, camera fitted, rendered once.
  std::unique_ptr<AnimationView> MakeView() {
    auto view = famc::testing::MakeFittedView(sphere_);
    if (view->animation() == nullptr || !famc::testing::ShowAndWait(*view)) return nullptr;
    view->screenshot();
    return view;
  }

  // A vertex off the centre of the view (so the picks do not all hit the same spot).
  int OffCentreVertex() const {
    // Ring 10 of 24 (just above the equator), segment 12 (phi = 3/4 pi: front left).
    return (10 - 1) * 32 + 12;
  }

 private slots:
  void picksTheVertexUnderItsProjection() {
    auto view = MakeView();
    QVERIFY(view);
    const int v = FrontVertex(*sphere_, 0);
    const QString mismatch = PickMismatch(*view, v);
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));
  }

  void picksAnOffCentreVertex() {
    auto view = MakeView();
    QVERIFY(view);
    const int v = OffCentreVertex();
    QVERIFY(sphere_->position(0, v)[2] > 0);  // faces the camera
    const QString mismatch = PickMismatch(*view, v);
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));
  }

  void picksAtTheCurrentFrame() {
    auto view = MakeView();
    QVERIFY(view);
    view->setFrame(6);  // no render in between: the pick must use frame 6's points
    const QString mismatch = PickMismatch(*view, FrontVertex(*sphere_, 6));
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));
  }

  void backgroundPicksNothing() {
    auto view = MakeView();
    QVERIFY(view);
    QCOMPARE(PickVertex(*view, QPoint(2, 2)), std::nullopt);
    QCOMPARE(PickVertex(*view, QPoint(view->width() - 3, view->height() - 3)), std::nullopt);
  }

  void emptyViewPicksNothing() {
    AnimationView view;
    QVERIFY(famc::testing::ShowAndWait(view));
    QCOMPARE(PickVertex(view, QPoint(160, 120)), std::nullopt);
  }

  void clickEmitsVertexPicked() {
    auto view = MakeView();
    QVERIFY(view);
    VertexPicker picker;
    QCOMPARE(picker.attach(view.get()), 0);
    QSignalSpy spy(&picker, &VertexPicker::vertexPicked);
    const int v = FrontVertex(*sphere_, 0);
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, ScreenPosition(*view, v));
    QCOMPARE(spy.count(), 1);
    QVERIFY(SameOrAdjacent(*sphere_, spy.at(0).at(0).toInt(), v));
    QCOMPARE(spy.at(0).at(1).toInt(), 0);
    QCOMPARE(picker.highlightedVertex(), spy.at(0).at(0).toInt());
  }

  void clickWithinTheSlopStillPicks() {
    auto view = MakeView();
    QVERIFY(view);
    VertexPicker picker;
    picker.attach(view.get());
    QSignalSpy spy(&picker, &VertexPicker::vertexPicked);
    const QPoint at = ScreenPosition(*view, FrontVertex(*sphere_, 0));
    QTest::mousePress(view.get(), Qt::LeftButton, {}, at);
    QTest::mouseRelease(view.get(), Qt::LeftButton, {}, at + QPoint(VertexPicker::kClickSlop, 0));
    QCOMPARE(spy.count(), 1);
  }

  void clickOnBackgroundEmitsNothing() {
    auto view = MakeView();
    QVERIFY(view);
    VertexPicker picker;
    picker.attach(view.get());
    QSignalSpy spy(&picker, &VertexPicker::vertexPicked);
    QTest::mouseClick(view.get(), Qt::LeftButton, {}, QPoint(3, 3));
    QCOMPARE(spy.count(), 0);
    QCOMPARE(picker.highlightedVertex(), -1);
  }

  void dragRotatesAndEmitsNothing() {
    auto view = MakeView();
    QVERIFY(view);
    VertexPicker picker;
    picker.attach(view.get());
    QSignalSpy spy(&picker, &VertexPicker::vertexPicked);
    double before[3];
    view->camera()->GetPosition(before);
    const QPoint at = ScreenPosition(*view, FrontVertex(*sphere_, 0));
    QTest::mousePress(view.get(), Qt::LeftButton, {}, at);
    QTest::mouseMove(view.get(), at + QPoint(10, 0));
    QTest::mouseMove(view.get(), at + QPoint(30, 4));
    QTest::mouseRelease(view.get(), Qt::LeftButton, {}, at + QPoint(30, 4));
    QCOMPARE(spy.count(), 0);
    double after[3];
    view->camera()->GetPosition(after);
    QVERIFY(before[0] != after[0] || before[1] != after[1] || before[2] != after[2]);
  }

  void dragBackToTheStartEmitsNothing() {
    auto view = MakeView();
    QVERIFY(view);
    VertexPicker picker;
    picker.attach(view.get());
    QSignalSpy spy(&picker, &VertexPicker::vertexPicked);
    const QPoint at = ScreenPosition(*view, FrontVertex(*sphere_, 0));
    QTest::mousePress(view.get(), Qt::LeftButton, {}, at);
    QTest::mouseMove(view.get(), at + QPoint(25, 0));
    QTest::mouseMove(view.get(), at);
    QTest::mouseRelease(view.get(), Qt::LeftButton, {}, at);
    QCOMPARE(spy.count(), 0);
  }

  void rightClickEmitsNothing() {
    auto view = MakeView();
    QVERIFY(view);
    VertexPicker picker;
    picker.attach(view.get());
    QSignalSpy spy(&picker, &VertexPicker::vertexPicked);
    QTest::mouseClick(view.get(), Qt::RightButton, {},
                      ScreenPosition(*view, FrontVertex(*sphere_, 0)));
    QCOMPARE(spy.count(), 0);
  }

  void secondViewReportsItsIndexAndBothHighlight() {
    auto left = MakeView();
    auto right = MakeView();
    QVERIFY(left && right);
    VertexPicker picker;
    QCOMPARE(picker.attach(left.get()), 0);
    QCOMPARE(picker.attach(right.get()), 1);
    QCOMPARE(picker.attach(left.get()), 0);  // already attached
    QCOMPARE(picker.viewCount(), 2);
    QSignalSpy spy(&picker, &VertexPicker::vertexPicked);
    QTest::mouseClick(right.get(), Qt::LeftButton, {},
                      ScreenPosition(*right, FrontVertex(*sphere_, 0)));
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(1).toInt(), 1);
    const int picked = spy.at(0).at(0).toInt();
    for (int i = 0; i < 2; ++i) {
      QVERIFY(picker.highlightActor(i)->GetVisibility());
      ExpectPosition(picker.highlightActor(i), sphere_->position(0, picked));
    }
  }

  void highlightFollowsTheFrame() {
    auto view = MakeView();
    QVERIFY(view);
    VertexPicker picker;
    picker.attach(view.get());
    picker.setHighlightedVertex(100);
    vtkActor* actor = picker.highlightActor(0);
    QVERIFY(actor->GetVisibility());
    ExpectPosition(actor, sphere_->position(0, 100));
    view->setFrame(5);
    ExpectPosition(actor, sphere_->position(5, 100));
  }

  void highlightIsDrawn() {
    auto view = MakeView();
    QVERIFY(view);
    VertexPicker picker;
    picker.attach(view.get());
    const int v = FrontVertex(*sphere_, 0);
    const QImage plain = view->screenshot();
    picker.setHighlightedVertex(v);
    const QImage highlighted = view->screenshot();
    QVERIFY(famc::testing::CountDifferentPixels(plain, highlighted, 8) > 10);
  }

  void highlightClearsAndIgnoresMissingVertices() {
    auto view = MakeView();
    QVERIFY(view);
    VertexPicker picker;
    picker.attach(view.get());
    picker.setHighlightedVertex(5);
    picker.setHighlightedVertex(-1);
    QVERIFY(!picker.highlightActor(0)->GetVisibility());
    picker.setHighlightedVertex(sphere_->vertex_count);  // beyond the mesh: not drawn
    QVERIFY(!picker.highlightActor(0)->GetVisibility());
    QCOMPARE(picker.highlightActor(3), nullptr);
  }

  void highlightHidesWhenTheAnimationShrinks() {
    auto view = MakeView();
    QVERIFY(view);
    VertexPicker picker;
    picker.attach(view.get());
    picker.setHighlightedVertex(sphere_->vertex_count - 1);
    QVERIFY(picker.highlightActor(0)->GetVisibility());
    auto smaller =
        std::make_shared<const famc::Animation>(famc::testing::MakeRipplingSphere(8, 8, 2));
    QVERIFY(view->setAnimation(smaller).ok());
    QVERIFY(!picker.highlightActor(0)->GetVisibility());
  }

  void viewMayDieBeforeThePicker() {
    VertexPicker picker;
    {
      auto view = MakeView();
      QVERIFY(view);
      picker.attach(view.get());
      picker.setHighlightedVertex(3);
    }
    QCOMPARE(picker.highlightActor(0), nullptr);
    picker.setHighlightedVertex(4);  // no crash on the dead view
    QCOMPARE(picker.highlightedVertex(), 4);
  }
};

QTEST_MAIN(VertexPickerTest)
#include "vertex_picker_test.moc"
