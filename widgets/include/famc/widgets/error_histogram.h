// famc/widgets/error_histogram.h: a histogram of the heatmap values of one frame.
//
// N bins (default 32) of equal width split the current colour range [min, max]; values below
// min or above max are counted into an underflow and an overflow bar drawn at the two ends,
// outside the range ticks. Bins are coloured by the heatmap's blue-to-red map (HeatmapColour) at
// their centres; the range ends are marked with labelled ticks. Hovering a bar shows its value
// interval and count in a tooltip. NaN values are counted in ignored() only. The values are
// copied; the widget keeps no reference. Following an InspectionSession (setSession) it shows the
// session's inspected values (InspectedQuantity) at its frame over its heatmap range, once per
// change; nothing while the decoded side shows no outcome. GUI thread only.
#pragma once

#include <QRect>
#include <QString>
#include <QWidget>
#include <cstdint>
#include <span>
#include <vector>

#include "famc/widgets/heatmap.h"

namespace famc::widgets {

class InspectionSession;

class ErrorHistogram : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kDefaultBinCount = 32;

  explicit ErrorHistogram(QWidget* parent = nullptr);

  // Counts `values` (any units; typically one frame's HeatmapValues) over `range` (the colour
  // range in the same units, e.g. InspectionSession::heatmapRange()). A range with min >= max is
  // widened to [min, min + 1] and a non-finite one becomes [0, 1], so the bins stay well defined.
  // Repaints.
  void setValues(std::span<const float> values, ScalarRange range);
  // Drops the values (all counts zero).
  void clear();
  // Number of in-range bins, clamped to [1, 1024]; re-bins the current values.
  void setBinCount(int bins);
  int binCount() const { return static_cast<int>(bin_counts_.size()); }
  // Swaps the colour map's ends (as HeatmapSettings::reversed).
  void setReversed(bool reversed);
  // A caption drawn at the top left (e.g. HeatmapTitle(quantity)); empty for none.
  void setTitle(const QString& title);
  // Follows `session` (not owned; must outlive the widget). Call once.
  void setSession(const InspectionSession* session);

  const std::vector<int64_t>& binCounts() const { return bin_counts_; }
  int64_t underflow() const { return underflow_; }  // values < range.min (and -inf)
  int64_t overflow() const { return overflow_; }    // values > range.max (and +inf)
  int64_t ignored() const { return ignored_; }      // NaN values
  int64_t valueCount() const { return value_count_; }
  const ScalarRange& range() const { return range_; }

  // Widget-pixel rectangles of the bars' full-height slots (for hit tests and tests):
  // bin i in [0, binCount()), and the underflow and overflow slots.
  QRect binSlot(int bin) const;
  QRect underflowSlot() const;
  QRect overflowSlot() const;
  // The tooltip text at `position` (widget pixels), empty when not over a bar slot.
  QString toolTipAt(QPoint position) const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;
  bool event(QEvent* event) override;

 private:
  void Rebin();
  QRect PlotArea() const;
  // Slot of bar `index` from 0 (underflow) to binCount() + 1 (overflow).
  QRect Slot(int index) const;
  int64_t CountOfSlot(int index) const;

  std::vector<float> values_;
  ScalarRange range_;
  std::vector<int64_t> bin_counts_;
  int64_t underflow_ = 0;
  int64_t overflow_ = 0;
  int64_t ignored_ = 0;
  int64_t value_count_ = 0;
  bool reversed_ = false;
  QString title_;
};

}  // namespace famc::widgets
