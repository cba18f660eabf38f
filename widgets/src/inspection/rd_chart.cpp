#include "famc/widgets/rd_chart.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QScatterSeries>
#include <QVBoxLayout>
#include <QValueAxis>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cmath>
#include <exception>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "famc/encoder.h"
#include "famc/progress.h"
#include "famc/rd_curve.h"
#include "famc/widgets/core/inspection_session.h"

namespace famc::widgets {

struct RdChart::Fronts {
  int64_t generation = 0;
  Status status = Status::Ok();
  std::vector<RdPoint> current;  // every point of the sweeps
  std::vector<RdPoint> original;
};

namespace {

// An axis from 0 with 4 to 10 intervals of 1, 2 or 5 times a power of ten, ending at or above
// `max_value` (> 0): ticks a reader can interpolate between.
struct RoundAxis {
  double max;
  int ticks;
};
RoundAxis RoundAxisTo(double max_value) {
  const double rough = max_value / 5;
  const double power = std::pow(10.0, std::floor(std::log10(rough)));
  double step = 10 * power;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= rough) {
      step = m * power;
      break;
    }
  }
  const int intervals = std::max(1, static_cast<int>(std::ceil(max_value / step - 1e-9)));
  return {intervals * step, intervals + 1};
}

// A small grid around `base`: half, the same and twice its cluster count (or two of the default
// counts when it has none), qr - 4 .. qr + 2 in steps of 2 with qt - qr kept, the current qw; one
// encoder thread.
RdSweepOptions SmallSweep(const EncoderOptions& base, int32_t vertex_count) {
  RdSweepOptions sweep;
  sweep.base = base;
  sweep.base.threads = 1;
  if (base.target_clusters > 0) {
    for (int32_t k : {base.target_clusters / 2, base.target_clusters, base.target_clusters * 2}) {
      const int32_t clamped = std::clamp<int32_t>(k, 1, std::max(1, vertex_count / 4));
      if (std::find(sweep.cluster_counts.begin(), sweep.cluster_counts.end(), clamped) ==
          sweep.cluster_counts.end()) {
        sweep.cluster_counts.push_back(clamped);
      }
    }
  } else {
    const std::vector<int32_t> all = DefaultClusterCounts(vertex_count);
    sweep.cluster_counts = {all.front(), all.back()};
    if (all.size() == 1) sweep.cluster_counts.pop_back();
  }
  const int qr = base.qr > 0 ? base.qr : 8;
  for (int q : {qr - 4, qr - 2, qr, qr + 2}) sweep.qr_values.push_back(std::clamp(q, 1, 24));
  sweep.qr_values.erase(std::unique(sweep.qr_values.begin(), sweep.qr_values.end()),
                        sweep.qr_values.end());
  sweep.qt_offsets = {base.qr > 0 ? base.qt - base.qr : 2};
  sweep.search = RdSearch::kGrid;
  sweep.qw_values = {base.qw};
  sweep.measure_sted = true;
  return sweep;
}

// Linux: nice values are per thread; the sweep runs below the GUI and the live encoder.
void LowerThisThreadsPriority() {
#ifdef __linux__
  (void)setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 15);
#endif
}

double MeasureOf(const RdPoint& point, RdMeasure measure) {
  return measure == RdMeasure::kKg ? point.kg : point.sted;
}

// The Pareto front of `points` in (bpfv without key frame, measure), by increasing rate; points
// without the measure (STED -1: not measured) are on no front.
void FillFront(QLineSeries* series, const std::vector<RdPoint>& points, RdMeasure measure) {
  const auto by_measure = [measure](const RdPoint& p) { return MeasureOf(p, measure); };
  QList<QPointF> front;
  for (const RdPoint& p : ParetoFront(points, &RdPoint::bpfv_no_key, by_measure))
    front.append(QPointF(p.bpfv_no_key, MeasureOf(p, measure)));
  series->replace(front);
}

}  // namespace

RdChart::RdChart(QWidget* parent) : QWidget(parent) {
  chart_ = new QChart;
  current_front_ = new QLineSeries(chart_);
  current_front_->setName(tr("Current improvements"));
  original_front_ = new QLineSeries(chart_);
  original_front_->setName(tr("Original FAMC"));
  current_point_ = new QScatterSeries(chart_);
  current_point_->setName(tr("This encode"));
  current_point_->setMarkerSize(11);
  for (QXYSeries* series :
       {static_cast<QXYSeries*>(current_front_), static_cast<QXYSeries*>(original_front_),
        static_cast<QXYSeries*>(current_point_)}) {
    series->setPointsVisible(true);
    chart_->addSeries(series);
  }
  rate_axis_ = new QValueAxis(chart_);
  rate_axis_->setTitleText(tr("bpfv (key frame not counted)"));
  kg_axis_ = new QValueAxis(chart_);
  kg_axis_->setTitleText(tr("KG (%)"));
  chart_->addAxis(rate_axis_, Qt::AlignBottom);
  chart_->addAxis(kg_axis_, Qt::AlignLeft);
  for (QAbstractSeries* series : chart_->series()) {
    series->attachAxis(rate_axis_);
    series->attachAxis(kg_axis_);
  }
  view_ = new QChartView(chart_, this);
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setMinimumSize(420, 220);
  compute_button_ = new QPushButton(tr("Compute RD curves"), this);
  compute_button_->setObjectName("computeRdButton");
  measure_box_ = new QComboBox(this);
  measure_box_->setObjectName("rdMeasureBox");
  measure_box_->addItem(tr("KG"), static_cast<int>(RdMeasure::kKg));
  measure_box_->addItem(tr("STED"), static_cast<int>(RdMeasure::kSted));
  connect(measure_box_, &QComboBox::currentIndexChanged, this, [this](int index) {
    setMeasure(static_cast<RdMeasure>(measure_box_->itemData(index).toInt()));
  });
  status_ = new QLabel(this);
  status_->setObjectName("rdStatusLabel");
  auto* row = new QHBoxLayout;
  row->addWidget(compute_button_);
  row->addWidget(measure_box_);
  row->addWidget(status_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(view_, 1);
  layout->addLayout(row);
  connect(compute_button_, &QPushButton::clicked, this, [this] {
    if (isComputing()) {
      cancel();
    } else {
      emit computeRequested();
    }
  });
  connect(&watcher_, &QFutureWatcher<std::shared_ptr<Fronts>>::finished, this,
          &RdChart::OnFinished);
}

RdChart::~RdChart() {
  if (cancel_) cancel_->Cancel();
  watcher_.waitForFinished();
}

void RdChart::setOriginal(std::shared_ptr<const Animation> original) {
  if (cancel_) cancel_->Cancel();
  pending_.reset();
  swept_this_original_ = false;
  ++generation_;
  original_ = std::move(original);
  current_points_.clear();
  original_points_.clear();
  current_rate_ = current_kg_ = current_sted_ = -1;
  Replot();
  status_->clear();
}

// sweep_running_ stays true until OnFinished has handled the result (the watcher stops running a
// moment before its finished signal is delivered).
bool RdChart::isComputing() const { return sweep_running_ || pending_.has_value(); }

bool RdChart::compute(const EncoderOptions& current) {
  if (!original_) return false;
  pending_ = current;
  status_->setText(tr("Computing %1 points in the background...")
                       .arg(2 * SweepPointCount(current, original_->vertex_count)));
  if (watcher_.isRunning()) {
    cancel_->Cancel();  // OnFinished starts the pending sweep
  } else {
    StartPending();
  }
  UpdateButton();
  return true;
}

void RdChart::cancel() {
  const bool running = isComputing();
  pending_.reset();
  if (cancel_) cancel_->Cancel();
  if (running) status_->setText(tr("Cancelling..."));
}

int RdChart::SweepPointCount(const EncoderOptions& current, int32_t vertex_count) {
  const RdSweepOptions sweep = SmallSweep(current, vertex_count);
  // RunRdSweep adds qr = 0 (no residuals) to the given levels.
  return static_cast<int>(sweep.cluster_counts.size() * (sweep.qr_values.size() + 1));
}

void RdChart::UpdateButton() {
  compute_button_->setText(isComputing() ? tr("Cancel") : tr("Compute RD curves"));
}

void RdChart::StartPending() {
  if (!pending_ || !original_) return;
  const EncoderOptions current = *pending_;
  pending_.reset();
  cancel_ = std::make_shared<CancellationToken>();
  ProgressContext progress;
  progress.cancel = cancel_;
  std::shared_ptr<const Animation> original = original_;
  const int64_t generation = generation_;
  sweep_running_ = true;
  watcher_.setFuture(QtConcurrent::run([original, current, progress, generation]() {
    LowerThisThreadsPriority();
    auto fronts = std::make_shared<Fronts>();
    fronts->generation = generation;
    try {
      EncoderOptions improved = current;
      EncoderOptions baseline = current;
      baseline.improvements = Improvements::None();
      Encoder encoder(original);
      StatusOr<RdSweepResult> a =
          RunRdSweep(encoder, SmallSweep(improved, original->vertex_count), progress);
      if (!a.ok()) {
        fronts->status = a.status();
        return fronts;
      }
      StatusOr<RdSweepResult> b =
          RunRdSweep(encoder, SmallSweep(baseline, original->vertex_count), progress);
      if (!b.ok()) {
        fronts->status = b.status();
        return fronts;
      }
      fronts->current = std::move(a->points);
      fronts->original = std::move(b->points);
    } catch (const std::exception& e) {
      fronts->status = InternalError(std::string("RD sweep failed: ") + e.what());
    }
    return fronts;
  }));
}

void RdChart::setCurrentPoint(double bpfv_no_key, double kg, double sted) {
  current_rate_ = bpfv_no_key;
  current_kg_ = kg;
  current_sted_ = sted;
  Replot();
}

void RdChart::setMeasure(RdMeasure measure) {
  measure_ = measure;
  const int index = measure_box_->findData(static_cast<int>(measure));
  if (index >= 0 && index != measure_box_->currentIndex()) measure_box_->setCurrentIndex(index);
  kg_axis_->setTitleText(measure == RdMeasure::kKg ? tr("KG (%)") : tr("STED"));
  Replot();
}

void RdChart::Replot() {
  FillFront(current_front_, current_points_, measure_);
  FillFront(original_front_, original_points_, measure_);
  const double value = measure_ == RdMeasure::kKg ? current_kg_ : current_sted_;
  if (current_rate_ >= 0 && value >= 0) {
    current_point_->replace(QList<QPointF>{QPointF(current_rate_, value)});
  } else {
    current_point_->clear();
  }
  FitAxes();
}

void RdChart::OnFinished() {
  sweep_running_ = false;
  std::shared_ptr<Fronts> fronts = watcher_.result();
  if (pending_) {
    StartPending();
    return;
  }
  UpdateButton();
  if (fronts->generation != generation_ ||
      (!fronts->status.ok() && fronts->status.code() == StatusCode::kCancelled)) {
    if (fronts->generation == generation_) status_->setText(tr("Cancelled"));
    emit cancelled();
    return;
  }
  if (!fronts->status.ok()) {
    const QString message = QString::fromStdString(fronts->status.ToString());
    status_->setText(message);
    emit failed(message);
    return;
  }
  current_points_ = std::move(fronts->current);
  original_points_ = std::move(fronts->original);
  Replot();
  status_->setText(tr("%1 + %2 Pareto points")
                       .arg(current_front_->points().size())
                       .arg(original_front_->points().size()));
  emit computed();
}

void RdChart::FitAxes() {
  double max_rate = 0.1, max_kg = 0.1;
  for (QXYSeries* series :
       {static_cast<QXYSeries*>(current_front_), static_cast<QXYSeries*>(original_front_),
        static_cast<QXYSeries*>(current_point_)}) {
    for (const QPointF& p : series->points()) {
      max_rate = std::max(max_rate, p.x());
      max_kg = std::max(max_kg, p.y());
    }
  }
  for (auto [axis, max_value] : {std::pair{rate_axis_, max_rate}, std::pair{kg_axis_, max_kg}}) {
    const RoundAxis round = RoundAxisTo(max_value * 1.02);  // the last point inside the frame
    axis->setRange(0, round.max);
    axis->setTickCount(round.ticks);
    axis->setLabelFormat("%g");
  }
}

void RdChart::setSession(const InspectionSession* session) {
  auto mark = [this, session] {
    const auto& outcome = session->outcome();
    if (!outcome) return;
    setCurrentPoint(outcome->stats.bpfv_no_key, outcome->measures.kg, outcome->measures.sted);
    // The first outcome of a new original: sweep around its options in the background.
    if (!swept_this_original_ && original_ == session->original()) {
      swept_this_original_ = true;
      EncoderOptions around = outcome->options;
      around.target_clusters =
          around.target_clusters > 0 ? around.target_clusters : outcome->stats.clusters;
      compute(around);
    }
  };
  connect(session, &InspectionSession::originalChanged, this,
          [this, session] { setOriginal(session->original()); });
  connect(session, &InspectionSession::outcomeChanged, this, mark);
  if (session->original()) setOriginal(session->original());
  mark();
}

}  // namespace famc::widgets
