// famc/stream_parts.h: a decoded .famc stream in the parts of its skinning model, for
// reconstruction elsewhere (the GPU player): p_f(v) = Σ_k w_k A_f^{c_k} x(v) + e_f(v).
//
// DecodeParts runs the normal decoder (same checks on untrusted input, same errors as
// famc::Decode) and keeps, besides the key frame and the weights, every frame's cluster
// transforms A_f^c and residuals e_f(v) = decoded position - skinning prediction, so that adding
// the residual to the prediction gives the decoder's frames (up to float rounding). Results own
// their data; functions are thread-safe (no shared state).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "famc/animation.h"
#include "famc/decoder.h"
#include "famc/status.h"

namespace famc {

// Floats per cluster transform: a row-major 3x4 matrix [L | t] (y = L x + t), rows 0..2.
inline constexpr int kTransformFloats = 12;

struct DecodedParts {
  StreamInfo info;
  int32_t vertex_count = 0;
  int32_t frame_count = 0;
  int32_t cluster_count = 0;
  double frame_rate = 0;  // frames per second; 0 when unknown
  std::vector<Triangle> triangles;
  std::vector<float> key_frame;    // x(v): vertex_count * 3, the decoded key frame
  std::vector<int32_t> partition;  // cluster id per vertex
  VertexWeights weights;           // CSR, see famc/decoder.h
  // frame_count * cluster_count * kTransformFloats; frame 0 holds identities.
  std::vector<float> transforms;
  // frame_count * vertex_count * 3, in position units.
  std::vector<float> residuals;

  // Precondition: 0 <= f < frame_count.
  std::span<const float> frame_transforms(int32_t f) const {
    const size_t n = static_cast<size_t>(cluster_count) * kTransformFloats;
    return {transforms.data() + static_cast<size_t>(f) * n, n};
  }
  std::span<const float> frame_residuals(int32_t f) const {
    const size_t n = static_cast<size_t>(vertex_count) * 3;
    return {residuals.data() + static_cast<size_t>(f) * n, n};
  }
};

// Decodes `bytes` (a whole .famc stream). Errors: those of famc::Decode (kCorruptData naming the
// chunk, kUnsupported, kResourceExhausted when a count exceeds options.limits, kCancelled).
StatusOr<DecodedParts> DecodeParts(std::span<const uint8_t> bytes,
                                   const DecoderOptions& options = {});

// CPU reference of the GPU reconstruction of one frame: skinning prediction from the stored
// float transforms (the decoder's PredictFrames, single-threaded) plus the stored residual, into
// `out` (vertex_count * 3 floats). kInvalidArgument when `frame` is out of range or `out` has
// the wrong size. `scratch` is resized as needed (reuse it across calls to avoid allocations).
Status ReconstructFrameOnCpu(const DecodedParts& parts, int32_t frame, std::span<float> out,
                             std::vector<double>& scratch);

}  // namespace famc
