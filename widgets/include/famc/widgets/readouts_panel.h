// famc/widgets/readouts_panel.h: rate, distortion and timing of the latest re-encode.
//
// Shows, for one EncodeOutcome: stream bytes, bpfv of the whole file and without the key-frame
// chunk (bpfv = 8 * bytes / (V * F)), KG (percent), STED with its spatial and temporal parts,
// encode / decode / measure wall times (ms), the cluster count, and the bytes per chunk as a
// stacked bar (ChunkBarWidget). Following an InspectionSession (setSession) it shows the
// session's outcome, dashes without one. GUI thread only.
#pragma once

#include <QWidget>

class QLabel;

namespace famc::widgets {

class ChunkBarWidget;
class InspectionSession;
struct EncodeOutcome;

class ReadoutsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ReadoutsPanel(QWidget* parent = nullptr);

  // Shows `outcome`'s figures.
  void setOutcome(const EncodeOutcome& outcome);
  // Back to dashes (no result).
  void clear();
  // Follows `session` (not owned; must outlive the panel) and shows its outcome. Call once.
  void setSession(const InspectionSession* session);

  QLabel* bytesLabel() const { return bytes_; }
  QLabel* bpfvLabel() const { return bpfv_; }
  QLabel* bpfvNoKeyLabel() const { return bpfv_no_key_; }
  QLabel* kgLabel() const { return kg_; }
  QLabel* stedLabel() const { return sted_; }
  QLabel* timesLabel() const { return times_; }
  QLabel* clustersLabel() const { return clusters_; }
  ChunkBarWidget* chunkBar() const { return chunk_bar_; }

 private:
  QLabel* bytes_;
  QLabel* bpfv_;
  QLabel* bpfv_no_key_;
  QLabel* kg_;
  QLabel* sted_;
  QLabel* times_;
  QLabel* clusters_;
  ChunkBarWidget* chunk_bar_;
};

}  // namespace famc::widgets
