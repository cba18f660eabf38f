#include "famc/widgets/heatmap_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>

#include "famc/widgets/core/inspection_session.h"

namespace famc::widgets {

namespace {
QDoubleSpinBox* BoundBox(const char* name, QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setObjectName(name);
  box->setDecimals(6);
  box->setRange(-1e6, 1e6);
  box->setSingleStep(0.001);
  return box;
}
}  // namespace

HeatmapPanel::HeatmapPanel(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout(this);
  quantity_ = new QComboBox(this);
  quantity_->setObjectName("heatmapQuantityBox");
  quantity_->addItem(tr("None"), static_cast<int>(HeatmapQuantity::kNone));
  quantity_->addItem(tr("Displacement error"), static_cast<int>(HeatmapQuantity::kDisplacement));
  quantity_->addItem(tr("Local STED \u03c3"), static_cast<int>(HeatmapQuantity::kLocalSted));
  quantity_->addItem(tr("Temporal error"), static_cast<int>(HeatmapQuantity::kTemporalError));
  quantity_->addItem(tr("Cluster id"), static_cast<int>(HeatmapQuantity::kClusterId));
  quantity_->addItem(tr("Weight w0"), static_cast<int>(HeatmapQuantity::kOwnWeight));
  range_policy_ = new QComboBox(this);
  range_policy_->setObjectName("heatmapRangeBox");
  range_policy_->addItem(tr("Global (all frames)"), static_cast<int>(RangePolicy::kGlobal));
  range_policy_->addItem(tr("Per frame"), static_cast<int>(RangePolicy::kPerFrame));
  range_policy_->addItem(tr("Fixed"), static_cast<int>(RangePolicy::kFixed));
  range_policy_->addItem(tr("Symmetric"), static_cast<int>(RangePolicy::kSymmetric));
  fixed_min_ = BoundBox("heatmapFixedMinBox", this);
  fixed_max_ = BoundBox("heatmapFixedMaxBox", this);
  reversed_ = new QCheckBox(tr("Reverse colour map"), this);
  reversed_->setObjectName("heatmapReversedBox");
  borders_ = new QCheckBox(tr("Cluster borders"), this);
  borders_->setObjectName("clusterBordersBox");
  range_label_ = new QLabel(this);
  range_label_->setObjectName("heatmapRangeLabel");
  form->addRow(tr("Colour by"), quantity_);
  form->addRow(tr("Range"), range_policy_);
  form->addRow(tr("Fixed min"), fixed_min_);
  form->addRow(tr("Fixed max"), fixed_max_);
  form->addRow(reversed_);
  form->addRow(borders_);
  form->addRow(tr("In use"), range_label_);

  connect(quantity_, &QComboBox::currentIndexChanged, this, &HeatmapPanel::EmitChanged);
  connect(range_policy_, &QComboBox::currentIndexChanged, this, &HeatmapPanel::EmitChanged);
  connect(fixed_min_, &QDoubleSpinBox::valueChanged, this, &HeatmapPanel::EmitChanged);
  connect(fixed_max_, &QDoubleSpinBox::valueChanged, this, &HeatmapPanel::EmitChanged);
  connect(reversed_, &QCheckBox::toggled, this, &HeatmapPanel::EmitChanged);
  connect(borders_, &QCheckBox::toggled, this, &HeatmapPanel::EmitChanged);
  setSettings(HeatmapSettings{});
}

HeatmapSettings HeatmapPanel::settings() const {
  HeatmapSettings s;
  s.quantity = static_cast<HeatmapQuantity>(quantity_->currentData().toInt());
  s.range = static_cast<RangePolicy>(range_policy_->currentData().toInt());
  s.fixed_min = fixed_min_->value();
  s.fixed_max = fixed_max_->value();
  s.reversed = reversed_->isChecked();
  s.cluster_borders = borders_->isChecked();
  return s;
}

void HeatmapPanel::setSettings(const HeatmapSettings& s) {
  updating_ = true;
  quantity_->setCurrentIndex(std::max(0, quantity_->findData(static_cast<int>(s.quantity))));
  range_policy_->setCurrentIndex(std::max(0, range_policy_->findData(static_cast<int>(s.range))));
  fixed_min_->setValue(s.fixed_min);
  fixed_max_->setValue(s.fixed_max);
  reversed_->setChecked(s.reversed);
  borders_->setChecked(s.cluster_borders);
  const bool fixed = s.range == RangePolicy::kFixed;
  fixed_min_->setEnabled(fixed);
  fixed_max_->setEnabled(fixed);
  updating_ = false;
}

void HeatmapPanel::showRange(double min_value, double max_value) {
  range_label_->setText(QString("%1 .. %2").arg(min_value, 0, 'g', 4).arg(max_value, 0, 'g', 4));
}

void HeatmapPanel::setSession(InspectionSession* session) {
  auto show_range = [this, session] {
    if (session->outcome() && session->heatmap().quantity != HeatmapQuantity::kNone) {
      showRange(session->heatmapRange().min, session->heatmapRange().max);
    }
  };
  connect(this, &HeatmapPanel::settingsChanged, session, &InspectionSession::setHeatmap);
  connect(session, &InspectionSession::heatmapChanged, this, [this, session, show_range] {
    setSettings(session->heatmap());
    show_range();
  });
  connect(session, &InspectionSession::heatmapRangeChanged, this, show_range);
  connect(session, &InspectionSession::outcomeChanged, this, show_range);
  setSettings(session->heatmap());
  show_range();
}

void HeatmapPanel::EmitChanged() {
  const bool fixed = settings().range == RangePolicy::kFixed;
  fixed_min_->setEnabled(fixed);
  fixed_max_->setEnabled(fixed);
  if (!updating_) emit settingsChanged(settings());
}

}  // namespace famc::widgets
