#include "interaction_benchmark.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "famc/widgets/animation_opener.h"
#include "famc/widgets/animation_view.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/encode_panel.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/stall_meter.h"
#include "famc/widgets/timeline_widget.h"

namespace famc::inspector {

namespace {

using widgets::EncodeOutcome;
using widgets::InspectorWindow;

// Runs the event loop until `done` holds (checked every millisecond) or `timeout_s` passes.
bool WaitUntil(const std::function<bool()>& done, double timeout_s) {
  if (done()) return true;
  QEventLoop loop;
  QTimer tick;
  tick.setTimerType(Qt::PreciseTimer);
  tick.setInterval(1);
  QElapsedTimer clock;
  clock.start();
  bool reached = false;
  QObject::connect(&tick, &QTimer::timeout, &loop, [&] {
    reached = done();
    if (reached || clock.elapsed() > timeout_s * 1e3) loop.quit();
  });
  tick.start();
  loop.exec();
  return reached;
}

// Knows when the decoded view has rendered the session's current decoded animation: the view's
// render count is noted when the session changes it, and a render after that has shown it.
class DecodedViewWatch {
 public:
  explicit DecodedViewWatch(InspectorWindow& window) : window_(window) {
    // Connected after the window's own views, so the view already holds the new animation.
    QObject::connect(window.session(), &widgets::InspectionSession::decodedChanged, &window,
                     [this] {
                       renders_before_ = window_.decodedView()->renderCount();
                       window_.decodedView()->requestRender();
                     });
  }

  // `outcome` is the session's outcome and the decoded view has rendered its animation.
  bool Shows(const std::shared_ptr<const EncodeOutcome>& outcome) const {
    widgets::AnimationView* view = window_.decodedView();
    return outcome != nullptr && window_.session()->outcome() == outcome &&
           view->animation() == outcome->decoded && view->renderCount() > renders_before_;
  }

 private:
  InspectorWindow& window_;
  int renders_before_ = 0;
};

struct Change {
  std::string name;  // "qr", "qt", "clusters"
  std::vector<double> seconds;
  std::vector<double> encode_s, analysis_s;  // of each change's outcome (EncodeOutcome)
  double median() const {
    std::vector<double> sorted = seconds;
    std::sort(sorted.begin(), sorted.end());
    return sorted.empty() ? -1 : sorted[sorted.size() / 2];
  }
};

class Benchmark {
 public:
  Benchmark(InspectorWindow& window, const InteractionBenchmarkOptions& options)
      : window_(window), options_(options), watch_(window) {}

  int Run(const QString& path);

 private:
  // Sets a control to `value` and waits until the view shows an outcome that `matches`.
  bool TimeChange(Change& change, const std::function<void()>& set,
                  const std::function<bool(const EncodeOutcome&)>& matches);
  bool ShownOutcomeMatches(const std::function<bool(const EncodeOutcome&)>& matches) const {
    const std::shared_ptr<const EncodeOutcome>& last = window_.encodeController()->lastResult();
    return last != nullptr && matches(*last) && watch_.Shows(last);
  }
  // A cluster-count change, then after `head_start_ms` a qr change: the time from the qr change
  // until the controller has stopped the older job and started the newer one.
  bool TimeCancel(int clusters, int qr, double head_start_ms);
  void Print() const;
  int Fail(const std::string& message) const {
    std::fprintf(stderr, "--benchmark-interaction: %s\n", message.c_str());
    return 1;
  }

  // Ends a step of the run: notes the meter's longest stalls in it under `name`, then resets it.
  void EndStep(widgets::StallMeter& meter, const std::string& name) {
    step_stalls_.push_back({name, meter.longestWallMs(), meter.longestCpuMs()});
    meter.reset();
  }
  struct StepStall {
    std::string step;
    double wall_ms, cpu_ms;
  };

  InspectorWindow& window_;
  InteractionBenchmarkOptions options_;
  DecodedViewWatch watch_;
  std::optional<std::string> encode_error_;
  double load_s_ = -1, first_view_s_ = -1, load_stall_ms_ = -1, max_stall_ms_ = -1;
  double max_stall_cpu_ms_ = -1, playback_fps_ = -1;
  double cancel_ms_ = -1;            // newer change to the newer job's start
  bool cancel_hit_running_ = false;  // the older job was still running at the newer change
  int vertices_ = 0, frames_ = 0, clusters_ = 0, threads_ = 0;
  std::vector<Change> changes_;
  std::vector<StepStall> step_stalls_;  // "load", then each control, "cancel", "playback"
};

bool Benchmark::TimeChange(Change& change, const std::function<void()>& set,
                           const std::function<bool(const EncodeOutcome&)>& matches) {
  QElapsedTimer clock;
  clock.start();
  set();
  if (!WaitUntil([&] { return encode_error_ || ShownOutcomeMatches(matches); },
                 options_.timeout_s) ||
      encode_error_) {
    return false;
  }
  change.seconds.push_back(clock.nsecsElapsed() / 1e9);
  const EncodeOutcome& outcome = *window_.encodeController()->lastResult();
  change.encode_s.push_back(outcome.stats.seconds);
  change.analysis_s.push_back(std::max(outcome.decode_seconds, outcome.measure_seconds));
  return true;
}

bool Benchmark::TimeCancel(int clusters, int qr, double head_start_ms) {
  widgets::EncodeController* controller = window_.encodeController();
  widgets::EncodePanel* panel = window_.encodePanel();
  QElapsedTimer clock;
  clock.start();
  panel->clusterSpinBox()->setValue(clusters);
  WaitUntil([&] { return clock.nsecsElapsed() / 1e6 >= head_start_ms; }, 1 + head_start_ms / 1e3);
  cancel_hit_running_ = controller->isBusy();
  std::optional<double> started_ms;
  const QMetaObject::Connection started =
      QObject::connect(controller, &widgets::EncodeController::encodeStarted, &window_,
                       [&](qint64) { started_ms = clock.nsecsElapsed() / 1e6; });
  clock.start();
  panel->qrSlider()->setValue(qr);
  const bool reached = WaitUntil(
      [&] {
        return encode_error_ || ShownOutcomeMatches([&](const EncodeOutcome& o) {
                 return o.options.qr == qr && o.options.target_clusters == clusters;
               });
      },
      options_.timeout_s);
  QObject::disconnect(started);
  if (!reached || encode_error_ || !started_ms) return false;
  cancel_ms_ = *started_ms;
  return true;
}

int Benchmark::Run(const QString& path) {
  widgets::EncodeController* controller = window_.encodeController();
  QObject::connect(
      controller, &widgets::EncodeController::encodeFailed, &window_,
      [this](qint64, const QString& message) { encode_error_ = message.toStdString(); });
  std::optional<bool> loaded;
  QString load_message;
  QObject::connect(window_.opener(), &widgets::AnimationOpener::loadFinished, &window_,
                   [&](bool ok, const QString&, const QString& message) {
                     loaded = ok;
                     load_message = message;
                   });
  widgets::StallMeter meter;
  QElapsedTimer clock;
  clock.start();
  if (!window_.opener()->open(path)) return Fail("cannot open " + path.toStdString());
  if (!WaitUntil([&] { return loaded.has_value(); }, options_.timeout_s) || !*loaded)
    return Fail("loading failed: " + load_message.toStdString());
  load_s_ = clock.nsecsElapsed() / 1e9;
  if (!WaitUntil([&] { return encode_error_ || watch_.Shows(controller->lastResult()); },
                 options_.timeout_s) ||
      encode_error_) {
    return Fail("the first encode did not reach the view: " + encode_error_.value_or("timeout"));
  }
  first_view_s_ = clock.nsecsElapsed() / 1e9;
  load_stall_ms_ = meter.longestWallMs();
  EndStep(meter, "load");

  const std::shared_ptr<const EncodeOutcome> first = controller->lastResult();
  vertices_ = first->decoded->vertex_count;
  frames_ = first->decoded->frame_count;
  clusters_ = first->stats.clusters;
  threads_ = first->options.threads;
  widgets::EncodePanel* panel = window_.encodePanel();
  struct Control {
    const char* name;
    std::function<void(int)> set;
    std::function<int(const EncodeOutcome&)> value;
    int a, b;  // alternated
  };
  const int qr = panel->qrSlider()->value(), qt = panel->qtSlider()->value();
  const int clusters = std::max(2, clusters_ * 3 / 4);
  const Control controls[] = {
      {"qr", [panel](int v) { panel->qrSlider()->setValue(v); },
       [](const EncodeOutcome& o) { return o.options.qr; }, qr > 2 ? qr - 2 : qr + 2, qr},
      {"qt", [panel](int v) { panel->qtSlider()->setValue(v); },
       [](const EncodeOutcome& o) { return o.options.qt; }, qt > 1 ? qt - 1 : qt + 1, qt},
      {"clusters", [panel](int v) { panel->clusterSpinBox()->setValue(v); },
       [](const EncodeOutcome& o) { return o.options.target_clusters; }, clusters,
       clusters + std::max(1, clusters / 4)},
  };
  for (const Control& control : controls) {
    Change& change = changes_.emplace_back();
    change.name = control.name;
    for (int i = 0; i < std::max(1, options_.repeats); ++i) {
      const int value = i % 2 == 0 ? control.a : control.b;
      if (!TimeChange(
              change, [&] { control.set(value); },
              [&](const EncodeOutcome& o) { return control.value(o) == value; })) {
        return Fail(std::string("the ") + control.name + " change to " + std::to_string(value) +
                    " did not reach the view: " + encode_error_.value_or("timeout"));
      }
    }
    EndStep(meter, control.name);
  }

  const int other_qr = panel->qrSlider()->value() == controls[0].a ? controls[0].b : controls[0].a;
  if (!TimeCancel(clusters + 1, other_qr, 300))
    return Fail("a change during a cluster-count change did not reach the view: " +
                encode_error_.value_or("timeout"));
  EndStep(meter, "cancel");

  const int renders_before = window_.decodedView()->renderCount();
  QElapsedTimer playing;
  playing.start();
  window_.timeline()->play();
  WaitUntil([&] { return playing.elapsed() >= options_.playback_s * 1e3; },
            options_.playback_s + 1);
  window_.timeline()->pause();
  playback_fps_ =
      (window_.decodedView()->renderCount() - renders_before) / (playing.nsecsElapsed() / 1e9);
  EndStep(meter, "playback");
  max_stall_ms_ = max_stall_cpu_ms_ = 0;
  for (const StepStall& s : step_stalls_) {
    if (s.step == "load") continue;
    max_stall_ms_ = std::max(max_stall_ms_, s.wall_ms);
    max_stall_cpu_ms_ = std::max(max_stall_cpu_ms_, s.cpu_ms);
  }
  Print();
  return 0;
}

void Benchmark::Print() const {
  if (options_.json) {
    nlohmann::json j = {{"vertices", vertices_},
                        {"frames", frames_},
                        {"clusters", clusters_},
                        {"encoder_threads", threads_},
                        {"load_s", load_s_},
                        {"first_view_s", first_view_s_},
                        {"load_stall_ms", load_stall_ms_},
                        {"max_stall_ms", max_stall_ms_},
                        {"max_stall_cpu_ms", max_stall_cpu_ms_},
                        {"playback_fps", playback_fps_},
                        {"cancel_ms", cancel_ms_},
                        {"cancel_hit_running_job", cancel_hit_running_}};
    for (const StepStall& s : step_stalls_)
      j["stall_ms_by_step"][s.step] = {{"wall", s.wall_ms}, {"cpu", s.cpu_ms}};
    for (const Change& c : changes_) {
      j[c.name + "_change_s"] = c.median();
      j[c.name + "_change_runs"] = {
          {"seconds", c.seconds}, {"encode_s", c.encode_s}, {"analysis_s", c.analysis_s}};
    }
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("input: %d vertices, %d frames, %d clusters; encoder threads %d\n", vertices_,
              frames_, clusters_, threads_);
  std::printf("load_s %.3f\nfirst_view_s %.3f\n", load_s_, first_view_s_);
  for (const Change& c : changes_) {
    std::printf("%s_change_s %.3f (runs:", c.name.c_str(), c.median());
    for (size_t i = 0; i < c.seconds.size(); ++i)
      std::printf(" %.3f [encode %.3f, analysis %.3f]", c.seconds[i], c.encode_s[i],
                  c.analysis_s[i]);
    std::printf(")\n");
  }
  std::printf("max_stall_ms %.1f (GUI-thread CPU %.1f ms; before the first view %.1f ms)\n",
              max_stall_ms_, max_stall_cpu_ms_, load_stall_ms_);
  std::printf("stall_ms by step (wall / GUI-thread CPU):");
  for (const StepStall& s : step_stalls_)
    std::printf(" %s %.1f / %.1f", s.step.c_str(), s.wall_ms, s.cpu_ms);
  std::printf("\nplayback_fps %.1f\n", playback_fps_);
  std::printf(
      "cancel_ms %.1f (a qr change 300 ms into a cluster-count change, until the newer job "
      "started; the older one %s)\n",
      cancel_ms_, cancel_hit_running_ ? "was running" : "had already finished");
}

}  // namespace

int RunInteractionBenchmark(InspectorWindow& window, const QString& path,
                            const InteractionBenchmarkOptions& options) {
  Benchmark benchmark(window, options);
  return benchmark.Run(path);
}

}  // namespace famc::inspector
