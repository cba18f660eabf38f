// famc/widgets/rd_chart.h: the rate-distortion chart (Qt Charts).
//
// On request (compute(), or the Compute button which emits computeRequested()) runs, on a
// worker thread with its own famc::Encoder, two small RD sweeps of the original: one with the
// current settings' improvements and one with original FAMC (every improvement off), and plots
// their Pareto fronts as KG (percent) over bpfv without the key frame. setCurrentPoint() marks
// the encode shown. A newer compute() or setOriginal() cancels the running sweep; the destructor
// cancels and waits. GUI thread only.
#pragma once

#include <QFutureWatcher>
#include <QWidget>
#include <memory>
#include <optional>

#include "famc/animation.h"
#include "famc/options.h"
#include "famc/rd_sweep.h"

class QChart;
class QChartView;
class QLabel;
class QLineSeries;
class QPushButton;
class QScatterSeries;
class QValueAxis;

namespace famc {
class CancellationToken;
}

namespace famc::widgets {

class RdChart : public QWidget {
  Q_OBJECT

 public:
  explicit RdChart(QWidget* parent = nullptr);
  ~RdChart() override;

  // The animation to sweep (shared; must not change). Cancels a running sweep, clears the plot.
  void setOriginal(std::shared_ptr<const Animation> original);
  // Starts the two sweeps around `current` (its qw, cluster count, residual mode, improvements).
  // Returns false (doing nothing) without an original.
  bool compute(const EncoderOptions& current);
  bool isComputing() const;
  // Marks (bpfv without key frame, KG percent) as the current point.
  void setCurrentPoint(double bpfv_no_key, double kg);

  QLineSeries* currentFrontSeries() const { return current_front_; }
  QLineSeries* originalFrontSeries() const { return original_front_; }
  QScatterSeries* currentPointSeries() const { return current_point_; }
  QPushButton* computeButton() const { return compute_button_; }
  QLabel* statusLabel() const { return status_; }

 signals:
  void computeRequested();
  void computed();
  void failed(const QString& message);

 private:
  struct Fronts;
  void StartPending();
  void OnFinished();
  void FitAxes();

  std::shared_ptr<const Animation> original_;
  std::shared_ptr<CancellationToken> cancel_;
  std::optional<EncoderOptions> pending_;
  int64_t generation_ = 0;  // bumped by setOriginal: older sweeps' results are dropped
  QChart* chart_;
  QChartView* view_;
  QLineSeries* current_front_;
  QLineSeries* original_front_;
  QScatterSeries* current_point_;
  QValueAxis* rate_axis_;
  QValueAxis* kg_axis_;
  QPushButton* compute_button_;
  QLabel* status_;
  QFutureWatcher<std::shared_ptr<Fronts>> watcher_;
};

}  // namespace famc::widgets
