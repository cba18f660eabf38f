// HeatmapPanel: controls map to HeatmapSettings; fixed bounds only enabled for the fixed policy.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QTest>

#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/heatmap_panel.h"
#include "gui_test_support.h"

using namespace famc::widgets;

class HeatmapPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void defaultsToPlainSurfaceAndGlobalRange() {
    HeatmapPanel panel;
    QVERIFY(panel.settings() == HeatmapSettings{});
    QVERIFY(!panel.fixedMinBox()->isEnabled());
  }

  void choosingAQuantityEmitsSettings() {
    HeatmapPanel panel;
    QSignalSpy changed(&panel, &HeatmapPanel::settingsChanged);
    panel.quantityBox()->setCurrentIndex(
        panel.quantityBox()->findData(static_cast<int>(HeatmapQuantity::kClusterId)));
    QCOMPARE(changed.count(), 1);
    QVERIFY(panel.settings().quantity == HeatmapQuantity::kClusterId);
    panel.bordersBox()->setChecked(true);
    panel.reversedBox()->setChecked(true);
    QCOMPARE(changed.count(), 3);
    QVERIFY(panel.settings().cluster_borders && panel.settings().reversed);
  }

  void fixedPolicyEnablesBounds() {
    HeatmapPanel panel;
    panel.rangePolicyBox()->setCurrentIndex(
        panel.rangePolicyBox()->findData(static_cast<int>(RangePolicy::kFixed)));
    QVERIFY(panel.fixedMinBox()->isEnabled() && panel.fixedMaxBox()->isEnabled());
    panel.fixedMaxBox()->setValue(0.25);
    QCOMPARE(panel.settings().fixed_max, 0.25);
    QVERIFY(panel.settings().range == RangePolicy::kFixed);
  }

  void setSettingsEmitsNothing() {
    HeatmapPanel panel;
    QSignalSpy changed(&panel, &HeatmapPanel::settingsChanged);
    HeatmapSettings s;
    s.quantity = HeatmapQuantity::kTemporalError;
    s.range = RangePolicy::kSymmetric;
    panel.setSettings(s);
    QCOMPARE(changed.count(), 0);
    QVERIFY(panel.settings() == s);
  }

  void showsTheRangeInUse() {
    HeatmapPanel panel;
    panel.showRange(0.001, 0.5);
    QCOMPARE(panel.rangeLabel()->text(), QString("0.001 .. 0.5"));
  }

  void userChangesSetTheSessionAndTheSessionSetsThePanel() {
    InspectionSession session;
    HeatmapPanel panel;
    panel.setSession(&session);
    int changes = 0;
    connect(&session, &InspectionSession::heatmapChanged, &panel, [&] { ++changes; });
    panel.quantityBox()->setCurrentIndex(
        panel.quantityBox()->findData(static_cast<int>(HeatmapQuantity::kLocalSted)));
    QCOMPARE(changes, 1);
    QVERIFY(session.heatmap().quantity == HeatmapQuantity::kLocalSted);
    HeatmapSettings borders = session.heatmap();
    borders.cluster_borders = true;
    session.setHeatmap(borders);  // e.g. a report restoring the choice
    QVERIFY(panel.bordersBox()->isChecked());
    QCOMPARE(changes, 2);  // the panel did not echo the change back
  }

  void showsTheSessionsRangeWhileAQuantityIsShown() {
    InspectionSession session;
    const auto sphere = famc::testing::Shared(famc::testing::MakeRipplingSphere(8, 12, 4));
    QVERIFY(session.setOriginal(sphere).ok());
    QVERIFY(session.setOutcome(famc::testing::SyntheticOutcome(sphere)).ok());
    HeatmapPanel panel;
    panel.setSession(&session);
    QVERIFY(panel.rangeLabel()->text().isEmpty());  // no quantity shown
    HeatmapSettings settings;
    settings.quantity = HeatmapQuantity::kClusterId;
    session.setHeatmap(settings);
    QCOMPARE(panel.rangeLabel()->text(), QString("-0.5 .. 1.5"));
  }
};

QTEST_MAIN(HeatmapPanelTest)
#include "heatmap_panel_test.moc"
