#include "offscreen_commands.h"

#include <chrono>
#include <functional>
#include <string>

#include "gl_context.h"
#include "png_io.h"

namespace famc::player {
namespace {

void RenderFrame(const GpuAnimation& gpu, const OrbitCamera& camera, float aspect,
                 ColourMode colour) {
  glClearColor(0.12f, 0.12f, 0.14f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gpu.Draw({camera.ViewProjection(aspect), camera.Eye(), colour});
}

// Frames per second of `step(frame)` over whole passes of `frames`, at least `min_seconds`.
double MeasureFps(int32_t frames, double min_seconds, const std::function<void(int32_t)>& step,
                  const std::function<void()>& finish) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  int64_t done = 0;
  double elapsed = 0;
  do {
    for (int32_t f = 0; f < frames; ++f) step(f);
    finish();
    done += frames;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < min_seconds);
  return static_cast<double>(done) / elapsed;
}

}  // namespace

Status CaptureFrame(const DecodedParts& parts, int32_t frame, const std::filesystem::path& out,
                    const CaptureOptions& options) {
  if (frame < 0 || frame >= parts.frame_count)
    return InvalidArgumentError("--capture frame " + std::to_string(frame) + " is outside 0.." +
                                std::to_string(parts.frame_count - 1));
  FAMC_ASSIGN_OR_RETURN(auto session, GlfwSession::Start());
  FAMC_ASSIGN_OR_RETURN(WindowPtr window,
                        OpenGlWindow(options.width, options.height, false, false, "famc-play"));
  FAMC_ASSIGN_OR_RETURN(auto target, OffscreenTarget::Create(options.width, options.height));
  FAMC_ASSIGN_OR_RETURN(auto gpu, GpuAnimation::Create(parts));
  OrbitCamera camera;
  camera.Frame(parts.key_frame);
  target->Bind();
  gpu->SetFrame(frame);
  RenderFrame(*gpu, camera, static_cast<float>(options.width) / options.height, options.colour);
  RgbImage image{options.width, options.height, target->ReadRgb()};
  gpu.reset();
  target.reset();
  return WritePng(out, image);
}

StatusOr<BenchmarkResult> RunBenchmark(const DecodedParts& parts, int width, int height,
                                       double min_seconds) {
  FAMC_ASSIGN_OR_RETURN(auto session, GlfwSession::Start());
  FAMC_ASSIGN_OR_RETURN(WindowPtr window, OpenGlWindow(width, height, false, false, "famc-play"));
  FAMC_ASSIGN_OR_RETURN(auto target, OffscreenTarget::Create(width, height));
  FAMC_ASSIGN_OR_RETURN(auto gpu, GpuAnimation::Create(parts));
  OrbitCamera camera;
  camera.Frame(parts.key_frame);
  target->Bind();
  const float aspect = static_cast<float>(width) / height;
  BenchmarkResult result;
  result.frames = parts.frame_count;
  const auto gl_finish = [] { glFinish(); };
  RenderFrame(*gpu, camera, aspect, ColourMode::kCluster);  // warm-up: shader compilation
  glFinish();
  result.gpu_render_fps = MeasureFps(
      parts.frame_count, min_seconds,
      [&](int32_t f) {
        gpu->SetFrame(f);
        RenderFrame(*gpu, camera, aspect, ColourMode::kCluster);
      },
      gl_finish);
  // Transform feedback without reading back every frame: the reconstruction alone.
  result.gpu_feedback_fps = MeasureFps(
      parts.frame_count, min_seconds,
      [&](int32_t f) {
        gpu->SetFrame(f);
        gpu->RunFeedback();
      },
      gl_finish);
  std::vector<float> positions(static_cast<size_t>(parts.vertex_count) * 3);
  std::vector<double> scratch;
  Status cpu_status = Status::Ok();
  result.cpu_fps = MeasureFps(
      parts.frame_count, min_seconds,
      [&](int32_t f) {
        if (Status s = ReconstructFrameOnCpu(parts, f, positions, scratch); !s.ok()) cpu_status = s;
      },
      [] {});
  FAMC_RETURN_IF_ERROR(cpu_status);
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    return InternalError("OpenGL error " + std::to_string(error) + " during the benchmark");
  gpu.reset();
  target.reset();
  return result;
}

}  // namespace famc::player
