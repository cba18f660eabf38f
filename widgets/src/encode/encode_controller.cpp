#include "famc/widgets/encode_controller.h"

#include <QPointer>
#include <QThread>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>

#include "famc/progress.h"
#include "famc/rate_control.h"
#include "famc/widgets/core/heatmap_values.h"

namespace famc::widgets {

struct EncodeController::JobResult {
  int64_t generation = 0;
  int64_t request_id = 0;
  StatusOr<std::shared_ptr<EncodeOutcome>> outcome = InternalError("not run");
};

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Forwards progress to the GUI thread at most every 40 ms or 2 %, so a chatty stage cannot
// flood the event queue.
class ProgressForwarder {
 public:
  ProgressForwarder(QPointer<EncodeController> target, double begin, double end)
      : target_(target), begin_(begin), end_(end) {}

  void operator()(double fraction, std::string_view stage) {
    const int percent = static_cast<int>(100 * (begin_ + (end_ - begin_) * fraction));
    const Clock::time_point now = Clock::now();
    {
      std::lock_guard lock(state_->mutex);
      if (percent < state_->last_percent + 2 && now - state_->last_time < kInterval) return;
      state_->last_percent = percent;
      state_->last_time = now;
    }
    QPointer<EncodeController> target = target_;
    const QString name = QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()));
    QMetaObject::invokeMethod(
        target.data(),
        [target, percent, name] {
          if (target) emit target->progressChanged(percent, name);
        },
        Qt::QueuedConnection);
  }

 private:
  static constexpr auto kInterval = std::chrono::milliseconds(40);
  struct State {
    std::mutex mutex;
    int last_percent = -100;
    Clock::time_point last_time{};
  };
  QPointer<EncodeController> target_;
  double begin_, end_;
  std::shared_ptr<State> state_ = std::make_shared<State>();
};

// Encodes with fixed options, or through the rate or quality control for a target (then the
// outcome's options are the chosen ones).
StatusOr<EncodeResult> EncodeForOutcome(Encoder& encoder, EncodeOutcome& outcome,
                                        const EncodeTarget& target,
                                        const ProgressContext& progress) {
  if (target.kind == EncodeTarget::Kind::kNone) return encoder.Encode(outcome.options, progress);
  RdSweepOptions sweep;
  sweep.base = outcome.options;
  sweep.measure_sted = false;
  StatusOr<RateControlResult> chosen = InternalError("no target");
  if (target.kind == EncodeTarget::Kind::kRate) {
    RateControlOptions rate_control;
    rate_control.target_bpfv = target.value;
    rate_control.sweep = sweep;
    chosen = EncodeAtTargetRate(encoder, rate_control, progress);
    outcome.target_bpfv = target.value;
  } else {
    QualityControlOptions quality_control;
    quality_control.measure =
        target.kind == EncodeTarget::Kind::kKg ? QualityMeasure::kKg : QualityMeasure::kSted;
    quality_control.target = target.value;
    quality_control.sweep = sweep;
    chosen = EncodeAtTargetQuality(encoder, quality_control, progress);
  }
  if (!chosen.ok()) return chosen.status();
  outcome.options = chosen->best.options;
  outcome.options.threads = sweep.base.threads;
  outcome.target = target;
  outcome.rate_candidates = chosen->candidates;
  return std::move(chosen->encoded);
}

StatusOr<std::shared_ptr<EncodeOutcome>> RunJob(Encoder& encoder, const Animation& original,
                                                const EncoderOptions& options,
                                                const EncodeTarget& encode_target,
                                                std::shared_ptr<const CancellationToken> cancel,
                                                QPointer<EncodeController> target) {
  auto outcome = std::make_shared<EncodeOutcome>();
  outcome->options = options;
  ProgressContext encode_progress{ProgressForwarder(target, 0.0, 0.85), cancel};
  StatusOr<EncodeResult> encoded =
      EncodeForOutcome(encoder, *outcome, encode_target, encode_progress);
  if (!encoded.ok()) return encoded.status();
  outcome->stats = encoded->stats;
  outcome->bytes = std::move(encoded->bytes);
  if (cancel->cancelled()) return CancelledError("re-encode cancelled");

  // The view shows the encoder's closed-loop reconstruction, which is bit-identical to decoding
  // the bytes (the codec's tests check it), so there is no second decode.
  ProgressForwarder(target, 0.85, 1.0)(0.0, "error analysis");
  MeasureOptions measure;
  measure.threads = outcome->options.threads;
  const Clock::time_point measure_start = Clock::now();
  StatusOr<ErrorAnalysis> analysis =
      AnalyzeError(original, encoded->reconstruction, measure, true, true);
  outcome->measure_seconds = SecondsSince(measure_start);
  if (!analysis.ok()) return analysis.status();
  outcome->partition = std::move(encoded->partition);
  const VertexWeights& weights = encoded->weights;
  outcome->own_weight.assign(static_cast<size_t>(original.vertex_count), 1.0f);
  for (int32_t v = 0;
       v + 1 < static_cast<int32_t>(weights.offset.size()) && v < original.vertex_count; ++v) {
    if (weights.offset[v] < weights.offset[v + 1]) {
      outcome->own_weight[v] = weights.weight[weights.offset[v]];
    }
  }
  outcome->decoded = std::make_shared<const Animation>(std::move(encoded->reconstruction));
  if (cancel->cancelled()) return CancelledError("re-encode cancelled");
  outcome->measures = analysis->measures;
  outcome->maps = std::move(analysis->maps);
  outcome->frames = std::move(analysis->frames);
  SummariseMaps(*outcome);
  return outcome;
}

}  // namespace

EncodeController::EncodeController(QObject* parent) : QObject(parent) {
  pool_.setMaxThreadCount(1);
  connect(&watcher_, &QFutureWatcher<std::shared_ptr<JobResult>>::finished, this,
          &EncodeController::OnJobFinished);
}

EncodeController::~EncodeController() {
  cancel();
  watcher_.waitForFinished();
}

void EncodeController::setOriginal(std::shared_ptr<const Animation> original) {
  cancel();
  ++generation_;
  original_ = std::move(original);
  encoder_ = original_ ? std::make_shared<Encoder>(original_) : nullptr;
  last_result_.reset();
}

int64_t EncodeController::requestEncode(const EncoderOptions& options, double target_bpfv) {
  return requestEncode(options, EncodeTarget::Rate(target_bpfv));
}

int64_t EncodeController::requestEncode(const EncoderOptions& options, const EncodeTarget& target) {
  if (!original_) return 0;
  EncoderOptions run = options;
  if (run.threads == 0) run.threads = std::max(1, QThread::idealThreadCount());
  const int64_t id = next_request_id_++;
  queued_ = Request{id, run, target};
  if (watcher_.isRunning()) {
    if (running_cancel_) running_cancel_->Cancel();  // OnJobFinished starts the queued one
  } else {
    StartQueued();
  }
  return id;
}

void EncodeController::cancel() {
  queued_.reset();
  if (running_cancel_) running_cancel_->Cancel();
}

bool EncodeController::isBusy() const { return watcher_.isRunning() || queued_.has_value(); }

void EncodeController::StartQueued() {
  if (!queued_ || !encoder_ || watcher_.isRunning()) return;
  const auto [id, options, encode_target] = *queued_;
  queued_.reset();
  running_cancel_ = std::make_shared<CancellationToken>();
  std::shared_ptr<const CancellationToken> cancel = running_cancel_;
  std::shared_ptr<Encoder> encoder = encoder_;
  std::shared_ptr<const Animation> original = original_;
  QPointer<EncodeController> self = this;
  const int64_t generation = generation_;
  emit encodeStarted(id);
  watcher_.setFuture(QtConcurrent::run(&pool_, [=]() {
    auto result = std::make_shared<JobResult>();
    result->generation = generation;
    result->request_id = id;
    try {
      result->outcome = RunJob(*encoder, *original, options, encode_target, cancel, self);
    } catch (const std::exception& e) {
      result->outcome = InternalError(std::string("re-encode failed: ") + e.what());
    } catch (...) {
      result->outcome = InternalError("re-encode failed with an unknown exception");
    }
    return result;
  }));
}

void EncodeController::OnJobFinished() {
  running_cancel_.reset();
  std::shared_ptr<JobResult> result = watcher_.result();
  if (result->generation == generation_) {
    if (result->outcome.ok()) {
      result->outcome.value()->request_id = result->request_id;
      last_result_ = std::move(result->outcome).value();
      emit resultReady(result->request_id);
    } else if (result->outcome.status().code() != StatusCode::kCancelled) {
      emit encodeFailed(result->request_id,
                        QString::fromStdString(result->outcome.status().ToString()));
    }
  }
  StartQueued();
}

}  // namespace famc::widgets
