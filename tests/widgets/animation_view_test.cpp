// AnimationView: per-frame point updates in place, scalars with a lookup table and scalar bar.
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <QTest>
#include <memory>

#include "famc/widgets/animation_view.h"
#include "gui_test_support.h"
#include "view_test_support.h"

using famc::widgets::AnimationView;

class AnimationViewTest : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<const famc::Animation> sphere_ =
      std::make_shared<const famc::Animation>(famc::testing::MakeRipplingSphere());

  std::unique_ptr<AnimationView> MakeView() { return famc::testing::MakeFittedView(sphere_); }

 private slots:
  void showsFrameZeroAfterSetAnimation() {
    auto view = MakeView();
    QCOMPARE(view->frame(), 0);
    QCOMPARE(view->frameCount(), sphere_->frame_count);
    QCOMPARE(view->surface()->GetNumberOfPoints(), vtkIdType{sphere_->vertex_count});
    QCOMPARE(view->surface()->GetNumberOfPolys(),
             static_cast<vtkIdType>(sphere_->triangles.size()));
    QVERIFY(view->surfaceActor()->GetVisibility());
  }

  void pointsHoldTheChosenFrame() {
    auto view = MakeView();
    view->setFrame(5);
    QCOMPARE(view->frame(), 5);
    vtkPoints* points = view->surface()->GetPoints();
    for (int v = 0; v < sphere_->vertex_count; v += 37) {
      double p[3];
      points->GetPoint(v, p);
      const float* expected = sphere_->position(5, v);
      for (int a = 0; a < 3; ++a) QCOMPARE(static_cast<float>(p[a]), expected[a]);
    }
  }

  void frameIsClamped() {
    auto view = MakeView();
    view->setFrame(1000);
    QCOMPARE(view->frame(), sphere_->frame_count - 1);
    view->setFrame(-4);
    QCOMPARE(view->frame(), 0);
  }

  void changingFrameChangesImage() {
    auto view = MakeView();
    QVERIFY(famc::testing::ShowAndWait(*view));
    const QImage first = view->screenshot();
    view->setFrame(3);
    const QImage third = view->screenshot();
    QVERIFY(famc::testing::CountDifferentPixels(first, third, 8) > 200);
    view->setFrame(0);
    QCOMPARE(famc::testing::CountDifferentPixels(first, view->screenshot(), 0), 0L);
  }

  void changingFrameKeepsActorMapperAndArrays() {
    auto view = MakeView();
    QVERIFY(famc::testing::ShowAndWait(*view));
    (void)view->screenshot();
    vtkActor* actor = view->surfaceActor();
    vtkMapper* mapper = actor->GetMapper();
    vtkPoints* points = view->surface()->GetPoints();
    vtkDataArray* coordinates = points->GetData();
    vtkCellArray* polys = view->surface()->GetPolys();
    const vtkMTimeType polys_time = polys->GetMTime();
    const vtkMTimeType points_time = points->GetMTime();
    const int actors = view->renderer()->GetActors()->GetNumberOfItems();
    QCOMPARE(actors, 1);
    for (int f = 1; f < sphere_->frame_count; ++f) {
      view->setFrame(f);
      (void)view->screenshot();
    }
    QCOMPARE(view->surfaceActor(), actor);
    QCOMPARE(actor->GetMapper(), mapper);
    QCOMPARE(view->surface()->GetPoints(), points);
    QCOMPARE(points->GetData(), coordinates);
    QCOMPARE(view->surface()->GetPolys(), polys);
    QCOMPARE(polys->GetMTime(), polys_time);  // triangles untouched
    QVERIFY(points->GetMTime() > points_time);
    QCOMPARE(view->renderer()->GetActors()->GetNumberOfItems(), actors);
  }

  void scalarsColourTheSurface() {
    auto view = MakeView();
    QVERIFY(famc::testing::ShowAndWait(*view));
    const QImage plain = view->screenshot();
    std::vector<float> height(sphere_->vertex_count);
    for (int v = 0; v < sphere_->vertex_count; ++v) height[v] = sphere_->position(0, v)[1];
    QVERIFY(view->setPointScalars(height, -1.2, 1.2).ok());
    QVERIFY(view->hasPointScalars());
    QVERIFY(view->surfaceMapper()->GetScalarVisibility());
    const QImage coloured = view->screenshot();
    QVERIFY(famc::testing::CountDifferentPixels(plain, coloured, 16) > 1000);
    // The lookup table runs dark purple (low) over blue and green to yellow (high), lightness
    // rising: the top of the sphere (t = 0.79) is green and light, the bottom (t = 0.21) bluish.
    // Surface points facing the default camera (on +z), projected to image pixels.
    auto pixel_at = [&](double x, double y, double z) {
      view->renderer()->SetWorldPoint(x, y, z, 1.0);
      view->renderer()->WorldToDisplay();
      double d[3];
      view->renderer()->GetDisplayPoint(d);
      return coloured.pixel(qRound(d[0]), coloured.height() - 1 - qRound(d[1]));
    };
    const QRgb top = pixel_at(0.0, 0.7, 0.7);
    const QRgb bottom = pixel_at(0.0, -0.7, 0.7);
    QVERIFY2(qGreen(top) > qBlue(top) + 40 && qGreen(top) > qRed(top),
             qPrintable(QColor(top).name()));
    QVERIFY(QColor(top).lightness() > QColor(bottom).lightness() + 30);
    QVERIFY2(qBlue(bottom) > qRed(bottom), qPrintable(QColor(bottom).name()));
  }

  void clearingScalarsRestoresPlainSurface() {
    auto view = MakeView();
    QVERIFY(famc::testing::ShowAndWait(*view));
    const QImage plain = view->screenshot();
    std::vector<float> values(sphere_->vertex_count, 0.5f);
    QVERIFY(view->setPointScalars(values, 0.0, 1.0).ok());
    view->clearPointScalars();
    QVERIFY(!view->hasPointScalars());
    QCOMPARE(famc::testing::CountDifferentPixels(plain, view->screenshot(), 0), 0L);
  }

  void badScalarsAreRefused() {
    auto view = MakeView();
    std::vector<float> short_values(sphere_->vertex_count - 1, 0.0f);
    const famc::Status wrong_size = view->setPointScalars(short_values, 0.0, 1.0);
    QCOMPARE(wrong_size.code(), famc::StatusCode::kInvalidArgument);
    QVERIFY(QString::fromStdString(wrong_size.message()).contains("vertices"));
    std::vector<float> values(sphere_->vertex_count, 0.0f);
    QCOMPARE(view->setPointScalars(values, 1.0, 1.0).code(), famc::StatusCode::kInvalidArgument);
    QVERIFY(!view->hasPointScalars());
  }

  void invalidAnimationIsRefused() {
    auto view = MakeView();
    famc::Animation broken = *sphere_;
    broken.triangles[7] = {0, 1, broken.vertex_count + 3};
    const famc::Status status =
        view->setAnimation(std::make_shared<const famc::Animation>(std::move(broken)));
    QVERIFY(!status.ok());
    QVERIFY(QString::fromStdString(status.message()).contains("triangle 7"));
    QCOMPARE(view->frameCount(), 0);
    QVERIFY(!view->surfaceActor()->GetVisibility());
  }

  void newPositionsOnTheSameMeshAreCheckedAndBounded() {
    auto view = MakeView();
    const double old_min_x = view->animationBounds()[0];
    const double width = view->animationBounds()[1] - old_min_x;
    // Same mesh, positions moved by +10 along x: the connectivity stays, the bounds follow.
    famc::Animation moved = *sphere_;
    for (size_t i = 0; i < moved.positions.size(); i += 3) moved.positions[i] += 10.0f;
    QVERIFY(view->setAnimation(std::make_shared<const famc::Animation>(moved)).ok());
    QCOMPARE(view->surface()->GetNumberOfPolys(), vtkIdType(sphere_->triangles.size()));
    QVERIFY(std::abs(view->animationBounds()[0] - (old_min_x + 10.0)) < 1e-4);
    QVERIFY(std::abs((view->animationBounds()[1] - view->animationBounds()[0]) - width) < 1e-4);
    // Same mesh with one non-finite coordinate: refused with the full check's message.
    moved.positions[3 * 5 + 1] = std::nanf("");
    const famc::Status status =
        view->setAnimation(std::make_shared<const famc::Animation>(std::move(moved)));
    QVERIFY(!status.ok());
    QVERIFY2(QString::fromStdString(status.message()).contains("vertex 5"),
             status.message().c_str());
    QCOMPARE(view->frameCount(), 0);
  }

  void boundsCoverAllFrames() {
    auto view = MakeView();
    const auto& bounds = view->animationBounds();
    for (int f = 0; f < sphere_->frame_count; ++f) {
      for (int v = 0; v < sphere_->vertex_count; ++v) {
        const float* p = sphere_->position(f, v);
        for (int a = 0; a < 3; ++a) {
          QVERIFY(p[a] >= bounds[2 * a] && p[a] <= bounds[2 * a + 1]);
        }
      }
    }
    QVERIFY(bounds[1] - bounds[0] > 2.0);  // the sphere slides along x
  }
};

QTEST_MAIN(AnimationViewTest)
#include "animation_view_test.moc"
