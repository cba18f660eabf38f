// bench_playback: playback frame rate of the inspector's two views (issue 5).
//
// Two AnimationViews side by side with one shared camera: the original on the left, the FAMC
// round trip (EncodeAnimation + Decode, default options) on the right with the displacement
// heatmap |p - p̂| / bbox diagonal set per frame, optionally (--overlay) the original drawn over
// the decoded view as the difference overlay. Frames are played as the
// inspector does (setFrame on both views, new scalars, Qt's coalesced repaint); the next frame
// starts once VTK has rendered this one in both views and the window is composed (render
// counters and famc::widgets::VtkViewWidget::frameSwapped). Reports
// frames per second (a frame = both views updated and rendered), and mean and worst frame time.
//
// Usage (needs an X server):
//   FAMC_UNPACKED_DATA=/work/main/build/data-cache xvfb-run -a -s "-screen 0 1600x1000x24" \
//     bench_playback [INPUT] [--passes N] [--size WxH] [--overlay] [--lines] [--no-decode]
//                    [--no-heatmap] [--json FILE]
// INPUT defaults to the shared dance sequence, else the build's sample (with a message).
#include <sys/resource.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QTimer>
#include <QWidget>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "famc/animation.h"
#include "famc/decoder.h"
#include "famc/encoder.h"
#include "famc/io.h"
#include "famc/widgets/animation_view.h"
#include "famc/widgets/surface_format.h"
#include "test_data.h"

namespace {

struct Arguments {
  std::filesystem::path input;
  std::filesystem::path json;
  int passes = 3;
  int width = 640;
  int height = 480;
  bool decode = true;
  bool heatmap = true;
  bool overlay = false;
  bool lines = false;
};

[[noreturn]] void Fail(const std::string& message) {
  std::fprintf(stderr, "bench_playback: %s\n", message.c_str());
  std::exit(1);
}

Arguments ParseArguments(int argc, char** argv) {
  Arguments args;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) Fail(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--passes") {
      args.passes = std::atoi(value().c_str());
      if (args.passes < 1) Fail("--passes must be at least 1");
    } else if (arg == "--size") {
      const std::string size = value();
      if (std::sscanf(size.c_str(), "%dx%d", &args.width, &args.height) != 2 || args.width < 64 ||
          args.height < 64) {
        Fail("--size must be WxH with both at least 64, got " + size);
      }
    } else if (arg == "--json") {
      args.json = value();
    } else if (arg == "--no-decode") {
      args.decode = false;
    } else if (arg == "--no-heatmap") {
      args.heatmap = false;
    } else if (arg == "--overlay") {
      args.overlay = true;
    } else if (arg == "--lines") {
      args.overlay = args.lines = true;
    } else if (!arg.empty() && arg[0] == '-') {
      Fail("unknown option " + arg);
    } else {
      args.input = arg;
    }
  }
  if (args.input.empty()) {
    if (auto dance = famc::testing::SharedSequence("dance")) {
      args.input = *dance;
    } else {
      args.input = famc::testing::SampleInput();
      std::fprintf(stderr,
                   "bench_playback: dance is not available (set FAMC_UNPACKED_DATA); using the "
                   "sample %s\n",
                   args.input.string().c_str());
    }
  }
  return args;
}

std::shared_ptr<const famc::Animation> Decoded(const famc::Animation& original) {
  auto encoded = famc::EncodeAnimation(original, famc::EncoderOptions{});
  if (!encoded.ok()) Fail("encoding failed: " + encoded.status().ToString());
  auto decoded = famc::Decode(encoded->bytes);
  if (!decoded.ok()) Fail("decoding failed: " + decoded.status().ToString());
  std::printf("encoded %s: %.3f bpfv\n", original.name.c_str(), encoded->stats.bpfv);
  return std::make_shared<const famc::Animation>(std::move(decoded->animation));
}

// |p - p̂| / diagonal per vertex of frame `frame`, into `out`.
void DisplacementError(const famc::Animation& a, const famc::Animation& b, int frame,
                       double diagonal, std::vector<float>& out) {
  out.resize(a.vertex_count);
  const float* p = a.frame(frame).data();
  const float* q = b.frame(frame).data();
  for (int v = 0; v < a.vertex_count; ++v) {
    const double dx = p[3 * v] - q[3 * v], dy = p[3 * v + 1] - q[3 * v + 1],
                 dz = p[3 * v + 2] - q[3 * v + 2];
    out[v] = static_cast<float>(std::sqrt(dx * dx + dy * dy + dz * dz) / diagonal);
  }
}

// User + system CPU seconds of this process so far (all threads, including Mesa's).
double ProcessCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

}  // namespace

int main(int argc, char** argv) {
  famc::widgets::SetDefaultSurfaceFormat();
  QApplication app(argc, argv);
  const Arguments args = ParseArguments(argc, argv);

  auto read = famc::ReadAnimation(args.input);
  if (!read.ok()) Fail(read.status().ToString());
  if (read->name.empty()) read->name = args.input.filename().string();
  auto original = std::make_shared<const famc::Animation>(std::move(*read));
  if (original->frame_count == 0) Fail(args.input.string() + " has no frames");
  const auto right_animation = args.decode ? Decoded(*original) : original;
  const double diagonal = std::max(famc::BoundingBoxDiagonal(*original), 1e-30);

  QWidget window;
  window.setWindowTitle("bench_playback");
  auto* layout = new QHBoxLayout(&window);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  auto* left = new famc::widgets::AnimationView(&window);
  auto* right = new famc::widgets::AnimationView(&window);
  for (auto* view : {left, right}) {
    view->setFixedSize(args.width, args.height);
    layout->addWidget(view);
  }
  if (auto s = left->setAnimation(original); !s.ok()) Fail(s.ToString());
  if (auto s = right->setAnimation(right_animation); !s.ok()) Fail(s.ToString());
  if (args.overlay) {
    if (auto s = right->setOverlayAnimation(original); !s.ok()) Fail(s.ToString());
    right->setOverlayDisplacementLines(args.lines);
  }
  std::vector<famc::widgets::VtkViewWidget*> shared = {left, right};
  famc::widgets::ShareCamera(shared);
  std::vector<famc::widgets::AnimationView*> views = {left, right};
  famc::widgets::ResetCameraToAnimations(views);
  window.show();

  // Wait until both views have rendered once (window mapped, GL initialised).
  QElapsedTimer startup;
  startup.start();
  while ((left->renderCount() == 0 || right->renderCount() == 0) && startup.elapsed() < 10000) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  }
  if (left->renderCount() == 0 || right->renderCount() == 0) Fail("the views never rendered");

  const int frames = original->frame_count;
  const int total = frames * args.passes;
  // Start from the last frame so that the first tick (frame 0) is a change like every other.
  left->setFrame(frames - 1);
  right->setFrame(frames - 1);
  QCoreApplication::processEvents();
  std::vector<float> error;
  std::vector<double> frame_ms;
  frame_ms.reserve(total);
  const int left_renders_before = left->renderCount();
  const int right_renders_before = right->renderCount();
  // One frame: set it on both views (each schedules a repaint, as the inspector's timeline
  // does), then let the event loop paint. The frame is done when both views have rendered it
  // (VTK render counters) and the window has been composed
  // (famc::widgets::VtkViewWidget::frameSwapped); only then does the next frame start. A watchdog
  // fails the run if a frame never renders.
  int next = 0;
  int left_target = 0, right_target = 0;
  bool waiting = false;
  std::chrono::steady_clock::time_point frame_start;
  QElapsedTimer wall;
  QTimer watchdog;
  watchdog.setSingleShot(true);
  watchdog.setInterval(10000);
  QObject::connect(&watchdog, &QTimer::timeout, [&] { Fail("a frame was not rendered in 10 s"); });
  auto advance = [&] {
    frame_start = std::chrono::steady_clock::now();
    const int frame = next % frames;
    left->setFrame(frame);
    right->setFrame(frame);
    if (args.heatmap) {
      DisplacementError(*original, *right_animation, frame, diagonal, error);
      (void)right->setPointScalars(error, 0.0, 0.01);
    }
    // setFrame() skips an unchanged frame (one-frame inputs): schedule the repaint anyway.
    left->requestRender();
    right->requestRender();
    left_target = left->renderCount() + 1;
    right_target = right->renderCount() + 1;
    waiting = true;
    watchdog.start();
  };
  auto on_swapped = [&] {
    if (!waiting || left->renderCount() < left_target || right->renderCount() < right_target) {
      return;
    }
    waiting = false;
    frame_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start)
            .count());
    if (++next == total) {
      watchdog.stop();
      app.quit();
      return;
    }
    QTimer::singleShot(0, advance);
  };
  QObject::connect(left, &famc::widgets::VtkViewWidget::frameSwapped, on_swapped);
  QObject::connect(right, &famc::widgets::VtkViewWidget::frameSwapped, on_swapped);
  const double cpu_before = ProcessCpuSeconds();
  wall.start();
  QTimer::singleShot(0, advance);
  app.exec();
  const double seconds = wall.nsecsElapsed() * 1e-9;
  const double cpu_ms_per_frame = (ProcessCpuSeconds() - cpu_before) * 1e3 / total;

  const int left_renders = left->renderCount() - left_renders_before;
  const int right_renders = right->renderCount() - right_renders_before;
  double sum = 0, worst = 0;
  for (double ms : frame_ms) {
    sum += ms;
    worst = std::max(worst, ms);
  }
  const double fps = total / seconds;
  const double mean = sum / total;
  std::printf("renders: left %d, right %d for %d frames; process CPU %.1f ms per frame\n",
              left_renders, right_renders, total, cpu_ms_per_frame);
  std::printf(
      "playback: %s %d vertices, %d frames x %d passes, %.1f fps (mean %.1f ms, worst %.1f ms)\n",
      original->name.c_str(), original->vertex_count, frames, args.passes, fps, mean, worst);
  if (left_renders < total || right_renders < total) {
    Fail("some frames were not rendered in both views");
  }
  if (!args.json.empty()) {
    const nlohmann::json report = {
        {"sequence", original->name},
        {"input", args.input.string()},
        {"vertices", original->vertex_count},
        {"triangles", original->triangles.size()},
        {"frames", frames},
        {"passes", args.passes},
        {"view_width", args.width},
        {"view_height", args.height},
        {"decoded", args.decode},
        {"heatmap", args.heatmap},
        {"overlay", args.overlay},
        {"displacement_lines", args.lines},
        {"fps", fps},
        {"mean_frame_ms", mean},
        {"worst_frame_ms", worst},
        {"wall_seconds", seconds},
        {"cpu_ms_per_frame", cpu_ms_per_frame},
        {"renders_left", left_renders},
        {"renders_right", right_renders},
    };
    std::ofstream out(args.json);
    out << report.dump(2) << "\n";
    if (!out) Fail("cannot write " + args.json.string());
  }
  return 0;
}
