// Heatmap values and ranges, cluster border edges, and the presenter on two views: one range
// for both, categorical cluster colours, low- and high-error vertices coloured differently.
#include <vtkActor.h>
#include <vtkLookupTable.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <QTest>

#include "famc/widgets/animation_view.h"
#include "famc/widgets/cluster_borders.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/heatmap.h"
#include "famc/widgets/heatmap_presenter.h"
#include "gui_test_support.h"

using namespace famc::widgets;

namespace {

// An outcome for `animation` whose displacement error grows with x (vertex v's error in frame
// f is (x + 2) * (f + 1)), two clusters split at x = 0 and w0 = 0.5 everywhere.
std::shared_ptr<EncodeOutcome> SyntheticOutcome(const std::shared_ptr<const famc::Animation>& a) {
  auto outcome = std::make_shared<EncodeOutcome>();
  outcome->decoded = a;
  outcome->stats.clusters = 2;
  outcome->maps.frame_count = a->frame_count;
  outcome->maps.vertex_count = a->vertex_count;
  const size_t n = static_cast<size_t>(a->frame_count) * a->vertex_count;
  outcome->maps.displacement.resize(n);
  outcome->maps.local_sted.assign(n, 0.25f);
  outcome->maps.temporal_ted.assign(n, 0.0f);
  for (int f = 0; f < a->frame_count; ++f) {
    for (int v = 0; v < a->vertex_count; ++v) {
      outcome->maps.displacement[static_cast<size_t>(f) * a->vertex_count + v] =
          static_cast<float>((a->position(0, v)[0] + 2.0) * (f + 1));
    }
  }
  outcome->partition.resize(a->vertex_count);
  for (int v = 0; v < a->vertex_count; ++v) outcome->partition[v] = a->position(0, v)[0] > 0;
  outcome->own_weight.assign(a->vertex_count, 0.5f);
  return outcome;
}

}  // namespace

class HeatmapTest : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<const famc::Animation> sphere_ =
      std::make_shared<const famc::Animation>(famc::testing::MakeRipplingSphere(24, 32, 4));

 private slots:
  void valuesFollowTheFrame() {
    const auto outcome = SyntheticOutcome(sphere_);
    const auto f0 = HeatmapValues(*outcome, HeatmapQuantity::kDisplacement, 0);
    const auto f1 = HeatmapValues(*outcome, HeatmapQuantity::kDisplacement, 1);
    QCOMPARE(static_cast<int>(f0.size()), sphere_->vertex_count);
    QCOMPARE(f1[5], 2.0f * f0[5]);
    QCOMPARE(HeatmapValues(*outcome, HeatmapQuantity::kDisplacement, 99),
             HeatmapValues(*outcome, HeatmapQuantity::kDisplacement, 3));  // clamped
    QVERIFY(HeatmapValues(*outcome, HeatmapQuantity::kNone, 0).empty());
    QCOMPARE(HeatmapValues(*outcome, HeatmapQuantity::kOwnWeight, 2)[7], 0.5f);
  }

  void rangePolicies() {
    const auto outcome = SyntheticOutcome(sphere_);
    HeatmapSettings settings;
    settings.quantity = HeatmapQuantity::kDisplacement;
    const ScalarRange global = HeatmapRange(*outcome, settings, 0);
    settings.range = RangePolicy::kPerFrame;
    const ScalarRange frame0 = HeatmapRange(*outcome, settings, 0);
    QVERIFY(global.max > frame0.max);  // the last frame has 4x the error of frame 0
    QCOMPARE(global.max, 4 * frame0.max);
    settings.range = RangePolicy::kSymmetric;
    const ScalarRange symmetric = HeatmapRange(*outcome, settings, 0);
    QCOMPARE(symmetric.min, -symmetric.max);
    QCOMPARE(symmetric.max, global.max);
    settings.range = RangePolicy::kFixed;
    settings.fixed_min = 0.5;
    settings.fixed_max = 0.2;  // swapped bounds are put in order
    const ScalarRange fixed = HeatmapRange(*outcome, settings, 0);
    QCOMPARE(fixed.min, 0.2);
    QCOMPARE(fixed.max, 0.5);
  }

  void constantValuesGiveNonEmptyRange() {
    const auto outcome = SyntheticOutcome(sphere_);
    HeatmapSettings settings;
    settings.quantity = HeatmapQuantity::kLocalSted;  // 0.25 everywhere
    const ScalarRange range = HeatmapRange(*outcome, settings, 0);
    QVERIFY(range.min < 0.25 && range.max > 0.25);
  }

  void clusterIdsUseOneSlotPerCluster() {
    const auto outcome = SyntheticOutcome(sphere_);
    HeatmapSettings settings;
    settings.quantity = HeatmapQuantity::kClusterId;
    const ScalarRange range = HeatmapRange(*outcome, settings, 0);
    QCOMPARE(range.min, -0.5);
    QCOMPARE(range.max, 1.5);
    QVERIFY(ClusterColour(0) != ClusterColour(1));
    QVERIFY(!HeatmapTitle(HeatmapQuantity::kDisplacement).isEmpty());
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
    AnimationView left, right;
    QVERIFY(left.setAnimation(sphere_).ok());
    QVERIFY(right.setAnimation(sphere_).ok());
    HeatmapPresenter presenter(&left, &right);
    presenter.setOutcome(SyntheticOutcome(sphere_));
    HeatmapSettings settings;
    settings.quantity = HeatmapQuantity::kDisplacement;
    presenter.setSettings(settings);
    QVERIFY(left.hasPointScalars() && right.hasPointScalars());
    double a[2], b[2];
    left.lookupTable()->GetTableRange(a);
    right.lookupTable()->GetTableRange(b);
    QCOMPARE(a[0], b[0]);
    QCOMPARE(a[1], b[1]);
    QCOMPARE(a[1], presenter.currentRange().max);
    QVERIFY(QString(right.scalarBar()->GetTitle()).contains("Displacement"));
    settings.quantity = HeatmapQuantity::kNone;
    presenter.setSettings(settings);
    QVERIFY(!left.hasPointScalars() && !right.hasPointScalars());
  }

  void reversedMapSwapsEndColours() {
    AnimationView left, right;
    QVERIFY(left.setAnimation(sphere_).ok());
    QVERIFY(right.setAnimation(sphere_).ok());
    HeatmapPresenter presenter(&left, &right);
    presenter.setOutcome(SyntheticOutcome(sphere_));
    HeatmapSettings settings;
    settings.quantity = HeatmapQuantity::kDisplacement;
    presenter.setSettings(settings);
    double low[3], reversed_low[3];
    right.lookupTable()->GetColor(presenter.currentRange().min, low);
    settings.reversed = true;
    presenter.setSettings(settings);
    right.lookupTable()->GetColor(presenter.currentRange().min, reversed_low);
    QVERIFY(low[2] > low[0]);                    // blue at the low end
    QVERIFY(reversed_low[0] > reversed_low[2]);  // red at the low end when reversed
  }

  void bordersToggleOnBothViews() {
    AnimationView left, right;
    QVERIFY(left.setAnimation(sphere_).ok());
    QVERIFY(right.setAnimation(sphere_).ok());
    HeatmapPresenter presenter(&left, &right);
    presenter.setOutcome(SyntheticOutcome(sphere_));
    QVERIFY(presenter.borders(0)->edgeCount() > 0);
    QCOMPARE(presenter.borders(1)->edgeCount(), presenter.borders(0)->edgeCount());
    QVERIFY(!presenter.borders(1)->actor()->GetVisibility());
    HeatmapSettings settings;
    settings.cluster_borders = true;
    presenter.setSettings(settings);
    QVERIFY(presenter.borders(0)->actor()->GetVisibility());
    QVERIFY(presenter.borders(1)->actor()->GetVisibility());
  }

  void lowAndHighErrorVerticesRenderDifferently() {
    AnimationView view, other;
    QVERIFY(famc::testing::ShowAndWait(view, QSize(320, 240)));
    QVERIFY(view.setAnimation(sphere_).ok());
    QVERIFY(other.setAnimation(sphere_).ok());
    std::array<AnimationView*, 1> views = {&view};
    ResetCameraToAnimations(views);
    HeatmapPresenter presenter(&other, &view);
    presenter.setOutcome(SyntheticOutcome(sphere_));
    HeatmapSettings settings;
    settings.quantity = HeatmapQuantity::kDisplacement;
    settings.range = RangePolicy::kPerFrame;  // frame 0 spans the whole colour map
    presenter.setSettings(settings);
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
