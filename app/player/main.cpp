// famc-play FILE.famc [--capture FRAME OUT.png] [--benchmark] [--size WxH] [--colour MODE]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "interactive_player.h"
#include "offscreen_commands.h"
#include "stream_loading.h"

namespace {

constexpr const char* kUsage =
    "usage: famc-play FILE.famc [--capture FRAME OUT.png] [--benchmark] [--size WxH]\n"
    "                 [--colour grey|cluster|w0|residual]\n"
    "  (no option)   interactive player: Space play/pause, Left/Right step, L loop, +/- speed,\n"
    "                C colouring, S screenshot, left drag orbit, wheel zoom, Esc quit\n"
    "  --capture     render frame FRAME offscreen (default 320x240) to OUT.png and exit\n"
    "  --benchmark   frames per second of GPU and CPU reconstruction of every frame\n";

struct Args {
  std::string file;
  bool capture = false, benchmark = false;
  int capture_frame = 0;
  std::string capture_out;
  famc::player::CaptureOptions capture_options;
};

bool ParseInt(const char* text, int& out) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < -1'000'000'000L || v > 1'000'000'000L) return false;
  out = static_cast<int>(v);
  return true;
}

bool ParseColour(const std::string& name, famc::player::ColourMode& out) {
  for (int m = 0; m < famc::player::kColourModeCount; ++m)
    if (name == famc::player::ColourModeName(static_cast<famc::player::ColourMode>(m))) {
      out = static_cast<famc::player::ColourMode>(m);
      return true;
    }
  return false;
}

// Returns an error message, empty on success.
std::string ParseArgs(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--capture") {
      if (i + 2 >= argc) return "--capture needs FRAME and OUT.png";
      if (!ParseInt(argv[i + 1], a.capture_frame))
        return std::string("--capture: frame '") + argv[i + 1] + "' is not an integer";
      a.capture_out = argv[i + 2];
      a.capture = true;
      i += 2;
    } else if (arg == "--benchmark") {
      a.benchmark = true;
    } else if (arg == "--size" && has_value) {
      int w = 0, h = 0;
      const std::string v = argv[++i];
      const size_t x = v.find('x');
      if (x == std::string::npos || !ParseInt(v.substr(0, x).c_str(), w) ||
          !ParseInt(v.substr(x + 1).c_str(), h) || w < 1 || h < 1 || w > 8192 || h > 8192)
        return "--size: '" + v + "' is not WxH with 1 <= W, H <= 8192";
      a.capture_options.width = w;
      a.capture_options.height = h;
    } else if (arg == "--colour" && has_value) {
      if (!ParseColour(argv[++i], a.capture_options.colour))
        return std::string("--colour: unknown mode '") + argv[i] + "'";
    } else if (arg == "-h" || arg == "--help") {
      return "help";
    } else if (!arg.empty() && arg[0] == '-') {
      return "unknown option '" + arg + "'";
    } else if (a.file.empty()) {
      a.file = arg;
    } else {
      return "more than one input file ('" + a.file + "', '" + arg + "')";
    }
  }
  if (a.file.empty()) return "missing FILE.famc";
  if (a.capture && a.benchmark) return "--capture and --benchmark cannot be combined";
  return {};
}

int Fail(const famc::Status& s) {
  std::fprintf(stderr, "famc-play: %s\n", s.ToString().c_str());
  return 1;
}

int Run(const Args& a) {
  using namespace famc::player;
  auto stream = LoadStream(a.file);
  if (!stream.ok()) return Fail(stream.status());
  const famc::DecodedParts& parts = stream->parts;
  if (a.capture) {
    if (famc::Status s = CaptureFrame(parts, a.capture_frame, a.capture_out, a.capture_options);
        !s.ok())
      return Fail(s);
    std::printf("%s: frame %d written to %s\n", a.file.c_str(), a.capture_frame,
                a.capture_out.c_str());
    return 0;
  }
  if (a.benchmark) {
    const int w = a.capture_options.width, h = a.capture_options.height;
    auto r = RunBenchmark(parts, w, h, 1.0);
    if (!r.ok()) return Fail(r.status());
    std::printf("%s: %d vertices, %d frames, %d clusters, decode %.1f ms\n", a.file.c_str(),
                parts.vertex_count, parts.frame_count, parts.cluster_count,
                stream->decode_seconds * 1000);
    std::printf("gpu render %dx%d: %.1f frames/s\n", w, h, r->gpu_render_fps);
    std::printf("gpu reconstruction (transform feedback): %.1f frames/s\n", r->gpu_feedback_fps);
    std::printf("cpu reconstruction (PredictFrames + residual, 1 thread): %.1f frames/s\n",
                r->cpu_fps);
    return 0;
  }
  if (famc::Status s = RunInteractive(*stream, a.file); !s.ok()) return Fail(s);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (const std::string error = ParseArgs(argc, argv, args); !error.empty()) {
    if (error == "help") {
      std::printf("%s", kUsage);
      return 0;
    }
    std::fprintf(stderr, "famc-play: %s\n%s", error.c_str(), kUsage);
    return 2;
  }
  try {
    return Run(args);
  } catch (const std::exception& e) {  // e.g. std::bad_alloc from a driver or the STL
    std::fprintf(stderr, "famc-play: internal error: %s\n", e.what());
    return 1;
  }
}
