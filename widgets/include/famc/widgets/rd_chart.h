// famc/widgets/rd_chart.h: the rate-distortion chart (Qt Charts).
//
// On request (compute(), or the Compute button which emits computeRequested()) runs, on a
// worker thread with its own famc::Encoder, two small RD sweeps of the original: one with the
// current settings' improvements and one with original FAMC (every improvement off), and plots
// their Pareto fronts over bpfv without the key frame, with KG (percent) or STED (dimensionless;
// measureBox() / setMeasure()) on the vertical axis; each measure has its own front of the same
// swept points. setCurrentPoint() marks the encode shown. A newer compute() or setOriginal()
// cancels the running sweep; the destructor cancels and waits. Following an InspectionSession
// (setSession) it sweeps the session's original and marks its outcome. GUI thread only.
#pragma once

#include <QFutureWatcher>
#include <QWidget>
#include <memory>
#include <optional>

#include "famc/animation.h"
#include "famc/options.h"
#include "famc/rd_sweep.h"

class QChart;
class QComboBox;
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

class InspectionSession;

enum class RdMeasure { kKg = 0, kSted = 1 };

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
  // Marks (bpfv without key frame, KG percent, STED; sted < 0: unknown) as the current point.
  void setCurrentPoint(double bpfv_no_key, double kg, double sted = -1);
  // The measure on the vertical axis (KG by default); replots the fronts and the current point.
  void setMeasure(RdMeasure measure);
  RdMeasure measure() const { return measure_; }
  // Follows `session` (not owned; must outlive the chart): setOriginal() on a new original,
  // setCurrentPoint() for each outcome. Call once.
  void setSession(const InspectionSession* session);

  QLineSeries* currentFrontSeries() const { return current_front_; }
  QLineSeries* originalFrontSeries() const { return original_front_; }
  QScatterSeries* currentPointSeries() const { return current_point_; }
  QPushButton* computeButton() const { return compute_button_; }
  QComboBox* measureBox() const { return measure_box_; }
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
  void Replot();

  std::shared_ptr<const Animation> original_;
  std::shared_ptr<CancellationToken> cancel_;
  std::optional<EncoderOptions> pending_;
  bool sweep_running_ = false;
  int64_t generation_ = 0;  // bumped by setOriginal: older sweeps' results are dropped
  QChart* chart_;
  QChartView* view_;
  QLineSeries* current_front_;
  QLineSeries* original_front_;
  QScatterSeries* current_point_;
  QValueAxis* rate_axis_;
  QValueAxis* kg_axis_;
  QPushButton* compute_button_;
  QComboBox* measure_box_;
  RdMeasure measure_ = RdMeasure::kKg;
  std::vector<RdPoint> current_points_, original_points_;  // every swept point
  double current_rate_ = -1, current_kg_ = -1, current_sted_ = -1;
  QLabel* status_;
  QFutureWatcher<std::shared_ptr<Fronts>> watcher_;
};

}  // namespace famc::widgets
