// ReadoutsPanel and ChunkBarWidget: figures of an EncodeOutcome, stacked bar proportions.
#include <QLabel>
#include <QTest>

#include "famc/widgets/chunk_bar_widget.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/readouts_panel.h"
#include "gui_test_support.h"

using famc::widgets::ChunkBarWidget;
using famc::widgets::ReadoutsPanel;

class ReadoutsPanelTest : public QObject {
  Q_OBJECT

 private:
  static famc::widgets::EncodeOutcome Outcome() {
    famc::widgets::EncodeOutcome outcome;
    outcome.stats.bytes = 4321;
    outcome.stats.bpfv = 1.234;
    outcome.stats.bpfv_no_key = 0.567;
    outcome.stats.clusters = 17;
    outcome.stats.seconds = 0.25;
    outcome.stats.chunk_bytes.header = 100;
    outcome.stats.chunk_bytes.key_frame = 300;
    outcome.stats.chunk_bytes.residuals = 600;
    outcome.decode_seconds = 0.05;
    outcome.measures.kg = 0.4321;
    outcome.measures.sted = 0.02;
    outcome.measures.sted_s = 0.015;
    outcome.measures.sted_t = 12.5;
    return outcome;
  }

 private slots:
  void showsTheFigures() {
    ReadoutsPanel panel;
    panel.setOutcome(Outcome());
    QVERIFY(panel.bytesLabel()->text().contains("4321"));
    QCOMPARE(panel.bpfvLabel()->text(), QString("1.2340"));
    QCOMPARE(panel.bpfvNoKeyLabel()->text(), QString("0.5670"));
    QVERIFY(panel.kgLabel()->text().startsWith("0.4321"));
    QVERIFY(panel.stedLabel()->text().contains("0.015"));
    QVERIFY(panel.stedLabel()->text().contains("12.5"));
    QVERIFY(panel.timesLabel()->text().contains("encode 250 ms"));
    QVERIFY(panel.timesLabel()->text().contains("decode 50 ms"));
    QCOMPARE(panel.clustersLabel()->text(), QString("17"));
  }

  void clearShowsDashes() {
    ReadoutsPanel panel;
    panel.setOutcome(Outcome());
    panel.clear();
    QVERIFY(!panel.bpfvLabel()->text().contains("1.234"));
    QCOMPARE(panel.chunkBar()->chunkValues()[1], uint64_t{0});
  }

  void followsTheSessionsOutcome() {
    famc::widgets::InspectionSession session;
    const auto sphere = famc::testing::Shared(famc::testing::MakeRipplingSphere(6, 8, 3));
    QVERIFY(session.setOriginal(sphere).ok());
    auto outcome = std::make_shared<famc::widgets::EncodeOutcome>(Outcome());
    outcome->decoded = sphere;
    QVERIFY(session.setOutcome(outcome).ok());
    ReadoutsPanel panel;
    panel.setSession(&session);  // shows the outcome the session already has
    QCOMPARE(panel.bpfvLabel()->text(), QString("1.2340"));
    QVERIFY(session.setOriginal(sphere).ok());  // a new original drops the outcome
    QVERIFY(!panel.bpfvLabel()->text().contains("1.234"));
    outcome->stats.bpfv = 2.5;
    QVERIFY(session.setOutcome(outcome).ok());
    QCOMPARE(panel.bpfvLabel()->text(), QString("2.5000"));
  }

  void chunkBarSegmentsAreProportional() {
    ChunkBarWidget bar;
    QVERIFY(famc::testing::ShowAndWait(bar, QSize(400, 70)));
    bar.setChunkBytes(Outcome().stats.chunk_bytes);
    QCOMPARE(bar.segmentRect(0).width(), 40);   // header 10 %
    QCOMPARE(bar.segmentRect(1).width(), 120);  // key frame 30 %
    QCOMPARE(bar.segmentRect(6).width(), 240);  // residuals 60 %
    QVERIFY(bar.segmentRect(4).isEmpty());      // transforms: no bytes
    QCOMPARE(bar.segmentRect(6).right(), 399);
    QVERIFY(bar.toolTip().contains("residuals: 600 bytes"));
  }

  void chunkBarTooltipNamesTheKeyFrameParts() {
    ChunkBarWidget bar;
    famc::KeyFrameInfo key;
    key.draco_bytes = 200;
    key.order_bytes = 90;
    bar.setChunkBytes(Outcome().stats.chunk_bytes, key);
    QVERIFY(bar.toolTip().contains("Draco (connectivity + positions): 200 bytes"));
    QVERIFY(bar.toolTip().contains("order: 90 bytes"));
    key.order_vertex_bytes = 30;
    key.order_triangle_bytes = 60;
    bar.setChunkBytes(Outcome().stats.chunk_bytes, key);
    QVERIFY(bar.toolTip().contains("vertex order: 30 bytes"));
    QVERIFY(bar.toolTip().contains("triangle order: 60 bytes"));
    key.order_triangle_bytes = 0;
    key.triangle_order = famc::TriangleOrder::kCodec;
    bar.setChunkBytes(Outcome().stats.chunk_bytes, key);
    QVERIFY(bar.toolTip().contains("triangle order: the codec's"));
    key.vertex_order = famc::VertexOrder::kCodec;
    key.order_bytes = 0;
    bar.setChunkBytes(Outcome().stats.chunk_bytes, key);
    QVERIFY(bar.toolTip().contains("order: the codec's"));
  }

  void chunkBarPaintsChunkColours() {
    ChunkBarWidget bar;
    QVERIFY(famc::testing::ShowAndWait(bar, QSize(400, 70)));
    bar.setChunkBytes(Outcome().stats.chunk_bytes);
    const QImage image = bar.grab().toImage();
    const QPoint residual_centre = bar.segmentRect(6).center();
    QCOMPARE(QColor(image.pixel(residual_centre)).rgb(), ChunkBarWidget::chunkColour(6).rgb());
    const QPoint key_centre = bar.segmentRect(1).center();
    QCOMPARE(QColor(image.pixel(key_centre)).rgb(), ChunkBarWidget::chunkColour(1).rgb());
  }
};

QTEST_MAIN(ReadoutsPanelTest)
#include "readouts_panel_test.moc"
