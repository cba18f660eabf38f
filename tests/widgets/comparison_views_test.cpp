// ComparisonViews following an InspectionSession: both views show the original, then the
// outcome's decoded animation with its figures in the title, the session's frame and selection;
// a reloaded input keeps the camera; view modes; rendering both views side by side.
#include <vtkCamera.h>

#include <QLabel>
#include <QSignalSpy>
#include <QTest>
#include <cmath>

#include "famc/widgets/animation_view.h"
#include "famc/widgets/colour_legend.h"
#include "famc/widgets/comparison_views.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/picture_measures.h"
#include "famc/widgets/screenshot_export.h"
#include "famc/widgets/vertex_picker.h"
#include "famc/widgets/viewpoint.h"
#include "gui_test_support.h"

using famc::widgets::ComparisonViews;
using famc::widgets::InspectionSession;
using famc::widgets::ViewMode;

class ComparisonViewsTest : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<const famc::Animation> sphere_ =
      famc::testing::Shared(famc::testing::MakeRipplingSphere(12, 16, 6));

 private slots:
  void showsTheOriginalOnBothSidesThenTheOutcome() {
    InspectionSession session;
    ComparisonViews views;
    views.setSession(&session);
    QVERIFY(session.setOriginal(sphere_).ok());
    QCOMPARE(views.originalView()->animation(), sphere_);
    QCOMPARE(views.decodedView()->animation(), sphere_);
    QVERIFY(views.decodedTitle()->text().contains("showing the original"));
    auto outcome = famc::testing::SyntheticOutcome(famc::testing::Shared(*sphere_));
    outcome->stats.bpfv = 1.5;
    outcome->measures.kg = 0.25;
    QVERIFY(session.setOutcome(outcome).ok());
    QCOMPARE(views.decodedView()->animation(), outcome->decoded);
    QCOMPARE(views.originalView()->animation(), sphere_);
    QCOMPARE(views.decodedTitle()->text(), QString("Decoded (1.500 bpfv, KG 0.250)"));
    QVERIFY(session.setDecoded(famc::testing::Shared(*sphere_)).ok());
    QCOMPARE(views.decodedTitle()->text(), QString("Decoded"));
  }

  void followsTheSessionsFrameAndSelection() {
    InspectionSession session;
    ComparisonViews views;
    views.setSession(&session);
    QVERIFY(session.setOriginal(sphere_).ok());
    session.setFrame(4);
    QCOMPARE(views.originalView()->frame(), 4);
    QCOMPARE(views.decodedView()->frame(), 4);
    session.setSelectedVertex(9);
    QCOMPARE(views.vertexPicker()->highlightedVertex(), 9);
    emit views.vertexPicker()->vertexPicked(17, 1);  // as a click on the decoded view
    QCOMPARE(session.selectedVertex(), 17);
    QCOMPARE(views.vertexPicker()->highlightedVertex(), 17);
    QVERIFY(session.setOriginal(sphere_).ok());
    QCOMPARE(views.vertexPicker()->highlightedVertex(), -1);
    QCOMPARE(views.decodedView()->frame(), 0);
  }

  // The sphere moving 4 radii along x per frame: over all frames it spans 20 times its size.
  std::shared_ptr<const famc::Animation> Travelling() const {
    famc::Animation travelling = *sphere_;
    for (int f = 0; f < travelling.frame_count; ++f) {
      for (int v = 0; v < travelling.vertex_count; ++v) travelling.position(f, v)[0] += 4.0f * f;
    }
    return famc::testing::Shared(std::move(travelling));
  }

  // The model's larger extent (share of the view's width or height) in the original view.
  static double OriginalExtent(ComparisonViews& views) {
    const auto image = famc::widgets::RenderViewAtScale(*views.originalView(), 1);
    if (!image.ok()) return -1;
    const auto measures = famc::widgets::MeasurePicture(*image);
    return measures.ok() ? measures->Extent() : -1;
  }

  void framesTheModelLargeAndFollowsItWhenItTravels() {
    InspectionSession session;
    ComparisonViews views;
    views.setSession(&session);
    QVERIFY(famc::testing::ShowAndWait(views, QSize(640, 320)));
    QVERIFY(session.setOriginal(Travelling()).ok());
    QVERIFY(views.cameraMode() == famc::widgets::CameraMode::kFollow);
    const double at_load = OriginalExtent(views);
    QVERIFY2(at_load >= 0.6, qPrintable(QString::number(at_load)));  // not the all-frames box
    session.setFrame(5);  // 20 radii away: followed, the model stays as large
    const double followed = OriginalExtent(views);
    QVERIFY2(std::abs(followed - at_load) < 0.05, qPrintable(QString::number(followed)));
    views.setCameraMode(famc::widgets::CameraMode::kFixed);
    session.setFrame(0);  // the fixed camera stays on frame 5's place: the model is out of view
    QVERIFY2(OriginalExtent(views) < 0.1, qPrintable(QString::number(OriginalExtent(views))));
    views.frameCamera();  // F
    const double framed = OriginalExtent(views);
    QVERIFY2(std::abs(framed - at_load) < 0.05,
             qPrintable(QString("%1 after F, %2 at load").arg(framed).arg(at_load)));
  }

  void theOriginalIsPlainAndTheDecodedColouredByDefault() {
    InspectionSession session;
    ComparisonViews views;
    views.setSession(&session);
    QVERIFY(famc::testing::ShowAndWait(views, QSize(640, 320)));
    QVERIFY(session.setOriginal(sphere_).ok());
    QVERIFY(session.setOutcome(famc::testing::SyntheticOutcome(sphere_)).ok());
    session.setFrame(3);
    QVERIFY(!views.originalView()->hasPointScalars());
    QVERIFY(views.decodedView()->hasPointScalars());
    const auto original = famc::widgets::RenderViewAtScale(*views.originalView(), 1);
    const auto decoded = famc::widgets::RenderViewAtScale(*views.decodedView(), 1);
    QVERIFY(original.ok() && decoded.ok());
    const auto plain = famc::widgets::MeasurePicture(*original);
    const auto coloured = famc::widgets::MeasurePicture(*decoded);
    QVERIFY(plain.ok() && coloured.ok());
    QVERIFY2(plain->grey >= 0.8, qPrintable(QString::number(plain->grey)));
    QVERIFY2(coloured->coloured >= 0.8, qPrintable(QString::number(coloured->coloured)));
    QVERIFY(views.legend()->content().has_value());
    // The error grows along x: over the frame's own range it takes several colours.
    famc::widgets::HeatmapSettings per_frame = session.heatmap();
    per_frame.range = famc::widgets::RangePolicy::kPerFrame;
    session.setHeatmap(per_frame);
    const auto spread = famc::widgets::RenderViewAtScale(*views.decodedView(), 1);
    QVERIFY(spread.ok());
    const auto bands = famc::widgets::MeasurePicture(*spread);
    QVERIFY(bands.ok());
    QVERIFY2(bands->BandsAtLeast(0.05) >= 3,
             qPrintable(QString("%1 bands").arg(bands->BandsAtLeast(0.05))));
  }

  void aReloadedInputKeepsTheCamera() {
    InspectionSession session;
    ComparisonViews views;
    views.setSession(&session);
    QVERIFY(famc::testing::ShowAndWait(views, QSize(640, 320)));
    QVERIFY(session.setOriginal(sphere_, "/in/memory/a").ok());
    vtkCamera* camera = views.originalView()->camera();
    QCOMPARE(views.decodedView()->camera(), camera);  // shared
    camera->Azimuth(70);
    camera->Dolly(3.0);  // closer than the fit
    const famc::widgets::Viewpoint moved = famc::widgets::CaptureViewpoint(camera);
    QVERIFY(session.setOriginal(sphere_, "/in/memory/a", /*reloaded=*/true).ok());
    QVERIFY(famc::widgets::CaptureViewpoint(camera) == moved);
    QVERIFY(session.setOriginal(sphere_, "/in/memory/a").ok());
    QVERIFY(!(famc::widgets::CaptureViewpoint(camera) == moved));
  }

  void viewModesShowAndOverlayTheViews() {
    InspectionSession session;
    ComparisonViews views;
    views.setSession(&session);
    QVERIFY(famc::testing::ShowAndWait(views, QSize(640, 320)));
    QVERIFY(session.setOriginal(sphere_).ok());
    QSignalSpy changed(&views, &ComparisonViews::viewModeChanged);
    views.setViewMode(ViewMode::kOverlay);
    views.setViewMode(ViewMode::kOverlay);
    QCOMPARE(changed.count(), 1);
    QVERIFY(views.decodedView()->hasOverlay());
    QVERIFY(!views.originalView()->parentWidget()->isVisible());
    views.flipViews();  // to A/B flip, decoded first
    QCOMPARE(views.viewMode(), ViewMode::kFlip);
    QVERIFY(views.flipShowsDecoded());
    QVERIFY(!views.decodedView()->hasOverlay());
    views.flipViews();
    QVERIFY(views.originalView()->parentWidget()->isVisible());
    QVERIFY(!views.decodedView()->parentWidget()->isVisible());
  }

  void rendersBothViewsSideBySide() {
    InspectionSession session;
    ComparisonViews views;
    views.setSession(&session);
    QVERIFY(famc::testing::ShowAndWait(views, QSize(640, 320)));
    QVERIFY(session.setOriginal(sphere_).ok());
    const auto both = views.render(famc::widgets::ScreenshotViews::kBoth, 1);
    QVERIFY2(both.ok(), both.status().ToString().c_str());
    const qreal ratio = views.devicePixelRatio();
    const int expected =
        static_cast<int>((views.originalView()->width() + views.decodedView()->width()) * ratio) +
        4;
    QCOMPARE(both->width(), expected);
    const auto decoded = views.render(famc::widgets::ScreenshotViews::kDecoded, 2);
    QVERIFY(decoded.ok());
    QCOMPARE(decoded->size(), views.decodedView()->size() * ratio * 2);
    QVERIFY(!views.render(famc::widgets::ScreenshotViews::kOriginal, 3).ok());
  }
};

QTEST_MAIN(ComparisonViewsTest)
#include "comparison_views_test.moc"
