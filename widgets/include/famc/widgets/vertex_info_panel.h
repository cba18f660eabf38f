// famc/widgets/vertex_info_panel.h: everything known about one (picked) vertex.
//
// VertexInfoPanel shows, for the vertex and frame set on it: the vertex id, its original and
// decoded position at the frame (input units, 3 decimals), the frame's displacement error
// |p - p̂| / bbox diagonal, local STED sigma_v and temporal error ted (dimensionless, from
// EncodeOutcome::maps), its cluster id and cluster size (EncodeOutcome::partition) and its weight
// w0 (EncodeOutcome::own_weight), plus a VertexErrorCurve of its displacement error over every
// frame with the current frame marked. Without an outcome only the id and original position are
// shown ('-' elsewhere); a vertex outside the original (or -1) shows '-' everywhere. The panel
// shares (does not copy) the animation and outcome. Following an InspectionSession (setSession)
// it shows the session's selected vertex at its frame. GUI thread only.
#pragma once

#include <QString>
#include <QWidget>
#include <memory>
#include <vector>

#include "famc/animation.h"

class QLabel;

namespace famc::widgets {

struct EncodeOutcome;
class InspectionSession;

// A small line chart of one vertex's per-frame values (dimensionless, >= 0 expected) with a
// vertical marker at the current frame, painted with QPainter. GUI thread only.
class VertexErrorCurve : public QWidget {
  Q_OBJECT

 public:
  explicit VertexErrorCurve(QWidget* parent = nullptr);

  // One value per frame (copied); empty shows nothing but the frame. Non-finite values are drawn
  // as gaps. Repaints.
  void setValues(std::vector<float> values);
  const std::vector<float>& values() const { return values_; }
  void setCurrentFrame(int frame);
  int currentFrame() const { return current_frame_; }

  // Widget-pixel x of frame `frame` in the plot (for tests and hit tests).
  double frameX(int frame) const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<float> values_;
  int current_frame_ = 0;
};

class VertexInfoPanel : public QWidget {
  Q_OBJECT

 public:
  // The read-outs; each is a QLabel whose objectName is given in the comment.
  enum class Field {
    kVertexId,          // "vertexIdValue"
    kOriginalPosition,  // "originalPositionValue", "(x, y, z)"
    kDecodedPosition,   // "decodedPositionValue"
    kDisplacement,      // "displacementValue"
    kLocalSted,         // "localStedValue"
    kTemporalError,     // "temporalErrorValue"
    kCluster,           // "clusterValue", "id (n vertices)"
    kOwnWeight,         // "ownWeightValue"
  };

  explicit VertexInfoPanel(QWidget* parent = nullptr);

  // The re-encode result whose decoded positions, maps, partition and weights are shown (null:
  // positions of the original only). Should match the original's vertex and frame counts;
  // values it lacks are shown as '-'.
  void setOutcome(std::shared_ptr<const EncodeOutcome> outcome);
  // The original animation (null clears everything).
  void setOriginal(std::shared_ptr<const Animation> original);
  // The vertex shown, 0-based; -1 (or anything outside the original) shows '-'.
  void setVertex(int vertex);
  // The frame shown, clamped to the original's frames.
  void setFrame(int frame);
  // Follows `session` (not owned; must outlive the panel): its original, outcome, frame and
  // selected vertex. Call once.
  void setSession(const InspectionSession* session);

  int vertex() const { return vertex_; }
  int frame() const { return frame_; }
  // The text of read-out `field` (as displayed).
  QString text(Field field) const;
  VertexErrorCurve* errorCurve() const { return curve_; }

 private:
  void Refresh();
  // Recomputes what depends on the vertex, outcome and original but not on the frame: the error
  // curve and the cluster read-out.
  void RefreshCurve();
  bool HasVertex() const;

  std::shared_ptr<const Animation> original_;
  std::shared_ptr<const EncodeOutcome> outcome_;
  int vertex_ = -1;
  int frame_ = 0;
  std::vector<QLabel*> labels_;  // indexed by Field
  QString cluster_text_;         // empty when unknown
  VertexErrorCurve* curve_ = nullptr;
};

}  // namespace famc::widgets
