// famc/widgets/encode_controller.h: live re-encoding of the loaded animation in the background.
//
// The controller owns one staged famc::Encoder per original animation and runs, on a worker
// thread (QtConcurrent), Encode -> Decode(bytes) -> AnalyzeError (with the per-vertex maps). Only
// one job runs at a time: requestEncode() while a job runs cancels it through its
// famc::CancellationToken and queues the new options (the newest request wins; older queued ones
// are dropped). Results, progress and errors arrive as signals on the GUI thread; the GUI thread
// never waits for the codec except in the destructor (which cancels first). The job runs on the
// controller's own one-thread pool at a lower CPU priority (nice 10 on Linux). A failed encode
// keeps the last good result. GUI thread only (the signals are emitted on the GUI thread).
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "famc/animation.h"
#include "famc/encoder.h"
#include "famc/metrics.h"
#include "famc/options.h"
#include "famc/widgets/core/encode_outcome.h"

namespace famc {
class CancellationToken;
}

namespace famc::widgets {

class EncodeController : public QObject {
  Q_OBJECT

 public:
  explicit EncodeController(QObject* parent = nullptr);
  // Cancels a running job and waits for it to return.
  ~EncodeController() override;

  // The animation to encode (shared, not copied; must not change afterwards). Cancels a running
  // job, drops any queued request and the last result. Null clears.
  void setOriginal(std::shared_ptr<const Animation> original);
  const std::shared_ptr<const Animation>& original() const { return original_; }

  // Encodes the original with `options` in the background; returns the request id (0 when no
  // original is set, nothing done). options.threads == 0 uses all cores but one (at least one).
  // target_bpfv > 0 runs the rate control instead (famc::EncodeAtTargetRate with `options` as
  // the base: improvements, key bits): the outcome's options are the ones it chose, and a target
  // no parameters reach fails with encodeFailed (the last result stays).
  int64_t requestEncode(const EncoderOptions& options, double target_bpfv = 0);
  // Cancels the running job and drops the queued request.
  void cancel();

  bool isBusy() const;
  // The newest successful result; null before the first one.
  const std::shared_ptr<const EncodeOutcome>& lastResult() const { return last_result_; }

 signals:
  void encodeStarted(qint64 request_id);
  // percent 0..100 of the running job, `stage` a short stage name.
  void progressChanged(int percent, const QString& stage);
  // lastResult() now holds a new outcome.
  void resultReady(qint64 request_id);
  // The job failed (not cancelled); the last result stays. `message` is the Status text.
  void encodeFailed(qint64 request_id, const QString& message);

 private:
  struct Job;
  struct JobResult;
  void StartQueued();
  void OnJobFinished();

  std::shared_ptr<const Animation> original_;
  std::shared_ptr<Encoder> encoder_;
  int64_t generation_ = 0;  // bumped by setOriginal: results of older generations are dropped
  int64_t next_request_id_ = 1;
  struct Request {
    int64_t id = 0;
    EncoderOptions options;
    double target_bpfv = 0;
  };
  std::optional<Request> queued_;
  std::shared_ptr<CancellationToken> running_cancel_;
  std::shared_ptr<const EncodeOutcome> last_result_;
  QThreadPool pool_;  // one thread, niced below the GUI thread
  QFutureWatcher<std::shared_ptr<JobResult>> watcher_;
};

}  // namespace famc::widgets
