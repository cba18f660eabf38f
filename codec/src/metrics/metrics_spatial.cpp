#include <algorithm>
#include <cmath>

#include "metrics/metrics_internal.h"

namespace famc::metrics_internal {

namespace {
double Distance(const float* p, const float* q) {
  const double dx = static_cast<double>(p[0]) - q[0];
  const double dy = static_cast<double>(p[1]) - q[1];
  const double dz = static_cast<double>(p[2]) - q[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}
}  // namespace

SpatialSted::SpatialSted(int32_t vertex_count, std::span<const Triangle> triangles)
    : vertex_count_(vertex_count),
      mesh_(BuildMeshEdges(vertex_count, triangles)),
      neighbourhoods_(NeighbourhoodEdges(mesh_)),
      edge_(mesh_.edges.size()) {}

double SpatialSted::Frame(const float* original, const float* decoded, float* sigma_out) {
  const size_t edge_count = mesh_.edges.size();
  for (size_t e = 0; e < edge_count; ++e) {
    const auto [a, b] = mesh_.edges[e];
    const double l_o = Distance(original + a * 3, original + b * 3);
    const double l_d = Distance(decoded + a * 3, decoded + b * 3);
    edge_[e] = {l_o, l_o > 0 ? (l_o - l_d) / l_o : 0.0};
  }
  double sigma_sum = 0;
  for (int32_t v = 0; v < vertex_count_; ++v) {
    const std::span<const int32_t> edges = neighbourhoods_.Of(v);
    // One pass over the deviations from the first edge's delta c (shifted data): the weighted
    // variance is (sum w x^2 - (sum w x)^2 / W) / W with x = delta - c, so a constant delta
    // gives exactly zero.
    const double c = edges.empty() ? 0.0 : edge_[edges[0]].delta;
    double weight_sum = 0, weighted_x = 0, weighted_square = 0;
    for (int32_t e : edges) {
      const EdgeTerm& t = edge_[e];
      const double x = t.delta - c;
      weight_sum += t.weight;
      weighted_x += t.weight * x;
      weighted_square += t.weight * x * x;
    }
    double sigma = 0;
    if (weight_sum > 0)
      sigma = std::sqrt(
          std::max(0.0, (weighted_square - weighted_x * weighted_x / weight_sum) / weight_sum));
    sigma_sum += sigma;
    if (sigma_out) sigma_out[v] = static_cast<float>(sigma);
  }
  return sigma_sum;
}

}  // namespace famc::metrics_internal
