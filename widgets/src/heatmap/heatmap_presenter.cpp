#include "famc/widgets/heatmap_presenter.h"

#include <vtkLookupTable.h>

#include "famc/widgets/animation_view.h"
#include "famc/widgets/cluster_borders.h"
#include "famc/widgets/core/inspection_session.h"

namespace famc::widgets {

HeatmapPresenter::HeatmapPresenter(AnimationView* original, AnimationView* decoded, QObject* parent)
    : QObject(parent), views_{original, decoded} {
  for (size_t i = 0; i < views_.size(); ++i) {
    borders_[i] = std::make_unique<ClusterBorderOverlay>(views_[i]);
  }
}

HeatmapPresenter::~HeatmapPresenter() = default;

void HeatmapPresenter::setSession(const InspectionSession* session) {
  session_ = session;
  connect(session, &InspectionSession::outcomeChanged, this, &HeatmapPresenter::OnOutcomeChanged);
  connect(session, &InspectionSession::heatmapChanged, this, &HeatmapPresenter::OnHeatmapChanged);
  connect(session, &InspectionSession::frameChanged, this, [this] {
    if (IsPerFrame(session_->heatmap().quantity)) Apply(/*new_frame_only=*/true);
  });
  OnOutcomeChanged();
  OnHeatmapChanged();
}

void HeatmapPresenter::OnOutcomeChanged() {
  const auto& outcome = session_->outcome();
  for (auto& overlay : borders_) {
    overlay->setPartition(outcome ? std::span<const int32_t>(outcome->partition)
                                  : std::span<const int32_t>());
  }
  Apply();
}

void HeatmapPresenter::OnHeatmapChanged() {
  for (auto& overlay : borders_) overlay->setVisible(session_->heatmap().cluster_borders);
  Apply();
}

void HeatmapPresenter::ConfigureLookupTable(AnimationView* view) const {
  vtkLookupTable* table = view->lookupTable();
  if (session_->heatmap().quantity == HeatmapQuantity::kClusterId) {
    const int count = static_cast<int>(range_.max - range_.min + 0.5);
    table->SetNumberOfTableValues(count);
    for (int id = 0; id < count; ++id) {
      const QColor colour = ClusterColour(id);
      table->SetTableValue(id, colour.redF(), colour.greenF(), colour.blueF(), 1.0);
    }
  } else {
    table->SetNumberOfTableValues(256);
    if (session_->heatmap().reversed) {
      table->SetHueRange(0.0, 0.667);
    } else {
      table->SetHueRange(0.667, 0.0);
    }
    table->ForceBuild();
  }
  table->SetTableRange(range_.min, range_.max);
}

void HeatmapPresenter::Apply(bool new_frame_only) {
  const auto& outcome = session_->outcome();
  const HeatmapQuantity quantity = session_->heatmap().quantity;
  if (!outcome || quantity == HeatmapQuantity::kNone) {
    for (AnimationView* view : views_) {
      if (view->hasPointScalars()) view->clearPointScalars();
    }
    return;
  }
  // The session's range is the shown quantity's (InspectedQuantity); a new frame changes it only
  // under the per-frame policy, and never the lookup tables' colours.
  const std::vector<float> values = HeatmapValues(*outcome, quantity, session_->frame());
  range_ = session_->heatmapRange();
  const QString title = HeatmapTitle(quantity);
  for (AnimationView* view : views_) {
    if (!view->setPointScalars(values, range_.min, range_.max, title).ok()) {
      view->clearPointScalars();
      continue;
    }
    if (!new_frame_only) ConfigureLookupTable(view);
    view->requestRender();
  }
}

}  // namespace famc::widgets
