// famc/widgets/heatmap_presenter.h: applies HeatmapSettings to the original and decoded views.
//
// Colours both views by the chosen quantity of the current EncodeOutcome over ONE range (so the
// two colour bars agree), with a titled colour bar, a blue-to-red map (reversible) or categorical
// cluster colours, and toggles the cluster-border lines on both views. Per-frame quantities are
// refreshed by setFrame(). GUI thread only; the views must outlive the presenter.
#pragma once

#include <QObject>
#include <array>
#include <memory>

#include "famc/widgets/heatmap.h"

namespace famc::widgets {

class AnimationView;
class ClusterBorderOverlay;
struct EncodeOutcome;

class HeatmapPresenter : public QObject {
  Q_OBJECT

 public:
  HeatmapPresenter(AnimationView* original, AnimationView* decoded, QObject* parent = nullptr);
  ~HeatmapPresenter() override;

  // The outcome whose maps, partition and weights are shown (null: plain surfaces, no borders).
  // Call after the decoded view shows outcome->decoded.
  void setOutcome(std::shared_ptr<const EncodeOutcome> outcome);
  void setSettings(const HeatmapSettings& settings);
  const HeatmapSettings& settings() const { return settings_; }
  void setFrame(int frame);

  // The range used on both views (meaningful while a quantity is shown).
  const ScalarRange& currentRange() const { return range_; }
  ClusterBorderOverlay* borders(int view_index) const { return borders_.at(view_index).get(); }

 signals:
  void rangeChanged(double min_value, double max_value);

 private:
  // new_frame_only: only the frame changed since the last Apply (same outcome and settings).
  void Apply(bool new_frame_only = false);
  void ConfigureLookupTable(AnimationView* view) const;

  std::array<AnimationView*, 2> views_;
  std::array<std::unique_ptr<ClusterBorderOverlay>, 2> borders_;
  std::shared_ptr<const EncodeOutcome> outcome_;
  HeatmapSettings settings_;
  ScalarRange range_;
  int frame_ = 0;
};

}  // namespace famc::widgets
