#include "weights/skinning_prediction.h"

#include <cstring>
#include <map>

#include "core/thread_pool.h"

namespace famc {

namespace {

// The Lanes helpers are file-local and inlined, so the ABI note GCC gives for passing a 32-byte
// vector without AVX (-Wpsabi) concerns no call that crosses a boundary.
#pragma GCC diagnostic ignored "-Wpsabi"

// Four doubles processed together (SSE2 pairs or one AVX register); every lane does exactly the
// scalar operations, so vector and scalar paths give the same bits.
using Lanes = double __attribute__((vector_size(32)));
constexpr int kLanes = 4;
Lanes Load(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
void Store(double* p, Lanes v) { std::memcpy(p, &v, sizeof v); }

// acc_r[j] += w[j] * (((l_r0 x0[j] + l_r1 x1[j]) + l_r2 x2[j]) + t_r) for j in [0, n).
void AccumulateTransform(const Affine& a, const double* x, const double* w, int64_t n,
                         double* acc) {
  const double* x0 = x;
  const double* x1 = x + n;
  const double* x2 = x + 2 * n;
  for (int r = 0; r < 3; ++r) {
    const double l0 = a.l[r * 3], l1 = a.l[r * 3 + 1], l2 = a.l[r * 3 + 2], t = a.t[r];
    double* out = acc + r * n;
    int64_t j = 0;
    for (; j + kLanes <= n; j += kLanes) {
      const Lanes y = ((l0 * Load(x0 + j) + l1 * Load(x1 + j)) + l2 * Load(x2 + j)) + t;
      Store(out + j, Load(out + j) + Load(w + j) * y);
    }
    for (; j < n; ++j) out[j] += w[j] * (((l0 * x0[j] + l1 * x1[j]) + l2 * x2[j]) + t);
  }
}

}  // namespace

SkinningPredictor::SkinningPredictor(std::span<const float> key, const VertexWeights& weights,
                                     int32_t cluster_count)
    : vertex_count_(static_cast<int32_t>(weights.offset.size()) - 1),
      cluster_count_(cluster_count) {
  std::map<std::vector<int32_t>, size_t> group_of_list;
  std::vector<int32_t> list;
  for (int32_t v = 0; v < vertex_count_; ++v) {
    list.assign(weights.cluster.begin() + weights.offset[v],
                weights.cluster.begin() + weights.offset[v + 1]);
    auto it = group_of_list.find(list);
    if (it == group_of_list.end()) {
      it = group_of_list.emplace(list, groups_.size()).first;
      groups_.push_back(Group{list, {}, {}, {}});
    }
    groups_[it->second].vertices.push_back(v);
  }
  for (Group& g : groups_) {
    const size_t n = g.vertices.size();
    g.x.resize(3 * n);
    g.w.resize(g.clusters.size() * n);
    for (size_t j = 0; j < n; ++j) {
      const int32_t v = g.vertices[j];
      for (int a = 0; a < 3; ++a) g.x[a * n + j] = key[static_cast<size_t>(v) * 3 + a];
      for (size_t i = 0; i < g.clusters.size(); ++i)
        g.w[i * n + j] = weights.weight[weights.offset[v] + i];
    }
  }
}

void SkinningPredictor::PredictFrame(const Affine* transforms, double* out,
                                     std::vector<double>& acc) const {
  for (const Group& g : groups_) {
    const int64_t n = static_cast<int64_t>(g.vertices.size());
    acc.assign(3 * n, 0.0);
    for (size_t i = 0; i < g.clusters.size(); ++i)
      AccumulateTransform(transforms[g.clusters[i]], g.x.data(), g.w.data() + i * n, n, acc.data());
    for (int64_t j = 0; j < n; ++j) {
      double* dst = out + static_cast<size_t>(g.vertices[j]) * 3;
      dst[0] = acc[j];
      dst[1] = acc[n + j];
      dst[2] = acc[2 * n + j];
    }
  }
}

void SkinningPredictor::Predict(std::span<const Affine> transforms, int32_t frames,
                                std::span<double> out, int threads) const {
  const size_t frame_size = static_cast<size_t>(vertex_count_) * 3;
  ParallelFor(frames, threads, [&](int64_t begin, int64_t end) {
    std::vector<double> acc;
    for (int64_t f = begin; f < end; ++f)
      PredictFrame(transforms.data() + f * cluster_count_, out.data() + f * frame_size, acc);
  });
}

void PredictFrames(std::span<const float> key, const VertexWeights& weights,
                   std::span<const Affine> transforms, int32_t cluster_count, int32_t frames,
                   std::span<double> out, int threads) {
  SkinningPredictor(key, weights, cluster_count).Predict(transforms, frames, out, threads);
}

}  // namespace famc
