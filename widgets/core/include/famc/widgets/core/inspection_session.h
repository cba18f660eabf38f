// famc/widgets/core/inspection_session.h: what the inspector is looking at, in one place.
//
// An InspectionSession holds the original animation (and the path it was read from), the
// decoded animation shown beside it, the current encode outcome, the current frame, the heatmap
// choice (quantity, range policy, ...) with the colour range that choice gives, and the selected
// vertex. Views and docks subscribe to its signals and read its getters; whoever changes a piece
// (the timeline, the Encode dock's live encoder, the heatmap panel, the loader, a vertex pick)
// calls its setter. So a new dock needs only the session, never edits to the window.
//
// Signals: one per piece, emitted once per change (a setter given the current value emits
// nothing), after the whole state is updated, so a subscriber may read any getter. When one call
// changes several pieces they are emitted in the order originalChanged, decodedChanged,
// outcomeChanged, frameChanged, heatmapRangeChanged, selectedVertexChanged (views show a new
// decoded animation before the docks colour it).
//
// Outcomes: setOutcome() shows outcome->decoded as the decoded animation. A later call may
// deliver a newer outcome of the same request that adds to it (e.g. error maps computed after
// the decoded positions): subscribers must accept an outcome whose maps or partition are empty.
//
// Heatmap range: the range of InspectedQuantity(heatmap()) at frame() under the heatmap's range
// policy (HeatmapRange); it is recomputed when the outcome or the heatmap choice changes, and on
// a new frame only under the per-frame policy (RangeFollowsFrame), so stepping frames never scans
// every frame.
// Without an outcome it is {0, 1}.
//
// Uses only QtCore; GUI thread only (not thread-safe); shares, never copies, the animations and
// the outcome.
#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "famc/animation.h"
#include "famc/status.h"
#include "famc/widgets/core/encode_outcome.h"
#include "famc/widgets/core/heatmap_values.h"

namespace famc::widgets {

class InspectionSession : public QObject {
  Q_OBJECT

 public:
  explicit InspectionSession(QObject* parent = nullptr);

  // Shows `animation` (read from `path`, empty for in-memory ones) as the original and, until an
  // outcome or setDecoded(), as the decoded animation; drops the outcome, goes to frame 0 and
  // clears the selection. `reloaded` says the same input was read again (the views keep their
  // camera). Null or an animation failing Animation::Validate(): the Status, nothing changes.
  // Emits originalChanged even when the same animation is given again.
  Status setOriginal(std::shared_ptr<const Animation> animation, const QString& path = {},
                     bool reloaded = false);
  const std::shared_ptr<const Animation>& original() const { return original_; }
  const QString& path() const { return path_; }
  bool originalWasReloaded() const { return reloaded_; }

  // Shows `animation` as the decoded side without an outcome (e.g. a stream decoded elsewhere).
  // InvalidArgument without an original or when the vertex counts differ; the Status of
  // Animation::Validate(). The outcome stays (showsOutcome() becomes false).
  Status setDecoded(std::shared_ptr<const Animation> animation);
  const std::shared_ptr<const Animation>& decoded() const { return decoded_; }

  // The encode result to inspect; its decoded animation becomes decoded(). Null drops it (the
  // original is shown as decoded again). InvalidArgument without an original, without a decoded
  // animation or when its vertex count differs from the original's; nothing changes then.
  Status setOutcome(std::shared_ptr<const EncodeOutcome> outcome);
  const std::shared_ptr<const EncodeOutcome>& outcome() const { return outcome_; }
  // True when an outcome is set and decoded() is its decoded animation.
  bool showsOutcome() const;

  // The frame shown, clamped to [0, frame count of the original - 1] (0 without an original).
  void setFrame(int frame);
  int frame() const { return frame_; }

  void setHeatmap(const HeatmapSettings& settings);
  const HeatmapSettings& heatmap() const { return heatmap_; }
  const ScalarRange& heatmapRange() const { return range_; }
  // HeatmapValues of InspectedQuantity(heatmap()) at frame(): one per vertex, or empty without an
  // outcome or when the outcome lacks the data.
  std::vector<float> inspectedValues() const;

  // The vertex picked for inspection, 0-based; -1 for none (anything negative or beyond the
  // original's vertices becomes -1).
  void setSelectedVertex(int vertex);
  int selectedVertex() const { return selected_vertex_; }

 signals:
  void originalChanged();
  void decodedChanged();
  void outcomeChanged();
  void frameChanged(int frame);
  void heatmapChanged();
  void heatmapRangeChanged();
  void selectedVertexChanged(int vertex);

 private:
  // heatmap() with InspectedQuantity() as its quantity.
  HeatmapSettings InspectedSettings() const;
  ScalarRange ComputeRange() const;

  std::shared_ptr<const Animation> original_;
  std::shared_ptr<const Animation> decoded_;
  std::shared_ptr<const EncodeOutcome> outcome_;
  QString path_;
  bool reloaded_ = false;
  int frame_ = 0;
  HeatmapSettings heatmap_;
  ScalarRange range_;
  int selected_vertex_ = -1;
};

}  // namespace famc::widgets
