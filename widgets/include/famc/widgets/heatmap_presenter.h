// famc/widgets/heatmap_presenter.h: applies a session's heatmap choice to the original and
// decoded views.
//
// Following an InspectionSession, colours both views by the chosen quantity of the session's
// outcome at its frame over ONE range, the session's heatmapRange() (so the two colour bars
// agree), with a titled colour bar, a blue-to-red map (reversible) or categorical cluster
// colours, and toggles the cluster-border lines on both views. A new frame refills only the
// per-frame values (the lookup tables are rebuilt when the choice or the outcome changes). GUI
// thread only; the views must outlive the presenter.
#pragma once

#include <QObject>
#include <array>
#include <memory>

#include "famc/widgets/heatmap.h"

namespace famc::widgets {

class AnimationView;
class ClusterBorderOverlay;
class InspectionSession;

class HeatmapPresenter : public QObject {
  Q_OBJECT

 public:
  HeatmapPresenter(AnimationView* original, AnimationView* decoded, QObject* parent = nullptr);
  ~HeatmapPresenter() override;

  // Follows `session` (not owned; must outlive the presenter) and shows its current state. The
  // views must show the session's animations (ComparisonViews does; its decodedChanged handler
  // runs before the session's outcomeChanged). Call once.
  void setSession(const InspectionSession* session);

  // The range on both views' lookup tables (meaningful while a quantity is shown).
  const ScalarRange& currentRange() const { return range_; }
  ClusterBorderOverlay* borders(int view_index) const { return borders_.at(view_index).get(); }

 private:
  void OnOutcomeChanged();
  void OnHeatmapChanged();
  // new_frame_only: only the frame changed since the last Apply (same outcome and choice).
  void Apply(bool new_frame_only = false);
  void ConfigureLookupTable(AnimationView* view) const;

  const InspectionSession* session_ = nullptr;
  std::array<AnimationView*, 2> views_;
  std::array<std::unique_ptr<ClusterBorderOverlay>, 2> borders_;
  ScalarRange range_;
};

}  // namespace famc::widgets
