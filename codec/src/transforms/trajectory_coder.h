// Control-point trajectories coded by the format-2 residual block coders (DESIGN.md 4.3, the
// option `transform_ld`): the FAMC reference transforms control-point trajectories along time
// (DCT) and may predict them by Layered Decomposition. Here every control point M_i of every
// cluster is a "vertex" whose signal is its displacement from the key frame, M_i^f - M_i^0; its
// context is the same point of the clusters adjacent to its own that come earlier in a breadth-
// first order of the cluster graph, plus M_1 of its own cluster for M_2..M_4. Each block of frames
// is then coded by the residual mode of least rate-distortion cost (residual_segment.h, auto):
// DCT or lifting along time, with or without the spatial prediction, or frame-to-frame DPCM.
//
// With improvement 3.5 (cross_product), M_4 is coded in a second pass as its deviation from the
// cross-product prediction of the decoded M_1..M_3 of the same frame.
//
// Payload: varint byte count of the M_1..M_3 (or M_1..M_4) segment, its bytes, then (3.5 only)
// the M_4 segment's bytes to the end.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "famc/status.h"
#include "residuals/residual_segment.h"
#include "transforms/cluster_transforms.h"

namespace famc {

// Contexts of the control points: for the first three points (or all four without 3.5) and for
// the fourth point alone.
struct TrajectoryTools {
  ResidualTools points;  // "vertex" c * n + i for the first n points (n = 3 or 4)
  ResidualTools fourth;  // "vertex" c: M_4 of cluster c (3.5 only)
};

TrajectoryTools BuildTrajectoryTools(int32_t cluster_count,
                                     const std::vector<std::vector<int32_t>>& adjacency,
                                     bool cross_product);

// Codes the control points of one segment (frames of `fitted`, indexed like
// FitClusterTransforms' result) and returns the payload; `decoded` receives the transforms the
// decoder rebuilds; `counts` (may be null) is incremented by the blocks coded per mode.
std::vector<uint8_t> EncodeTrajectorySegment(std::span<const Affine> fitted,
                                             const ClusterGeometry& geometry, int32_t frames,
                                             const TransformCodingParams& params,
                                             const TrajectoryTools& tools,
                                             std::vector<Affine>& decoded,
                                             ResidualBlockCounts* counts = nullptr);

StatusOr<std::vector<Affine>> DecodeTrajectorySegment(std::span<const uint8_t> payload,
                                                      const ClusterGeometry& geometry,
                                                      int32_t frames,
                                                      const TransformCodingParams& params,
                                                      const TrajectoryTools& tools,
                                                      ResidualBlockCounts* counts = nullptr);

}  // namespace famc
