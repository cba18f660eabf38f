// ComparisonViews following an InspectionSession: both views show the original, then the
// outcome's decoded animation with its figures in the title, the session's frame and selection;
// a reloaded input keeps the camera; view modes; rendering both views side by side.
#include <vtkCamera.h>

#include <QLabel>
#include <QSignalSpy>
#include <QTest>

#include "famc/widgets/animation_view.h"
#include "famc/widgets/comparison_views.h"
#include "famc/widgets/core/inspection_session.h"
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
