// Heatmap colours, cluster border edges, and the presenter on two views following a session: one
// range for both, categorical cluster colours, low- and high-error vertices coloured differently
// (the values and ranges are tested without a display in tests/inspector_core).
#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <QTest>
#include <tuple>

#include "famc/widgets/animation_view.h"
#include "famc/widgets/cluster_borders.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/heatmap.h"
#include "famc/widgets/heatmap_presenter.h"
#include "gui_test_support.h"

using namespace famc::widgets;

namespace {

// Two views showing `animation`, a session with SyntheticOutcome(animation) and the presenter
// following it (no heatmap chosen yet).
struct PresenterFixture {
  explicit PresenterFixture(const std::shared_ptr<const famc::Animation>& animation) {
    ok = left.setAnimation(animation).ok() && right.setAnimation(animation).ok() &&
         session.setOriginal(animation).ok() &&
         session.setOutcome(famc::testing::SyntheticOutcome(animation)).ok();
    presenter.setSession(&session);
  }
  AnimationView left, right;
  InspectionSession session;
  HeatmapPresenter presenter{&left, &right};
  bool ok = false;
};

HeatmapSettings Showing(HeatmapQuantity quantity, RangePolicy range = RangePolicy::kGlobal) {
  HeatmapSettings settings;
  settings.quantity = quantity;
  settings.range = range;
  return settings;
}

}  // namespace

class HeatmapTest : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<const famc::Animation> sphere_ =
      std::make_shared<const famc::Animation>(famc::testing::MakeRipplingSphere(24, 32, 4));

 private slots:
  void clusterColoursDiffer() {
    QVERIFY(ClusterColour(0) != ClusterColour(1));
    QVERIFY(HeatmapColour(0.0).blue() > HeatmapColour(0.0).red());
    QVERIFY(HeatmapColour(1.0).red() > HeatmapColour(1.0).blue());
    QCOMPARE(HeatmapColour(0.0, /*reversed=*/true), HeatmapColour(1.0));
  }

  void borderEdgesJoinDifferentClusters() {
    const std::vector<famc::Triangle> triangles = {{0, 1, 2}, {1, 3, 2}};
    const std::vector<int32_t> partition = {0, 0, 1, 1};
    const auto edges = ClusterBorderEdges(triangles, partition);
    // 0-2, 1-2 and 1-3 cross clusters; 0-1 and 2-3 do not; 1-2 is shared and listed once.
    const std::vector<std::array<int32_t, 2>> expected = {{0, 2}, {1, 2}, {1, 3}};
    QCOMPARE(edges, expected);
    QVERIFY(ClusterBorderEdges(triangles, std::vector<int32_t>(4, 3)).empty());
  }

  void presenterUsesOneRangeOnBothViews() {
    PresenterFixture f(sphere_);
    QVERIFY(f.ok);
    auto [left, right, session, presenter] = std::tie(f.left, f.right, f.session, f.presenter);
    QVERIFY(!left.hasPointScalars() && !right.hasPointScalars());  // no quantity chosen yet
    session.setHeatmap(Showing(HeatmapQuantity::kDisplacement));
    QVERIFY(left.hasPointScalars() && right.hasPointScalars());
    double a[2], b[2];
    left.lookupTable()->GetTableRange(a);
    right.lookupTable()->GetTableRange(b);
    QCOMPARE(a[0], b[0]);
    QCOMPARE(a[1], b[1]);
    QCOMPARE(a[1], presenter.currentRange().max);
    QVERIFY(presenter.currentRange() == session.heatmapRange());
    QVERIFY(QString(right.scalarBar()->GetTitle()).contains("Displacement"));
    session.setHeatmap(Showing(HeatmapQuantity::kNone));
    QVERIFY(!left.hasPointScalars() && !right.hasPointScalars());
  }

  void reversedMapSwapsEndColours() {
    PresenterFixture f(sphere_);
    QVERIFY(f.ok);
    auto [left, right, session, presenter] = std::tie(f.left, f.right, f.session, f.presenter);
    HeatmapSettings settings = Showing(HeatmapQuantity::kDisplacement);
    session.setHeatmap(settings);
    double low[3], reversed_low[3];
    right.lookupTable()->GetColor(presenter.currentRange().min, low);
    settings.reversed = true;
    session.setHeatmap(settings);
    right.lookupTable()->GetColor(presenter.currentRange().min, reversed_low);
    QVERIFY(low[2] > low[0]);                    // blue at the low end
    QVERIFY(reversed_low[0] > reversed_low[2]);  // red at the low end when reversed
  }

  void bordersToggleOnBothViews() {
    PresenterFixture f(sphere_);
    QVERIFY(f.ok);
    auto [left, right, session, presenter] = std::tie(f.left, f.right, f.session, f.presenter);
    QVERIFY(presenter.borders(0)->edgeCount() > 0);
    QCOMPARE(presenter.borders(1)->edgeCount(), presenter.borders(0)->edgeCount());
    QVERIFY(!presenter.borders(1)->actor()->GetVisibility());
    HeatmapSettings settings;
    settings.cluster_borders = true;
    session.setHeatmap(settings);
    QVERIFY(presenter.borders(0)->actor()->GetVisibility());
    QVERIFY(presenter.borders(1)->actor()->GetVisibility());
  }

  void presenterFollowsTheSessionsFrame() {
    PresenterFixture f(sphere_);
    QVERIFY(f.ok);
    auto [left, right, session, presenter] = std::tie(f.left, f.right, f.session, f.presenter);
    session.setHeatmap(Showing(HeatmapQuantity::kDisplacement));
    const ScalarRange global = presenter.currentRange();
    session.setFrame(2);
    auto* shown =
        vtkFloatArray::SafeDownCast(right.surface()->GetPointData()->GetArray("famc_scalars"));
    QVERIFY(shown != nullptr);
    const std::vector<float> expected =
        HeatmapValues(*session.outcome(), HeatmapQuantity::kDisplacement, 2);
    QCOMPARE(shown->GetValue(5), expected[5]);
    QVERIFY(presenter.currentRange() == global);  // the global range does not follow the frame
    session.setHeatmap(Showing(HeatmapQuantity::kDisplacement, RangePolicy::kPerFrame));
    session.setFrame(1);
    QVERIFY(presenter.currentRange() == session.heatmapRange());
    QVERIFY(presenter.currentRange().max < global.max);
  }

  void lowAndHighErrorVerticesRenderDifferently() {
    AnimationView view, other;
    QVERIFY(famc::testing::ShowAndWait(view, QSize(320, 240)));
    QVERIFY(view.setAnimation(sphere_).ok());
    QVERIFY(other.setAnimation(sphere_).ok());
    std::array<AnimationView*, 1> views = {&view};
    ResetCameraToAnimations(views);
    InspectionSession session;
    QVERIFY(session.setOriginal(sphere_).ok());
    QVERIFY(session.setOutcome(famc::testing::SyntheticOutcome(sphere_)).ok());
    HeatmapPresenter presenter(&other, &view);
    presenter.setSession(&session);
    // Frame 0 spans the whole colour map under the per-frame policy.
    session.setHeatmap(Showing(HeatmapQuantity::kDisplacement, RangePolicy::kPerFrame));
    const QImage image = view.screenshot();
    // The camera looks along -z by default: the sphere's -x side (low error) is on the left.
    const int y = image.height() / 2;
    const QColor low = image.pixelColor(image.width() * 35 / 100, y);
    const QColor high = image.pixelColor(image.width() * 65 / 100, y);
    QVERIFY2(low.blue() > low.red(), qPrintable(low.name()));
    QVERIFY2(high.red() > high.blue(), qPrintable(high.name()));
  }
};

QTEST_MAIN(HeatmapTest)
#include "heatmap_test.moc"
