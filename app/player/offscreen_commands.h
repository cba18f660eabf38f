// The player's non-interactive modes: render one frame to a PNG, and the GPU/CPU benchmark.
// Both open a hidden GLFW window (GLFW_VISIBLE false) and render into an offscreen framebuffer.
#pragma once

#include <cstdint>
#include <filesystem>

#include "famc/status.h"
#include "gpu_animation.h"
#include "stream_loading.h"

namespace famc::player {

struct CaptureOptions {
  int width = 320;
  int height = 240;
  ColourMode colour = ColourMode::kCluster;
};

// Renders frame `frame` with the default camera (OrbitCamera framing the key frame) into `out`.
// kInvalidArgument when the frame is out of range.
Status CaptureFrame(const DecodedParts& parts, int32_t frame, const std::filesystem::path& out,
                    const CaptureOptions& options);

struct BenchmarkResult {
  int32_t frames = 0;           // frames reconstructed per pass
  double gpu_render_fps = 0;    // SetFrame + draw into the offscreen target, glFinish at the end
  double gpu_feedback_fps = 0;  // SetFrame + transform feedback (reconstruction only, no raster)
  double cpu_fps = 0;           // ReconstructFrameOnCpu (PredictFrames + residual), one thread
};

// Plays every frame as fast as possible (repeating whole passes for at least `min_seconds` per
// measurement) on the GPU, then on the CPU.
StatusOr<BenchmarkResult> RunBenchmark(const DecodedParts& parts, int width, int height,
                                       double min_seconds);

}  // namespace famc::player
