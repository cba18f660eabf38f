#include "weights/skinning_weights.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/thread_pool.h"
#include "entropy/binarization.h"

namespace famc {

namespace {

// Normal equations of one vertex over frames 1..F-1: G = Σ_f Yᵀ Y, h = Σ_f Yᵀ p, pp = Σ_f |p|²,
// Y = [Â^{c_0} x, ..., Â^{c_K} x] (3 x (K+1)). E(w) = wᵀGw - 2wᵀh + pp in double keeps ~1e-14
// relative precision, far below the λ·bits scale of the keep/drop decision.
struct VertexSystem {
  Eigen::MatrixXd g;
  Eigen::VectorXd h;
  double pp = 0;
};

VertexSystem BuildSystem(const Animation& anim, const float* x, int32_t v,
                         std::span<const int32_t> clusters, std::span<const Affine> transforms,
                         int32_t k_count) {
  const int32_t n = static_cast<int32_t>(clusters.size());
  VertexSystem s;
  s.g = Eigen::MatrixXd::Zero(n, n);
  s.h = Eigen::VectorXd::Zero(n);
  const double xd[3] = {x[0], x[1], x[2]};
  Eigen::Matrix<double, 3, Eigen::Dynamic> y(3, n);
  for (int32_t f = 1; f < anim.frame_count; ++f) {
    const Affine* frame_transforms = transforms.data() + static_cast<size_t>(f - 1) * k_count;
    for (int32_t k = 0; k < n; ++k) {
      double out[3];
      frame_transforms[clusters[k]].Apply(xd, out);
      y(0, k) = out[0];
      y(1, k) = out[1];
      y(2, k) = out[2];
    }
    const float* p = anim.position(f, v);
    Eigen::Vector3d pv(p[0], p[1], p[2]);
    s.g.noalias() += y.transpose() * y;
    s.h.noalias() += y.transpose() * pv;
    s.pp += pv.squaredNorm();
  }
  return s;
}

double SquaredError(const VertexSystem& s, const Eigen::VectorXd& w) {
  return std::max(0.0, w.dot(s.g * w) - 2 * w.dot(s.h) + s.pp);
}

Eigen::VectorXd SolveWeights(const VertexSystem& s, bool renormalise) {
  const int n = static_cast<int>(s.h.size());
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  w[0] = 1;
  if (n == 1) {
    if (!renormalise && s.g(0, 0) > 0) w[0] = s.h[0] / s.g(0, 0);
    return w;
  }
  const double ridge = 1e-9 * s.g.trace() / n + 1e-300;
  if (!renormalise) {
    Eigen::MatrixXd a = s.g;
    a.diagonal().array() += ridge;
    return a.ldlt().solve(s.h);
  }
  // 3.3: w_0 = 1 - Σ_{k>=1} w_k substituted: with w = e_0 + T u, T = [-1ᵀ; I], minimise
  // |Y(e_0 + T u) - p|²  =>  (Tᵀ G T) u = Tᵀ (h - G e_0).
  const int m = n - 1;
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(n, m);
  t.row(0).setConstant(-1);
  t.bottomRows(m).setIdentity();
  Eigen::MatrixXd a = t.transpose() * s.g * t;
  a.diagonal().array() += ridge;
  const Eigen::VectorXd b = t.transpose() * (s.h - s.g.col(0));
  const Eigen::VectorXd u = a.ldlt().solve(b);
  w.tail(m) = u;
  w[0] = 1 - u.sum();
  return w;
}

// Dequantised weights as the decoder computes them (3.3 renormalisation, 3.4 1 - w0).
void Dequantise(std::span<const int64_t> q, const WeightCodingParams& p, std::span<double> w) {
  w[0] = p.one_minus_w0 ? 1.0 - q[0] * p.step : q[0] * p.step;
  for (size_t k = 1; k < q.size(); ++k) w[k] = q[k] * p.step;
  if (p.renormalise) {
    double sum = 0;
    for (double x : w) sum += x;
    if (std::abs(sum) > 1e-9) {
      for (double& x : w) x /= sum;
    } else {
      std::fill(w.begin(), w.end(), 0.0);
      w[0] = 1;
    }
  }
}

struct WeightContexts {
  BinModel has_weights[2];
  SignedCoder own{14, 0};
  SignedCoder neighbour{14, 0};
};

std::vector<int32_t> CandidateClusters(int32_t own, const std::vector<int32_t>& neighbours) {
  std::vector<int32_t> c;
  c.reserve(neighbours.size() + 1);
  c.push_back(own);
  c.insert(c.end(), neighbours.begin(), neighbours.end());
  return c;
}

void Append(VertexWeights& out, std::span<const int32_t> clusters, std::span<const double> w) {
  for (size_t k = 0; k < clusters.size(); ++k) {
    out.cluster.push_back(clusters[k]);
    out.weight.push_back(static_cast<float>(w[k]));
  }
  out.offset.push_back(static_cast<int32_t>(out.cluster.size()));
}

}  // namespace

VertexWeights OwnClusterWeights(std::span<const int32_t> partition) {
  VertexWeights w;
  w.offset.reserve(partition.size() + 1);
  w.offset.push_back(0);
  for (int32_t c : partition) {
    w.cluster.push_back(c);
    w.weight.push_back(1.0f);
    w.offset.push_back(static_cast<int32_t>(w.cluster.size()));
  }
  return w;
}

VertexWeights EncodeWeights(BinEncoder& encoder, const Animation& anim, std::span<const float> key,
                            std::span<const int32_t> partition,
                            const std::vector<std::vector<int32_t>>& adjacency,
                            std::span<const Affine> transforms, const WeightCodingParams& params,
                            int threads) {
  const int32_t n_vertices = anim.vertex_count;
  const int32_t k_count = static_cast<int32_t>(adjacency.size());
  // Least-squares fits are independent per vertex: parallel. Decisions and coding are sequential
  // (adaptive contexts), in vertex order.
  std::vector<VertexSystem> systems(n_vertices);
  std::vector<Eigen::VectorXd> solutions(n_vertices);
  ParallelFor(n_vertices, threads, [&](int64_t begin, int64_t end) {
    for (int64_t v = begin; v < end; ++v) {
      const int32_t c = partition[v];
      if (adjacency[c].empty() || anim.frame_count < 2) continue;
      const auto clusters = CandidateClusters(c, adjacency[c]);
      systems[v] = BuildSystem(anim, key.data() + v * 3, static_cast<int32_t>(v), clusters,
                               transforms, k_count);
      solutions[v] = SolveWeights(systems[v], params.renormalise);
    }
  });

  VertexWeights out;
  out.offset.reserve(n_vertices + 1);
  out.offset.push_back(0);
  WeightContexts ctx;
  int previous_flag = 0;
  std::vector<int64_t> q;
  std::vector<double> w;
  for (int32_t v = 0; v < n_vertices; ++v) {
    const int32_t c = partition[v];
    if (adjacency[c].empty() || anim.frame_count < 2) {
      // No neighbours: nothing is coded. One frame only: nothing to fit, the flag says "none".
      if (!adjacency[c].empty()) {
        encoder.Encode(0, ctx.has_weights[previous_flag]);
        previous_flag = 0;
      }
      const int32_t own[1] = {c};
      const double one[1] = {1.0};
      Append(out, own, one);
      continue;
    }
    const auto clusters = CandidateClusters(c, adjacency[c]);
    const Eigen::VectorXd& sol = solutions[v];
    const size_t n = clusters.size();
    q.assign(n, 0);
    q[0] = std::llround(
        std::clamp((params.one_minus_w0 ? 1.0 - sol[0] : sol[0]) / params.step, -1e12, 1e12));
    for (size_t k = 1; k < n; ++k)
      q[k] = std::llround(std::clamp(sol[k] / params.step, -1e12, 1e12));
    w.assign(n, 0);
    Dequantise(q, params, w);
    Eigen::VectorXd wq = Eigen::Map<Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(n));
    Eigen::VectorXd own = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    own[0] = 1;
    const double gain = SquaredError(systems[v], own) - SquaredError(systems[v], wq);
    double bits =
        BinCost(1, ctx.has_weights[previous_flag]) - BinCost(0, ctx.has_weights[previous_flag]);
    bits += ctx.own.Cost(q[0]);
    for (size_t k = 1; k < n; ++k) bits += ctx.neighbour.Cost(q[k]);
    const int keep = gain > params.lambda * bits ? 1 : 0;
    encoder.Encode(keep, ctx.has_weights[previous_flag]);
    previous_flag = keep;
    if (!keep) {
      const int32_t own_cluster[1] = {c};
      const double one[1] = {1.0};
      Append(out, own_cluster, one);
      continue;
    }
    ctx.own.Encode(encoder, q[0]);
    for (size_t k = 1; k < n; ++k) ctx.neighbour.Encode(encoder, q[k]);
    Append(out, clusters, w);
  }
  return out;
}

StatusOr<VertexWeights> DecodeWeights(BinDecoder& decoder, std::span<const int32_t> partition,
                                      const std::vector<std::vector<int32_t>>& adjacency,
                                      const WeightCodingParams& params, int64_t max_coded_weights) {
  VertexWeights out;
  out.offset.reserve(partition.size() + 1);
  out.offset.push_back(0);
  WeightContexts ctx;
  int previous_flag = 0;
  int64_t coded_weights = 0;
  std::vector<int64_t> q;
  std::vector<double> w;
  for (size_t v = 0; v < partition.size(); ++v) {
    // Values decoded past the chunk's end or after an impossible one are not trusted: stop at
    // the first vertex they would reach (work and memory stay proportional to the bytes).
    if (decoder.failed())
      return CorruptDataError("chunk WGHT: entropy-coded weights are corrupt at vertex " +
                              std::to_string(v));
    const int32_t c = partition[v];
    int keep = 0;
    if (!adjacency[c].empty()) {
      keep = decoder.Decode(ctx.has_weights[previous_flag]);
      previous_flag = keep;
    }
    if (!keep) {
      const int32_t own[1] = {c};
      const double one[1] = {1.0};
      Append(out, own, one);
      continue;
    }
    const int64_t candidates = static_cast<int64_t>(adjacency[c].size()) + 1;
    coded_weights += candidates;
    if (coded_weights > max_coded_weights)
      return ResourceExhaustedError(
          "chunk WGHT: vertex " + std::to_string(v) + " brings the coded weights to " +
          std::to_string(coded_weights) + ", more than Limits::max_weights_per_byte " +
          "allows for the chunk's size (" + std::to_string(max_coded_weights) + ")");
    const auto clusters = CandidateClusters(c, adjacency[c]);
    q.assign(clusters.size(), 0);
    q[0] = ctx.own.Decode(decoder);
    for (size_t k = 1; k < clusters.size() && !decoder.failed(); ++k)
      q[k] = ctx.neighbour.Decode(decoder);
    w.assign(clusters.size(), 0);
    Dequantise(q, params, w);
    Append(out, clusters, w);
  }
  if (decoder.failed()) return CorruptDataError("chunk WGHT: entropy-coded weights are corrupt");
  return out;
}

}  // namespace famc
