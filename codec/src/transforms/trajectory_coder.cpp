#include "transforms/trajectory_coder.h"

#include <deque>

#include "bitstream/byte_io.h"
#include "residuals/ld_predictors.h"

namespace famc {

namespace {

// Breadth-first order of the cluster graph (every component, lowest id first).
std::vector<int32_t> ClusterOrder(int32_t k_count,
                                  const std::vector<std::vector<int32_t>>& adjacency) {
  std::vector<int32_t> order;
  std::vector<uint8_t> seen(k_count, 0);
  std::deque<int32_t> queue;
  for (int32_t seed = 0; seed < k_count; ++seed) {
    if (seen[seed]) continue;
    seen[seed] = 1;
    queue.push_back(seed);
    while (!queue.empty()) {
      const int32_t c = queue.front();
      queue.pop_front();
      order.push_back(c);
      if (c >= static_cast<int32_t>(adjacency.size())) continue;
      for (int32_t u : adjacency[c])
        if (u >= 0 && u < k_count && !seen[u]) {
          seen[u] = 1;
          queue.push_back(u);
        }
    }
  }
  return order;
}

// Contexts of `points` control points per cluster ("vertex" c * points + i): point i of the
// earlier adjacent clusters, and for i > 0 also point 0 of the same cluster.
ResidualTools PointTools(int32_t k_count, const std::vector<std::vector<int32_t>>& adjacency,
                         int points) {
  const std::vector<int32_t> order = ClusterOrder(k_count, adjacency);
  std::vector<int32_t> rank(k_count, 0);
  for (int32_t i = 0; i < k_count; ++i) rank[order[i]] = i;
  ResidualTools tools;
  LayerDecomposition& l = tools.layers;
  const int32_t n = k_count * points;
  l.layer_count = 1;
  l.layer_of_vertex.assign(n, 0);
  std::vector<std::vector<int32_t>> context(n);
  for (int32_t c : order)
    for (int i = 0; i < points; ++i) {
      l.order.push_back(c * points + i);
      if (i > 0) context[c * points + i].push_back(c * points);
      if (c < static_cast<int32_t>(adjacency.size()))
        for (int32_t u : adjacency[c])
          if (u >= 0 && u < k_count && rank[u] < rank[c])
            context[c * points + i].push_back(u * points + i);
    }
  l.context_offset.assign(n + 1, 0);
  for (int32_t v = 0; v < n; ++v)
    l.context_offset[v + 1] = l.context_offset[v] + static_cast<int32_t>(context[v].size());
  for (const auto& c : context) l.context.insert(l.context.end(), c.begin(), c.end());
  tools.weights = UniformContextWeights(l);
  return tools;
}

ResidualSegmentParams SegmentParams(const TransformCodingParams& p) {
  ResidualSegmentParams s;
  s.step = p.step;
  s.rounding = p.rounding;
  s.block_frames = p.block_frames;
  s.mode = ResidualMode::kAuto;
  s.neighbour_contexts = p.neighbour_contexts;
  return s;
}

// The control points of the key frame (identity transforms), per cluster.
std::vector<ControlPoints> KeyPoints(const ClusterGeometry& g) {
  std::vector<ControlPoints> key(g.cluster_count);
  for (int32_t c = 0; c < g.cluster_count; ++c) key[c] = ControlPointsOf(Affine{}, g, c);
  return key;
}

// The first pass's "vertex" layout: frames x (K * points) x 3.
size_t PointIndex(int32_t f, int32_t c, int i, int points, int32_t k_count) {
  return ((static_cast<size_t>(f) * k_count + c) * points + i) * 3;
}

// Rebuilds the decoded transforms from the decoded displacements of the first pass (and, for
// 3.5, the decoded deviations of M4 from its cross-product prediction).
std::vector<Affine> Rebuild(const ClusterGeometry& g, int32_t frames, int points,
                            const TransformCodingParams& p, std::span<const double> first,
                            std::span<const double> fourth) {
  const int32_t k_count = g.cluster_count;
  const std::vector<ControlPoints> key = KeyPoints(g);
  std::vector<Affine> out(static_cast<size_t>(frames) * k_count);
  for (int32_t f = 0; f < frames; ++f)
    for (int32_t c = 0; c < k_count; ++c) {
      ControlPoints m = key[c];
      for (int i = 0; i < points; ++i)
        for (int r = 0; r < 3; ++r) m[3 * i + r] += first[PointIndex(f, c, i, points, k_count) + r];
      if (points == 3) {
        double x[3];
        CrossProductPrediction(m.data(), g.basis_scale[c], p.cross_scale, x);
        for (int r = 0; r < 3; ++r)
          m[9 + r] = x[r] + fourth[(static_cast<size_t>(f) * k_count + c) * 3 + r];
      }
      out[static_cast<size_t>(f) * k_count + c] = AffineFromControlPoints(m, g, c);
    }
  return out;
}

// Key-frame positions of the coded points repeated per frame (the LD predictors' positions).
std::vector<double> Positions(const ClusterGeometry& g, int32_t frames, int points, bool fourth) {
  const std::vector<ControlPoints> key = KeyPoints(g);
  const int32_t k_count = g.cluster_count;
  const int per_cluster = fourth ? 1 : points;
  std::vector<double> out(static_cast<size_t>(frames) * k_count * per_cluster * 3);
  for (int32_t f = 0; f < frames; ++f)
    for (int32_t c = 0; c < k_count; ++c)
      for (int i = 0; i < per_cluster; ++i)
        for (int r = 0; r < 3; ++r)
          out[((static_cast<size_t>(f) * k_count + c) * per_cluster + i) * 3 + r] =
              key[c][3 * (fourth ? 3 : i) + r];
  return out;
}

}  // namespace

TrajectoryTools BuildTrajectoryTools(int32_t cluster_count,
                                     const std::vector<std::vector<int32_t>>& adjacency,
                                     bool cross_product) {
  TrajectoryTools t;
  t.points = PointTools(cluster_count, adjacency, cross_product ? 3 : 4);
  if (cross_product) t.fourth = PointTools(cluster_count, adjacency, 1);
  return t;
}

std::vector<uint8_t> EncodeTrajectorySegment(std::span<const Affine> fitted,
                                             const ClusterGeometry& g, int32_t frames,
                                             const TransformCodingParams& p,
                                             const TrajectoryTools& tools,
                                             std::vector<Affine>& decoded,
                                             ResidualBlockCounts* counts) {
  const int32_t k_count = g.cluster_count;
  const int points = p.cross_product ? 3 : 4;
  const std::vector<ControlPoints> key = KeyPoints(g);
  std::vector<ControlPoints> target(static_cast<size_t>(frames) * k_count);
  for (int32_t f = 0; f < frames; ++f)
    for (int32_t c = 0; c < k_count; ++c)
      target[static_cast<size_t>(f) * k_count + c] =
          ControlPointsOf(fitted[static_cast<size_t>(f) * k_count + c], g, c);
  std::vector<double> first_target(static_cast<size_t>(frames) * k_count * points * 3);
  for (int32_t f = 0; f < frames; ++f)
    for (int32_t c = 0; c < k_count; ++c)
      for (int i = 0; i < points; ++i)
        for (int r = 0; r < 3; ++r)
          first_target[PointIndex(f, c, i, points, k_count) + r] =
              target[static_cast<size_t>(f) * k_count + c][3 * i + r] - key[c][3 * i + r];
  const ResidualSegmentParams sp = SegmentParams(p);
  std::vector<double> first(first_target.size()), fourth;
  ByteWriter out;
  const std::vector<uint8_t> first_bytes =
      EncodeResidualSegment(k_count * points, frames, first_target,
                            Positions(g, frames, points, false), sp, &tools.points, first, counts);
  out.PutVarint(first_bytes.size());
  out.PutBytes(first_bytes);
  if (points == 3) {
    // M4's deviation from the cross product of the decoded M1..M3.
    std::vector<double> fourth_target(static_cast<size_t>(frames) * k_count * 3);
    for (int32_t f = 0; f < frames; ++f)
      for (int32_t c = 0; c < k_count; ++c) {
        ControlPoints m = key[c];
        for (int i = 0; i < 3; ++i)
          for (int r = 0; r < 3; ++r) m[3 * i + r] += first[PointIndex(f, c, i, 3, k_count) + r];
        double x[3];
        CrossProductPrediction(m.data(), g.basis_scale[c], p.cross_scale, x);
        for (int r = 0; r < 3; ++r)
          fourth_target[(static_cast<size_t>(f) * k_count + c) * 3 + r] =
              target[static_cast<size_t>(f) * k_count + c][9 + r] - x[r];
      }
    fourth.resize(fourth_target.size());
    out.PutBytes(EncodeResidualSegment(k_count, frames, fourth_target,
                                       Positions(g, frames, 3, true), sp, &tools.fourth, fourth,
                                       counts));
  }
  decoded = Rebuild(g, frames, points, p, first, fourth);
  return out.Take();
}

StatusOr<std::vector<Affine>> DecodeTrajectorySegment(std::span<const uint8_t> payload,
                                                      const ClusterGeometry& g, int32_t frames,
                                                      const TransformCodingParams& p,
                                                      const TrajectoryTools& tools,
                                                      ResidualBlockCounts* counts) {
  const int32_t k_count = g.cluster_count;
  const int points = p.cross_product ? 3 : 4;
  const ResidualSegmentParams sp = SegmentParams(p);
  ByteReader r(payload, "chunk TRNS");
  FAMC_ASSIGN_OR_RETURN(const uint64_t first_size, r.GetVarint());
  FAMC_ASSIGN_OR_RETURN(const std::span<const uint8_t> first_bytes, r.GetBytes(first_size));
  std::vector<double> first(static_cast<size_t>(frames) * k_count * points * 3), fourth;
  FAMC_RETURN_IF_ERROR(DecodeResidualSegment(first_bytes, k_count * points, frames,
                                             Positions(g, frames, points, false), sp, &tools.points,
                                             first, counts)
                           .WithContext("control points"));
  if (points == 3) {
    fourth.resize(static_cast<size_t>(frames) * k_count * 3);
    FAMC_RETURN_IF_ERROR(DecodeResidualSegment(payload.subspan(r.offset()), k_count, frames,
                                               Positions(g, frames, 3, true), sp, &tools.fourth,
                                               fourth, counts)
                             .WithContext("fourth control points"));
  } else if (!r.at_end()) {
    return CorruptDataError("chunk TRNS: " + std::to_string(r.remaining()) +
                            " bytes after the control points");
  }
  return Rebuild(g, frames, points, p, first, fourth);
}

}  // namespace famc
