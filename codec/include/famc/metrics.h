// famc/metrics.h: distortion measures between an original and a decoded animation.
//
// Measures (docs/DESIGN.md section 5):
//   - KG (Karni-Gotsman) = 100 * ||A - Â||_F / ||A - E(A)||_F, A the 3V x F matrix of original
//     positions, E(A) each frame's centroid repeated per axis. Dimensionless, in percent.
//   - STED (Váša & Skala 2011) = sqrt(STED_s² + c² STED_t²), with the spatial part STED_s (mean
//     over vertices and frames of the local weighted standard deviation of relative edge-length
//     differences, neighbourhood = the vertex and its 1-ring, then every edge touching those) and
//     the temporal part STED_t (mean over vertices and frames f >= 1 of the relative difference of
//     temporal edge lengths). Both dimensionless.
//   - max and RMS vertex displacement |p - p̂|, divided by the bounding-box diagonal of the
//     original over all frames. Dimensionless.
// All sums are accumulated in double. Inputs are not modified; the results are owned by the
// caller. Every function is thread-safe (no shared state) and runs on the calling thread only.
//
// Errors (InvalidArgument, the message names the field): an animation that fails Validate(); a
// different vertex count, frame count or triangle list between the two animations; an original
// with no frames or vertices, with all vertices of frame 0 at one point (d_max = 0), with a zero
// bounding box, or with every frame collapsed to its centroid (KG undefined); options out of range.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "famc/animation.h"
#include "famc/status.h"

namespace famc {

// Parameters of the measures. The defaults are those of the STED authors' tool.
struct MeasureOptions {
  // Temporal edge time step: t(f,v) = sqrt(|p_f(v) - p_{f-1}(v)|² / d_max² + dt²). Must be > 0.
  double sted_dt = 0.0003;
  // Weight of the temporal part: STED = sqrt(STED_s² + c² STED_t²). Must be >= 0.
  double sted_c = 9.144e-5;
  // Speed window: speed(f,v) = mean of the original t(g,v) over f - w < g <= f + w, clipped to
  // [1, F - 1]. Must be >= 1.
  int32_t sted_speed_window = 5;
  // Worker threads of AnalyzeError (0 = hardware concurrency); the results never depend on it.
  int threads = 0;
};

struct ErrorMeasures {
  double kg = 0;             // percent
  double sted = 0;           // combined STED
  double sted_s = 0;         // spatial part
  double sted_t = 0;         // temporal part (0 for a one-frame animation)
  double rms = 0;            // RMS of |p - p̂| over all frames and vertices / bbox diagonal
  double max = 0;            // max of |p - p̂| over all frames and vertices / bbox diagonal
  double d_max = 0;          // largest vertex distance in the original's frame 0, input units
  double bbox_diagonal = 0;  // of the original over all frames, input units
};

// Per-frame values (one entry per frame).
struct FrameError {
  // 100 * ||A_f - Â_f|| / ||A_f - E(A_f)|| for frame f alone; 0 when both are 0, +infinity when
  // only the denominator is 0.
  double kg = 0;
  double rms = 0;     // RMS of |p - p̂| over the frame's vertices / bbox diagonal (all frames)
  double max = 0;     // max of |p - p̂| in the frame / bbox diagonal (all frames)
  double sted_s = 0;  // mean over vertices of the local sigma_v in this frame
};

// Per-vertex maps for the heatmap: frame-major, value of (f, v) at [f * vertex_count + v].
struct VertexErrorMaps {
  int32_t frame_count = 0;
  int32_t vertex_count = 0;
  std::vector<float> displacement;  // |p - p̂| / bbox diagonal of the original
  std::vector<float> local_sted;    // sigma_v, the local spatial STED term
  std::vector<float> temporal_ted;  // |t_d - t_o| / speed; 0 at frame 0

  float At(const std::vector<float>& map, int32_t f, int32_t v) const {
    return map[static_cast<size_t>(f) * vertex_count + v];
  }
};

// Everything at once; the topology and edge lengths are computed once for all parts.
struct ErrorAnalysis {
  ErrorMeasures measures;
  std::vector<FrameError> frames;  // empty unless requested
  VertexErrorMaps maps;            // empty unless requested
};

// OK when the two animations are valid and share vertex count, frame count and triangles (the
// same list, or the same triangles and orientations in another order: famc/vertex_order.h's
// SameTriangleSet). The measures use the original's list.
Status CheckComparable(const Animation& original, const Animation& decoded);

// KG alone, in percent (much cheaper than MeasureError: no STED). Same errors as MeasureError.
StatusOr<double> KarniGotsmanError(const Animation& original, const Animation& decoded);

StatusOr<ErrorMeasures> MeasureError(const Animation& original, const Animation& decoded,
                                     const MeasureOptions& options = {});
StatusOr<std::vector<FrameError>> ComputeFrameErrors(const Animation& original,
                                                     const Animation& decoded,
                                                     const MeasureOptions& options = {});
StatusOr<VertexErrorMaps> ComputeVertexErrorMaps(const Animation& original,
                                                 const Animation& decoded,
                                                 const MeasureOptions& options = {});
// The summary plus, on request, the per-frame values and the per-vertex maps (F x V floats x 3).
StatusOr<ErrorAnalysis> AnalyzeError(const Animation& original, const Animation& decoded,
                                     const MeasureOptions& options, bool with_frames,
                                     bool with_maps);

// Largest Euclidean distance between two of the points (xyz triples, input units); 0 for fewer
// than two points. Exact: candidates are pruned with the bound |p - q| <= |p - c| + |q - c|
// around the bounding-box centre c, then the remaining pairs are checked in order of decreasing
// |p - c| with early exit. Typically near-linear; worst case (all points on one sphere about c)
// O(n²). Precondition: xyz.size() is a multiple of 3.
double PointSetDiameter(std::span<const float> xyz);

// Rate in bits per frame and vertex: 8 * bytes / (vertices * frames); 0 when either count <= 0.
double BitsPerFrameVertex(uint64_t bytes, int32_t vertices, int32_t frames);

}  // namespace famc
