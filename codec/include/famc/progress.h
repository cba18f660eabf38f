// famc/progress.h: progress reporting and cooperative cancellation for long operations.
//
// A ProgressCallback receives a fraction in [0, 1] of the current operation and a short stage
// name; it is called from the thread running the operation (never concurrently with itself) and
// must be cheap. A CancellationToken is shared between the caller and the operation; Cancel() is
// thread-safe and the operation returns StatusCode::kCancelled at its next check.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string_view>

namespace famc {

using ProgressCallback = std::function<void(double fraction, std::string_view stage)>;

class CancellationToken {
 public:
  void Cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

// What long operations take: both members may be empty/null.
struct ProgressContext {
  ProgressCallback progress;
  std::shared_ptr<const CancellationToken> cancel;

  bool cancelled() const { return cancel && cancel->cancelled(); }
  void Report(double fraction, std::string_view stage) const {
    if (progress) progress(fraction, stage);
  }
};

}  // namespace famc
