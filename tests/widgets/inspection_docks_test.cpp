// InspectorWindow's inspection wiring: histogram, vertex picking into the Vertex dock, the
// timeline's error curve, the ±10/Home/End shortcuts and the shortcut cheat sheet.
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QApplication>
#include <QDockWidget>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>

#include "famc/widgets/animation_view.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/encode_panel.h"
#include "famc/widgets/error_curve_strip.h"
#include "famc/widgets/error_histogram.h"
#include "famc/widgets/heatmap.h"
#include "famc/widgets/heatmap_presenter.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/shortcut_cheat_sheet.h"
#include "famc/widgets/timeline_widget.h"
#include "famc/widgets/vertex_info_panel.h"
#include "famc/widgets/vertex_picker.h"
#include "gui_test_support.h"
#include "view_test_support.h"

using famc::widgets::EncodeController;
using famc::widgets::InspectorWindow;

namespace {

famc::widgets::AnimationLoader NoLoader() {
  return famc::testing::FixedLoader(famc::NotFoundError("unused"));
}

}  // namespace

class InspectionDocksTest : public QObject {
  Q_OBJECT

 private:
  famc::Animation sphere_ = famc::testing::MakeRipplingSphere(24, 32, 24);

  bool ShowEncoded(InspectorWindow& window) {
    QSignalSpy ready(window.encodeController(), &EncodeController::resultReady);
    if (!famc::testing::ShowAndWait(window, QSize(1300, 760))) return false;
    if (!window.session()->setOriginal(famc::testing::Shared(sphere_)).ok()) return false;
    return ready.wait(30000);
  }

 private slots:
  void initTestCase() {
    QApplication::setOrganizationName("famc-tests");
    QApplication::setApplicationName("inspection-docks-test");
  }

  void histogramCountsEveryVertexOfTheFrame() {
    InspectorWindow window(NoLoader());
    QVERIFY(ShowEncoded(window));
    famc::widgets::ErrorHistogram* histogram = window.errorHistogram();
    QCOMPARE(histogram->valueCount(), int64_t{sphere_.vertex_count});
    int64_t total = histogram->underflow() + histogram->overflow();
    for (int64_t count : histogram->binCounts()) total += count;
    QCOMPARE(total, int64_t{sphere_.vertex_count});
  }

  void histogramFollowsTheFrame() {
    InspectorWindow window(NoLoader());
    QVERIFY(ShowEncoded(window));
    const auto& outcome = *window.encodeController()->lastResult();
    famc::widgets::HeatmapSettings settings;
    settings.quantity = famc::widgets::HeatmapQuantity::kDisplacement;
    bool differs = false;
    for (int frame = 1; frame < sphere_.frame_count && !differs; ++frame) {
      window.timeline()->setFrame(frame);
      const std::vector<float> values =
          famc::widgets::HeatmapValues(outcome, settings.quantity, frame);
      famc::widgets::ErrorHistogram reference;
      reference.setValues(values, famc::widgets::HeatmapRange(outcome, settings, frame));
      QCOMPARE(window.errorHistogram()->binCounts(), reference.binCounts());
      window.timeline()->setFrame(0);
      differs = window.errorHistogram()->binCounts() != reference.binCounts();
      window.timeline()->setFrame(frame);
    }
    QVERIFY(differs);
  }

  void timelineShowsThePerFrameErrorCurve() {
    InspectorWindow window(NoLoader());
    QVERIFY(ShowEncoded(window));
    const std::vector<float>& curve = window.timeline()->errorCurveStrip()->values();
    QCOMPARE(static_cast<int>(curve.size()), sphere_.frame_count);
    QVERIFY(*std::max_element(curve.begin(), curve.end()) > 0);
  }

  void clickingAVertexShowsItInTheVertexDock() {
    InspectorWindow window(NoLoader());
    QVERIFY(ShowEncoded(window));
    famc::widgets::AnimationView* view = window.decodedView();
    view->camera()->SetPosition(0, 0, 8);
    view->camera()->SetFocalPoint(0, 0, 0);
    view->camera()->SetViewUp(0, 1, 0);
    view->renderer()->ResetCameraClippingRange();
    QTest::qWait(50);
    // The pole on +y faces up; pick a vertex on the ring nearest the camera (+z side).
    int target = -1;
    double best_z = -1e9;
    for (int v = 0; v < sphere_.vertex_count; ++v) {
      const float* p = view->animation()->position(0, v);
      if (p[2] > best_z && std::abs(p[1]) < 0.2) best_z = p[2], target = v;
    }
    QSignalSpy picked(window.vertexPicker(), &famc::widgets::VertexPicker::vertexPicked);
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier,
                      famc::testing::ScreenPosition(*view, target));
    QTRY_COMPARE(picked.count(), 1);
    const int vertex = picked.at(0).at(0).toInt();
    famc::widgets::VertexInfoPanel* panel = window.vertexInfoPanel();
    QCOMPARE(panel->vertex(), vertex);
    QCOMPARE(panel->text(famc::widgets::VertexInfoPanel::Field::kVertexId),
             QString::number(vertex));
    QVERIFY(panel->text(famc::widgets::VertexInfoPanel::Field::kDisplacement) != "-");
    QCOMPARE(static_cast<int>(panel->errorCurve()->values().size()), sphere_.frame_count);
    window.timeline()->setFrame(5);
    QCOMPARE(panel->frame(), 5);
  }

  void tenFrameAndEndShortcutsMoveTheTimeline() {
    InspectorWindow window(NoLoader());
    QVERIFY(ShowEncoded(window));
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QTest::keyClick(&window, Qt::Key_Up);
    QCOMPARE(window.timeline()->frame(), 10);
    QTest::keyClick(&window, Qt::Key_End);
    QCOMPARE(window.timeline()->frame(), sphere_.frame_count - 1);
    QTest::keyClick(&window, Qt::Key_Down);
    QCOMPARE(window.timeline()->frame(), sphere_.frame_count - 11);
    QTest::keyClick(&window, Qt::Key_Home);
    QCOMPARE(window.timeline()->frame(), 0);
    QCOMPARE(window.decodedView()->frame(), 0);
  }

  void arrowsInADockSpinBoxStayThere() {
    InspectorWindow window(NoLoader());
    QVERIFY(ShowEncoded(window));
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QSpinBox* qr = window.encodePanel()->qrSpinBox();
    const int before = qr->value();
    qr->setFocus();
    QTRY_VERIFY(qr->hasFocus());
    QTest::keyClick(qr, Qt::Key_Up);
    QCOMPARE(qr->value(), before + 1);
    QCOMPARE(window.timeline()->frame(), 0);
    window.decodedView()->setFocus();
    QTRY_VERIFY(window.decodedView()->hasFocus());
    QTest::keyClick(window.decodedView(), Qt::Key_Up);
    QCOMPARE(window.timeline()->frame(), 10);
  }

  void f1OpensTheShortcutCheatSheet() {
    InspectorWindow window(NoLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(1300, 760)));
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QTest::keyClick(&window, Qt::Key_F1);
    auto* sheet = window.findChild<famc::widgets::ShortcutCheatSheet*>("shortcutCheatSheet");
    QVERIFY(sheet != nullptr);
    QTRY_VERIFY(sheet->isVisible());
    QStringList descriptions;
    for (QAction* action : sheet->listedActions()) {
      descriptions << famc::widgets::ShortcutCheatSheet::DescriptionOf(*action);
    }
    for (const char* expected : {"Play / Pause", "Forward 10 Frames", "Last Frame",
                                 "Flip Original / Decoded", "Save Viewpoint"}) {
      QVERIFY2(descriptions.contains(expected), expected);
    }
  }
};

QTEST_MAIN(InspectionDocksTest)
#include "inspection_docks_test.moc"
