// Skinning weights (docs/DESIGN.md 4.4, paper 3.3 and 3.4): per-vertex least-squares weights over
// the transforms of the vertex's own cluster and its neighbour clusters, their rate-distortion
// keep/drop decision, quantisation and coding.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "entropy/cabac.h"
#include "famc/animation.h"
#include "famc/decoder.h"
#include "famc/status.h"
#include "transforms/cluster_transforms.h"

namespace famc {

struct WeightCodingParams {
  double step = 1.0 / 256;    // quantisation step of a weight
  bool renormalise = false;   // 3.3: sum-to-one constrained fit, decoder renormalises
  bool one_minus_w0 = false;  // 3.4: code 1 - w0 instead of w0
  double lambda = 0;          // squared position error per bit: keep weights when gain > λ·bits
};

// Fits, decides and codes the weights of every vertex. `transforms` holds the DECODED transforms
// of frames 1..F-1: transforms[(f-1)*K + c]. Returns what the decoder will decode.
VertexWeights EncodeWeights(BinEncoder& encoder, const Animation& animation,
                            std::span<const float> key_frame, std::span<const int32_t> partition,
                            const std::vector<std::vector<int32_t>>& adjacency,
                            std::span<const Affine> transforms, const WeightCodingParams& params,
                            int threads);

// Decodes what EncodeWeights coded. At most `max_coded_weights` neighbour-weight values (a kept
// vertex codes one per candidate cluster) are accepted, checked before each vertex's weights are
// allocated: kResourceExhausted beyond. kCorruptData as soon as the decoder fails (overrun or
// impossible value); the loop stops there.
StatusOr<VertexWeights> DecodeWeights(BinDecoder& decoder, std::span<const int32_t> partition,
                                      const std::vector<std::vector<int32_t>>& adjacency,
                                      const WeightCodingParams& params, int64_t max_coded_weights);

// Every vertex's own cluster with weight 1 (no neighbour weights).
VertexWeights OwnClusterWeights(std::span<const int32_t> partition);

}  // namespace famc
