// metrics_internal.h (internal): the per-frame building blocks of famc/metrics.h, shared by the
// metrics_*.cpp files. Preconditions (checked by AnalyzeError): both animations comparable and
// valid, d_max > 0, options in range.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/mesh_edges.h"
#include "famc/animation.h"
#include "famc/metrics.h"

namespace famc::metrics_internal {

// Sums over one frame for KG and the displacement errors.
struct FrameDisplacementSums {
  double squared_error = 0;         // sum over vertices and axes of (p - p̂)²
  double centred_squared = 0;       // sum over vertices and axes of (p - centroid)²
  double max_squared_distance = 0;  // max over vertices of |p - p̂|²
};

// `original` and `decoded` point at one frame (V xyz triples). When `displacement_out` is not
// null it receives |p - p̂| * inv_diagonal per vertex.
FrameDisplacementSums SumFrameDisplacement(const float* original, const float* decoded,
                                           int32_t vertex_count, double inv_diagonal,
                                           float* displacement_out);

// Spatial STED: the topology is built once; Frame() then costs one pass over the edges and two
// over the neighbourhood lists. Not thread-safe (holds scratch arrays); use one per thread.
class SpatialSted {
 public:
  SpatialSted(int32_t vertex_count, std::span<const Triangle> triangles);
  // Returns the sum over vertices of sigma_v for one frame; writes sigma_v to `sigma_out`
  // (V floats) when it is not null.
  double Frame(const float* original, const float* decoded, float* sigma_out);

 private:
  int32_t vertex_count_;
  MeshEdges mesh_;
  VertexEdgeSets neighbourhoods_;
  struct EdgeTerm {
    double weight;  // l_o
    double delta;   // (l_o - l_d) / l_o
  };
  std::vector<EdgeTerm> edge_;  // per edge, side by side for the neighbourhood sums
};

// Temporal STED. Frame(f) must be called for f = 1, 2, ..., F - 1 in order (it keeps a sliding
// window sum of the original temporal edge lengths). Not thread-safe.
class TemporalSted {
 public:
  TemporalSted(const Animation& original, const Animation& decoded, double d_max,
               const MeasureOptions& options);
  // Returns the sum over vertices of ted(f, v); writes ted to `ted_out` (V floats) if not null.
  double Frame(int32_t f, float* ted_out);

 private:
  double OriginalEdge(int32_t f, int32_t v) const;
  void AddToWindow(int32_t g, double sign);

  const Animation& original_;
  const Animation& decoded_;
  double inv_d_max_squared_;
  double dt_squared_;
  int32_t window_;
  int32_t window_first_ = 1;  // window currently holds frames [window_first_, window_last_]
  int32_t window_last_ = 0;
  std::vector<double> window_sum_;  // per vertex
};

}  // namespace famc::metrics_internal
