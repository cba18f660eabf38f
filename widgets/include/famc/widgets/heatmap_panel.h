// famc/widgets/heatmap_panel.h: controls for HeatmapSettings.
//
// Colour by (none, displacement error, local STED sigma, temporal error, cluster id, weight w0),
// range policy (global, per frame, fixed, symmetric) with the fixed bounds, a reverse-colour-map
// check box and a cluster-borders check box. Every user change emits settingsChanged() once;
// setSettings() emits nothing. showRange() displays the range in use. Following an
// InspectionSession (setSession), user changes set the session's heatmap choice, and the
// controls and the range read-out show the session's. GUI thread only.
#pragma once

#include <QWidget>

#include "famc/widgets/heatmap.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace famc::widgets {

class InspectionSession;

class HeatmapPanel : public QWidget {
  Q_OBJECT

 public:
  explicit HeatmapPanel(QWidget* parent = nullptr);

  HeatmapSettings settings() const;
  void setSettings(const HeatmapSettings& settings);
  void showRange(double min_value, double max_value);
  // Follows `session` (not owned; must outlive the panel) and shows its choice. Call once.
  void setSession(InspectionSession* session);

  QComboBox* quantityBox() const { return quantity_; }
  QComboBox* rangePolicyBox() const { return range_policy_; }
  QDoubleSpinBox* fixedMinBox() const { return fixed_min_; }
  QDoubleSpinBox* fixedMaxBox() const { return fixed_max_; }
  QCheckBox* reversedBox() const { return reversed_; }
  QCheckBox* bordersBox() const { return borders_; }
  QLabel* rangeLabel() const { return range_label_; }

 signals:
  void settingsChanged(const famc::widgets::HeatmapSettings& settings);

 private:
  void EmitChanged();

  bool updating_ = false;
  QComboBox* quantity_;
  QComboBox* range_policy_;
  QDoubleSpinBox* fixed_min_;
  QDoubleSpinBox* fixed_max_;
  QCheckBox* reversed_;
  QCheckBox* borders_;
  QLabel* range_label_;
};

}  // namespace famc::widgets
