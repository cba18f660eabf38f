// Cluster transforms (docs/DESIGN.md 4.3): least-squares affine maps from the decoded key frame to
// every frame, their four control points, and the coding of control-point trajectories.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "entropy/cabac.h"
#include "famc/animation.h"
#include "famc/options.h"
#include "famc/status.h"

namespace famc {

// y = L x + t, L row-major 3x3.
struct Affine {
  std::array<double, 9> l{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 3> t{0, 0, 0};
  void Apply(const double x[3], double y[3]) const {
    for (int r = 0; r < 3; ++r)
      y[r] = l[r * 3] * x[0] + l[r * 3 + 1] * x[1] + l[r * 3 + 2] * x[2] + t[r];
  }
};

// P1..P4, xyz each.
using ControlPoints = std::array<double, 12>;

// Per-cluster data derived from the decoded key frame and the partition only, so the decoder
// computes exactly what the encoder used.
struct ClusterGeometry {
  int32_t cluster_count = 0;
  std::vector<int32_t> member_offset;  // CSR: members of cluster c
  std::vector<int32_t> members;
  std::vector<std::array<double, 3>> centroid;         // of the key-frame positions
  std::vector<double> radius;                          // RMS distance to the centroid (> 0)
  std::vector<std::array<double, 9>> inverse_scatter;  // (Σ x'x'ᵀ + μI)^-1, x' centred
  std::vector<double> regulariser;                     // μ: pulls L towards I where S is singular
  std::vector<std::array<double, 3>> basis_origin;     // M1
  std::vector<double> basis_scale;                     // |M(1+k) - M1|
};

ClusterGeometry BuildClusterGeometry(std::span<const float> key_frame,
                                     std::span<const int32_t> partition, int32_t cluster_count,
                                     ControlPointBasis basis);

// Least-squares transform of every cluster for frames [first, last): result[(f-first)*K + c].
std::vector<Affine> FitClusterTransforms(const Animation& animation,
                                         std::span<const float> key_frame,
                                         const ClusterGeometry& geometry, int32_t first,
                                         int32_t last, int threads);

ControlPoints ControlPointsOf(const Affine& a, const ClusterGeometry& g, int32_t cluster);
Affine AffineFromControlPoints(const ControlPoints& p, const ClusterGeometry& g, int32_t cluster);

struct TransformCodingParams {
  double step = 1e-3;  // control-point quantisation step (units of the positions)
  bool cross_product = false;
  CrossProductScale cross_scale = CrossProductScale::kRadius;
  // Format 2, trajectory coding (transforms/trajectory_coder.h) only: frames per block and the
  // dead-zone rounding offset.
  int32_t block_frames = 32;
  double rounding = 0.5;
  bool neighbour_contexts = true;
};

// Improvement 3.5: M4 ≈ M1 + (M2 - M1) x (M3 - M1) / s for the 12 coordinates `p` (M1..M4; M4 is
// not read), s the basis scale or, for kGeometricMean, sqrt(|M2 - M1| |M3 - M1|).
void CrossProductPrediction(const double* p, double basis_scale, CrossProductScale mode,
                            double out[3]);

// Codes the control points of frames [first, last) of one segment (prediction restarts from the
// key frame at `first`). `fitted` is indexed like FitClusterTransforms' result. Returns the
// decoded transforms (what the decoder will rebuild), same indexing.
std::vector<Affine> EncodeTransformSegment(BinEncoder& encoder, std::span<const Affine> fitted,
                                           const ClusterGeometry& geometry, int32_t frames,
                                           const TransformCodingParams& params);
// Mirror of EncodeTransformSegment. Check decoder.failed() afterwards: decoding stops after the
// first frame at which it failed (the result is then shorter than frames x K). Call
// CheckTransformSegmentSize first: this allocates frames x K transforms.
std::vector<Affine> DecodeTransformSegment(BinDecoder& decoder, const ClusterGeometry& geometry,
                                           int32_t frames, const TransformCodingParams& params);

// kResourceExhausted when `frames` x `cluster_count` transforms are more than
// `max_transforms_per_byte` (Limits) per byte of the segment's TRNS chunk.
Status CheckTransformSegmentSize(int32_t segment, int32_t frames, int32_t cluster_count,
                                 uint64_t chunk_bytes, int64_t max_transforms_per_byte);

}  // namespace famc
