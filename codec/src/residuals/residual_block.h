// The shared view of one block of residual frames for the format-2 residual coders (internal
// header): what the encoder codes, what the decoder rebuilds, and the quantiser they share.
//
// Residuals are e_t(v) = p_t(v) - p̃_t(v) (original minus skinning prediction, DESIGN.md 4.5),
// frame-major: [(t * V + v) * 3 + axis] over the frames of one segment. A block is frames
// [first, first + frames) of the segment; a coder writes the decoded residuals ê of its block
// into `decoded` and may read ê of any earlier frame of the segment (its temporal reference),
// whichever coder produced it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "residuals/ld_layers.h"

namespace famc {

// Dead-zone quantiser: sign(x) floor(|x| / step + rounding); rounding 0.5 is plain rounding,
// smaller values widen the zero bin. Saturates far beyond any real level.
inline int64_t DeadZoneQuantise(double x, double step, double rounding) {
  const double a = std::min(std::abs(x) / step + rounding, 1e15);
  const int64_t q = static_cast<int64_t>(std::floor(a));
  return x < 0 ? -q : q;
}

// Per-vertex weights over a vertex's context (same layout as LayerDecomposition::context) for
// the spatial predictions; uniform means or key-frame least squares (see ld_predictors.h).
struct ContextWeights {
  std::vector<double> weight;  // parallel to LayerDecomposition::context
};

struct ResidualBlock {
  int32_t vertex_count = 0;
  int32_t first = 0;   // first frame of the block within the segment
  int32_t frames = 0;  // frames in the block (>= 1)
  double step = 1e-3;
  double rounding = 0.3;
  // Context models that use the decoded neighbours' levels and the layer (else band / previous
  // frame only): a switchable tool, so that its gain can be measured.
  bool neighbour_contexts = true;
  const LayerDecomposition* layers = nullptr;
  const ContextWeights* weights = nullptr;
  // The spans below start at segment frame `base`: the whole segment (base 0, the encoder), or
  // the frames [base, first + frames) a block reads (the block-wise decoder: the previous frame,
  // the block's temporal reference, and the block's own frames).
  int32_t base = 0;
  // Encoder only (empty in the decoder): the residuals to code.
  std::span<const double> target;
  // Skinning prediction (for the rotation-following predictors).
  std::span<const double> prediction;
  // Decoded residuals; frames before `first` are final.
  std::span<double> decoded;

  // Index of frame t (of the segment) in the spans.
  size_t Index(int32_t t, int32_t v, int axis) const {
    return (static_cast<size_t>(t - base) * vertex_count + v) * 3 + axis;
  }
};

}  // namespace famc
