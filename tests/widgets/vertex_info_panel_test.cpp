// VertexInfoPanel on a real EncodeOutcome of a rippling sphere (EncodeController: encode, decode,
// AnalyzeError): id, positions to 3 decimals, per-vertex errors, cluster, w0 and the error curve,
// all following setFrame; no outcome and out-of-range vertices.
#include <QLabel>
#include <QTest>
#include <algorithm>
#include <memory>

#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/vertex_info_panel.h"
#include "gui_test_support.h"

using famc::widgets::EncodeController;
using famc::widgets::EncodeOutcome;
using famc::widgets::VertexInfoPanel;
using Field = famc::widgets::VertexInfoPanel::Field;

namespace {

QString Position(const float* p) {
  return QString("(%1, %2, %3)")
      .arg(QString::number(p[0], 'f', 3), QString::number(p[1], 'f', 3),
           QString::number(p[2], 'f', 3));
}

}  // namespace

class VertexInfoPanelTest : public QObject {
  Q_OBJECT

 private:
  std::shared_ptr<const famc::Animation> sphere_ =
      std::make_shared<const famc::Animation>(famc::testing::MakeRipplingSphere(12, 16, 6));
  std::shared_ptr<const EncodeOutcome> outcome_;
  static constexpr int kVertex = 37;

  std::unique_ptr<VertexInfoPanel> MakePanel(bool with_outcome = true) {
    auto panel = std::make_unique<VertexInfoPanel>();
    panel->setOriginal(sphere_);
    if (with_outcome) panel->setOutcome(outcome_);
    panel->setVertex(kVertex);
    return panel;
  }

 private slots:
  void initTestCase() {
    EncodeController controller;
    controller.setOriginal(sphere_);
    famc::EncoderOptions options;
    options.qr = 5;  // coarse: clearly non-zero errors
    const int64_t id = controller.requestEncode(options);
    QVERIFY(id > 0);
    QVERIFY(QTest::qWaitFor(
        [&] { return controller.lastResult() && controller.lastResult()->request_id == id; },
        60000));
    outcome_ = controller.lastResult();
    QCOMPARE(outcome_->maps.vertex_count, sphere_->vertex_count);
  }

  void showsTheVertexId() {
    auto panel = MakePanel();
    QCOMPARE(panel->text(Field::kVertexId), QString::number(kVertex));
    QCOMPARE(panel->findChild<QLabel*>("vertexIdValue")->text(), QString::number(kVertex));
  }

  void positionsMatchTheAnimationsToThreeDecimals() {
    auto panel = MakePanel();
    panel->setFrame(2);
    QCOMPARE(panel->text(Field::kOriginalPosition), Position(sphere_->position(2, kVertex)));
    QCOMPARE(panel->text(Field::kDecodedPosition),
             Position(outcome_->decoded->position(2, kVertex)));
  }

  void errorValuesComeFromTheMaps() {
    auto panel = MakePanel();
    panel->setFrame(3);
    const auto& maps = outcome_->maps;
    QCOMPARE(panel->text(Field::kDisplacement),
             QString::number(maps.At(maps.displacement, 3, kVertex), 'g', 4));
    QCOMPARE(panel->text(Field::kLocalSted),
             QString::number(maps.At(maps.local_sted, 3, kVertex), 'g', 4));
    QCOMPARE(panel->text(Field::kTemporalError),
             QString::number(maps.At(maps.temporal_ted, 3, kVertex), 'g', 4));
  }

  void clusterAndWeightComeFromTheOutcome() {
    auto panel = MakePanel();
    const int32_t cluster = outcome_->partition[kVertex];
    const auto size = std::count(outcome_->partition.begin(), outcome_->partition.end(), cluster);
    QCOMPARE(panel->text(Field::kCluster), QString("%1 (%2 vertices)").arg(cluster).arg(size));
    QCOMPARE(panel->text(Field::kOwnWeight),
             QString::number(outcome_->own_weight[kVertex], 'f', 3));
  }

  void valuesChangeWithTheFrame() {
    auto panel = MakePanel();
    panel->setFrame(0);
    const QString original0 = panel->text(Field::kOriginalPosition);
    const QString decoded0 = panel->text(Field::kDecodedPosition);
    panel->setFrame(4);
    QCOMPARE(panel->frame(), 4);
    QVERIFY(panel->text(Field::kOriginalPosition) != original0);  // the sphere slides along x
    QVERIFY(panel->text(Field::kDecodedPosition) != decoded0);
    QCOMPARE(panel->text(Field::kOriginalPosition), Position(sphere_->position(4, kVertex)));
    QCOMPARE(panel->errorCurve()->currentFrame(), 4);
  }

  void otherVertexShowsItsOwnValues() {
    auto panel = MakePanel();
    panel->setVertex(3);
    QCOMPARE(panel->text(Field::kVertexId), QString("3"));
    QCOMPARE(panel->text(Field::kOriginalPosition), Position(sphere_->position(0, 3)));
  }

  void curveHoldsTheDisplacementOfEveryFrame() {
    auto panel = MakePanel();
    const auto& curve = panel->errorCurve()->values();
    QCOMPARE(static_cast<int>(curve.size()), sphere_->frame_count);
    for (int f = 0; f < sphere_->frame_count; ++f) {
      QCOMPARE(curve[f], outcome_->maps.At(outcome_->maps.displacement, f, kVertex));
    }
    QVERIFY(std::any_of(curve.begin(), curve.end(), [](float v) { return v > 0; }));
  }

  void curvePaintsTheFrameMarker() {
    auto panel = MakePanel();
    auto* curve = panel->errorCurve();
    curve->resize(240, 80);
    panel->setFrame(1);
    const QImage at1 = curve->grab().toImage();
    panel->setFrame(5);
    const QImage at5 = curve->grab().toImage();
    QVERIFY(curve->frameX(5) > curve->frameX(1));
    QVERIFY(famc::testing::CountDifferentPixels(at1, at5) > 0);
  }

  void withoutOutcomeShowsPositionsOnly() {
    auto panel = MakePanel(false);
    QCOMPARE(panel->text(Field::kOriginalPosition), Position(sphere_->position(0, kVertex)));
    QCOMPARE(panel->text(Field::kDecodedPosition), QString("-"));
    QCOMPARE(panel->text(Field::kDisplacement), QString("-"));
    QCOMPARE(panel->text(Field::kCluster), QString("-"));
    QCOMPARE(panel->text(Field::kOwnWeight), QString("-"));
    QVERIFY(panel->errorCurve()->values().empty());
  }

  void outOfRangeVertexClears() {
    auto panel = MakePanel();
    panel->setVertex(sphere_->vertex_count);
    QCOMPARE(panel->text(Field::kVertexId), QString("-"));
    QCOMPARE(panel->text(Field::kOriginalPosition), QString("-"));
    QCOMPARE(panel->text(Field::kCluster), QString("-"));
    QVERIFY(panel->errorCurve()->values().empty());
    panel->setVertex(-1);
    QCOMPARE(panel->text(Field::kDecodedPosition), QString("-"));
  }

  void frameIsClamped() {
    auto panel = MakePanel();
    panel->setFrame(99);
    QCOMPARE(panel->frame(), sphere_->frame_count - 1);
    panel->setFrame(-4);
    QCOMPARE(panel->frame(), 0);
  }

  void clusterIsShownWhenTheOriginalComesLast() {
    VertexInfoPanel panel;
    panel.setOutcome(outcome_);
    panel.setVertex(kVertex);
    QCOMPARE(panel.text(Field::kCluster), QString("-"));  // no original yet
    panel.setOriginal(sphere_);
    QVERIFY(panel.text(Field::kCluster).startsWith(QString::number(outcome_->partition[kVertex])));
    QCOMPARE(static_cast<int>(panel.errorCurve()->values().size()), sphere_->frame_count);
  }

  void clearingTheOriginalClears() {
    auto panel = MakePanel();
    panel->setOriginal(nullptr);
    QCOMPARE(panel->text(Field::kVertexId), QString("-"));
    QVERIFY(panel->errorCurve()->values().empty());
  }

  void followsTheSessionsSelectionFrameAndOutcome() {
    famc::widgets::InspectionSession session;
    QVERIFY(session.setOriginal(sphere_).ok());
    VertexInfoPanel panel;
    panel.setSession(&session);
    QCOMPARE(panel.text(Field::kVertexId), QString("-"));
    session.setSelectedVertex(kVertex);
    QCOMPARE(panel.vertex(), kVertex);
    QCOMPARE(panel.text(Field::kDisplacement), QString("-"));  // no outcome yet
    QVERIFY(session.setOutcome(outcome_).ok());
    QVERIFY(panel.text(Field::kDisplacement) != "-");
    QCOMPARE(static_cast<int>(panel.errorCurve()->values().size()), sphere_->frame_count);
    session.setFrame(4);
    QCOMPARE(panel.frame(), 4);
    QCOMPARE(panel.errorCurve()->currentFrame(), 4);
    QVERIFY(session.setOriginal(sphere_).ok());  // a new original clears the selection
    QCOMPARE(panel.vertex(), -1);
    QCOMPARE(panel.frame(), 0);
    QCOMPARE(panel.text(Field::kVertexId), QString("-"));
  }

  void mismatchedOutcomeDoesNotCrash() {
    auto small = std::make_shared<EncodeOutcome>();
    small->partition = {0, 1};
    small->own_weight = {1.0f};
    small->maps.frame_count = 1;
    small->maps.vertex_count = 2;  // maps hold no values at all
    auto panel = MakePanel(false);
    panel->setOutcome(small);
    QCOMPARE(panel->text(Field::kCluster), QString("-"));
    QCOMPARE(panel->text(Field::kDisplacement), QString("-"));
    QCOMPARE(panel->text(Field::kDecodedPosition), QString("-"));
    panel->setVertex(1);
    QCOMPARE(panel->text(Field::kCluster), QString("1 (1 vertices)"));
    QCOMPARE(panel->text(Field::kOwnWeight), QString("-"));
  }
};

QTEST_MAIN(VertexInfoPanelTest)
#include "vertex_info_panel_test.moc"
