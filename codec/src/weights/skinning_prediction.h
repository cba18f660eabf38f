// Skinning prediction p̃_f(v) = Σ_k w_k Â_f^{c_k} x̂(v) (docs/DESIGN.md 4.5), shared by the encoder
// and the decoder so that both compute bit-identical predictions.
//
// The arithmetic is fixed (it is part of the format: v1 streams decode to these exact values):
// in double, y = ((l_r0 x_0 + l_r1 x_1) + l_r2 x_2) + t_r per cluster transform, accumulated as
// acc = 0; acc = acc + w_k y in the order of the vertex's weight list (own cluster first). No
// fused multiply-add (the codec is built with -ffp-contract=off).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "famc/decoder.h"
#include "transforms/cluster_transforms.h"

namespace famc {

// The weights re-laid out for fast prediction: vertices grouped by their weight list (all the
// vertices of a cluster that keep neighbour weights share one list), each group's key-frame
// coordinates and weights stored per component, so one cluster transform is applied to a whole
// group at once (vectorised over vertices) in exactly the per-vertex order above. Immutable after
// construction; Predict is thread-safe.
class SkinningPredictor {
 public:
  SkinningPredictor() = default;
  // key_frame: V * 3 floats; weights: CSR over V vertices with cluster ids in [0, cluster_count).
  SkinningPredictor(std::span<const float> key_frame, const VertexWeights& weights,
                    int32_t cluster_count);

  int32_t vertex_count() const { return vertex_count_; }
  int32_t cluster_count() const { return cluster_count_; }

  // transforms[(f * K) + c] for f in [0, frames); out: frames * V * 3 doubles, frame-major.
  // Frames are spread over `threads` (0 = hardware concurrency; the result never depends on it).
  void Predict(std::span<const Affine> transforms, int32_t frames, std::span<double> out,
               int threads) const;

 private:
  struct Group {
    std::vector<int32_t> clusters;  // the shared weight list
    std::vector<int32_t> vertices;
    std::vector<double> x;  // 3 * n: all x_0, then all x_1, then all x_2
    std::vector<double> w;  // clusters.size() * n: the weights of list entry i at [i * n, ...)
  };
  void PredictFrame(const Affine* transforms, double* out, std::vector<double>& scratch) const;

  int32_t vertex_count_ = 0;
  int32_t cluster_count_ = 0;
  std::vector<Group> groups_;
};

// One-shot convenience (builds a SkinningPredictor): transforms[(f * K) + c] for f in
// [0, frames); out: frames * V * 3 doubles.
void PredictFrames(std::span<const float> key_frame, const VertexWeights& weights,
                   std::span<const Affine> transforms, int32_t cluster_count, int32_t frames,
                   std::span<double> out, int threads);

}  // namespace famc
