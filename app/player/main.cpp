// famc-play FILE.famc [--capture FRAME OUT.png] [--benchmark] [--size WxH] [--colour MODE]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "cli_conventions.h"
#include "interactive_player.h"
#include "offscreen_commands.h"
#include "stream_loading.h"

namespace {

constexpr const char* kDescription =
    "famc-play: GPU player of .famc streams.\n"
    "  (no option)   interactive player: Space play/pause, Left/Right step, L loop, +/- speed,\n"
    "                C colouring, S screenshot, left drag orbit, wheel zoom, Esc quit";

struct Args {
  std::string file;
  bool capture = false, benchmark = false;
  int capture_frame = 0;
  std::string capture_out;
  famc::player::CaptureOptions capture_options;
};

// Registers the options on `app`; after a successful parse, Finish fills the values parsed as
// text (the size, the capture's frame).
struct Options {
  std::vector<std::string> capture;
  std::string size;
  std::string colour;
};

void Register(CLI::App& app, Args& a, Options& o) {
  app.add_option("file", a.file, "the .famc stream to play")->required();
  auto* capture = app.add_option("--capture", o.capture,
                                 "render frame FRAME offscreen (default 320x240) to OUT.png and "
                                 "exit")
                      ->expected(2)
                      ->type_name("FRAME OUT.png");
  auto* benchmark = app.add_flag("--benchmark", a.benchmark,
                                 "frames per second of GPU and CPU reconstruction of every frame");
  capture->excludes(benchmark);
  app.add_option("--size", o.size, "offscreen size WxH, 1 <= W, H <= 8192")->type_name("WxH");
  std::vector<std::string> colours;
  for (int m = 0; m < famc::player::kColourModeCount; ++m)
    colours.push_back(famc::player::ColourModeName(static_cast<famc::player::ColourMode>(m)));
  app.add_option("--colour", o.colour, "colouring of the capture")
      ->check(CLI::IsMember(colours))
      ->type_name("MODE");
}

bool ParseInt(const std::string& text, int& out) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || v < -1'000'000'000L || v > 1'000'000'000L)
    return false;
  out = static_cast<int>(v);
  return true;
}

// The values CLI11 keeps as text; an error message, empty on success.
std::string Finish(const Options& o, Args& a) {
  if (!o.capture.empty()) {
    if (!ParseInt(o.capture[0], a.capture_frame))
      return "--capture: frame '" + o.capture[0] + "' is not an integer";
    a.capture_out = o.capture[1];
    a.capture = true;
  }
  if (!o.size.empty()) {
    int w = 0, h = 0;
    const size_t x = o.size.find('x');
    if (x == std::string::npos || !ParseInt(o.size.substr(0, x), w) ||
        !ParseInt(o.size.substr(x + 1), h) || w < 1 || h < 1 || w > 8192 || h > 8192)
      return "--size: '" + o.size + "' is not WxH with 1 <= W, H <= 8192";
    a.capture_options.width = w;
    a.capture_options.height = h;
  }
  for (int m = 0; m < famc::player::kColourModeCount; ++m)
    if (o.colour == famc::player::ColourModeName(static_cast<famc::player::ColourMode>(m)))
      a.capture_options.colour = static_cast<famc::player::ColourMode>(m);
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
  CLI::App app{kDescription};
  famc::app::UseFamcConventions(app, "famc-play");
  Args args;
  Options options;
  Register(app, args, options);
  FAMC_CLI_PARSE(app, argc, argv);
  if (const std::string error = Finish(options, args); !error.empty()) {
    std::fprintf(stderr, "famc-play: %s\n%s\n", error.c_str(), famc::app::UsageLine(&app).c_str());
    return 2;
  }
  try {
    return Run(args);
  } catch (const std::exception& e) {  // e.g. std::bad_alloc from a driver or the STL
    std::fprintf(stderr, "famc-play: internal error: %s\n", e.what());
    return 1;
  }
}
