#include "partition/segmentation.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <utility>

#include "core/thread_pool.h"
#include "partition/cluster_graph.h"
#include "partition/cluster_stats.h"
#include "partition/collapse_queue.h"

namespace famc {
namespace {

constexpr std::string_view kStage = "segmentation";
constexpr int64_t kCancelCheckInterval = 64;   // queue pops
constexpr size_t kInitialBlock = 8192;         // initial costs per cancellation check
constexpr size_t kInexactBatch = 8;            // inexact candidates evaluated together
constexpr int64_t kParallelWorkMin = 200'000;  // multiply-adds below which a batch stays serial
constexpr size_t kCompactSlack = 4096;         // garbage candidates tolerated beyond 2x live
// Costs within this fraction of the energy S they were computed on (an RMS misfit of 1e-5 of the
// positions' RMS distance from the key frame's centre; E's rounding lives there) count as zero.
constexpr double kNoiseFloor = 1e-10;

uint64_t SplitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

struct Cost {
  double value = 0;
  int32_t n = 0;
  bool virtual_cluster = false;  // computed on 3.2's virtual cluster: not a bound after a merge
};

// What is known of an edge's cost: `key` is a lower bound of its current cost, exact when the
// versions match those of its clusters (below). Its candidate in the queue carries `stamp`.
struct EdgeState {
  double key = 0;
  uint32_t stamp = 0;
  uint32_t va = 0, vb = 0;  // cluster versions when the cost was computed
  int32_t n = 0;            // vertices the cost was computed on
  bool virtual_cluster = false;
};

// Exact greedy with lower bounds (DESIGN.md 4.2). Recomputing the costs of all edges around a
// grown cluster re-evaluates ever larger neighbourhoods (quadratic in the cluster size for a
// cluster growing one vertex at a time), so a merge only lowers their keys to a bound:
//   cost(K ∪ G, N) >= max(cost(K, N), cost(G, N)) - cost(K, G),
// as E(K ∪ G ∪ N) >= E(K ∪ N) + E(G) (one affine map per frame never fits a union better than one
// map per part). An inexact key reaching the top is evaluated and pushed back; an exact key on top
// is the cheapest edge, so the collapses are those of the greedy that recomputes every cost. A
// merge that costs nothing (below the noise floor) lowers no key: rigid parts grow with about one
// evaluation per merge. Costs computed on 3.2's virtual clusters are no such bound: the edges of
// clusters that small are evaluated at once.
class Segmenter {
 public:
  Segmenter(const Animation& animation, std::span<const float> key_frame,
            const SegmentationOptions& options, const ProgressContext& progress)
      : options_(options),
        progress_(progress),
        table_(animation, key_frame),
        frames_(animation.frame_count),
        vertex_count_(animation.vertex_count),
        virtual_edges_(ComputeVirtualEdges(animation, options.virtual_edges, options.seed)),
        vertex_graph_(BuildVertexGraph(vertex_count_, animation.triangles, virtual_edges_)),
        cluster_graph_(InitialAdjacency()) {
    stats_.resize(vertex_count_);
    members_.resize(vertex_count_);
    error_.assign(vertex_count_, 0.0);
    version_.assign(vertex_count_, 0);
    for (int32_t v = 0; v < vertex_count_; ++v) {
      stats_[v] = VertexStats(table_, v, /*with_b=*/kStoredStatsMinVertices <= 1);
      vertex_s_.push_back(stats_[v].s);
      members_[v] = {v};
    }
    const double diagonal = table_.key_frame_diagonal() > 0 ? table_.key_frame_diagonal() : 1.0;
    threshold_scale_ = options.threshold * options.threshold * diagonal * diagonal * frames_;
  }

  StatusOr<Segmentation> Run() {
    FAMC_RETURN_IF_ERROR(PushInitialEdges());
    const bool by_threshold = options_.target_clusters == 0;
    const int32_t target = by_threshold ? 1 : std::min(options_.target_clusters, vertex_count_);
    const int64_t planned = std::max<int64_t>(1, vertex_count_ - target);
    const int64_t report_every = std::max<int64_t>(1, planned / 100);
    int32_t clusters = vertex_count_;
    int32_t collapses = 0;
    int64_t pops = 0;
    progress_.Report(0.0, kStage);
    while (clusters > target && !queue_.empty()) {
      if (++pops % kCancelCheckInterval == 0 && progress_.cancelled())
        return CancelledError("segmentation cancelled after " + std::to_string(collapses) +
                              " collapses");
      const CollapseCandidate top = queue_.top();
      const EdgeState* edge = Find(top.a, top.b);
      if (edge == nullptr || edge->stamp != top.stamp) {
        queue_.Pop();  // superseded
        continue;
      }
      if (!IsExact(top.a, top.b, *edge)) {
        EvaluateInexactTop();
        continue;
      }
      if (by_threshold && std::max(edge->key, 0.0) > threshold_scale_ * edge->n) break;
      queue_.Pop();
      Merge(top.a, top.b);
      --clusters;
      ++collapses;
      if (collapses % report_every == 0)
        progress_.Report(std::min(1.0, static_cast<double>(collapses) / planned), kStage);
    }
    progress_.Report(1.0, kStage);
    return Result(collapses);
  }

 private:
  static uint64_t PairKey(int32_t a, int32_t b) {
    if (a > b) std::swap(a, b);
    return (static_cast<uint64_t>(a) << 32) | static_cast<uint32_t>(b);
  }
  EdgeState* Find(int32_t a, int32_t b) {
    const auto it = edges_.find(PairKey(a, b));
    return it == edges_.end() ? nullptr : &it->second;
  }
  bool IsExact(int32_t a, int32_t b, const EdgeState& e) const {
    if (a > b) std::swap(a, b);
    return e.va == version_[a] && e.vb == version_[b];
  }

  std::vector<std::vector<int32_t>> InitialAdjacency() const {
    std::vector<std::vector<int32_t>> adjacency(vertex_count_);
    for (int32_t v = 0; v < vertex_count_; ++v) {
      const auto n = vertex_graph_.of(v);
      adjacency[v].assign(n.begin(), n.end());
    }
    return adjacency;
  }

  // Costs within the noise floor (rounding of E on exactly affine unions) count as 0, so that
  // their order is the seeded tie order, not rounding noise.
  // `energy`: S of the vertices the cost was computed on.
  Cost Clamped(Cost c, double energy) const {
    if (std::abs(c.value) <= kNoiseFloor * energy) c.value = 0;
    return c;
  }

  // Queues edge (a, b) with the given key: exact (computed with the current versions) or a bound.
  // The tie-break hashes the pair and the seed only: a bound then sorts where its exact cost
  // would if equal, so an exact key on top is the least (cost, tie) of all, and a re-evaluated
  // cost that did not change keeps its place.
  void Queue(int32_t a, int32_t b, const Cost& key, bool exact) {
    if (a > b) std::swap(a, b);
    EdgeState& e = edges_[PairKey(a, b)];
    e.key = key.value;
    e.n = key.n;
    e.virtual_cluster = key.virtual_cluster;
    ++e.stamp;
    if (exact) {
      e.va = version_[a];
      e.vb = version_[b];
    } else {
      e.va = version_[a] - 1;  // any value but the current one (versions only grow)
    }
    const uint64_t tie = SplitMix64(options_.seed ^ SplitMix64(PairKey(a, b)));
    queue_.Push({key.value, tie, a, b, e.stamp});
  }

  // Rough multiply-adds of Evaluate(a, b), to decide whether a batch is worth the thread pool.
  int64_t EvaluationWork(int32_t a, int32_t b) const {
    const bool stored_a = !stats_[a].b.empty(), stored_b = !stats_[b].b.empty();
    if (stored_a && stored_b) return int64_t{48} * frames_;
    const int64_t small =
        (stored_a ? 0 : stats_[a].vertex_count) + (stored_b ? 0 : stats_[b].vertex_count);
    return int64_t{12} * frames_ * std::min<int64_t>(small, options_.min_fit_vertices + 16);
  }

  // Evaluates every pair and queues its exact cost, in parallel when worth it.
  void EvaluateAndQueue(std::span<const std::pair<int32_t, int32_t>> pairs) {
    evaluations_ += static_cast<int64_t>(pairs.size());
    std::vector<Cost> costs(pairs.size());
    int64_t work = 0;
    for (const auto& [a, b] : pairs) work += EvaluationWork(a, b);
    auto body = [&](int64_t begin, int64_t end) {
      for (int64_t i = begin; i < end; ++i) costs[i] = Evaluate(pairs[i].first, pairs[i].second);
    };
    if (work >= kParallelWorkMin)
      ParallelFor(static_cast<int64_t>(pairs.size()), options_.threads, body);
    else
      body(0, static_cast<int64_t>(pairs.size()));
    for (size_t i = 0; i < pairs.size(); ++i)
      Queue(pairs[i].first, pairs[i].second, costs[i], /*exact=*/true);
  }

  Status PushInitialEdges() {
    std::vector<std::pair<int32_t, int32_t>> edges;
    edges.reserve(vertex_graph_.neighbours.size() / 2);
    for (int32_t u = 0; u < vertex_count_; ++u)
      for (int32_t v : vertex_graph_.of(u))
        if (v > u) edges.emplace_back(u, v);
    edges_.reserve(edges.size() * 2);
    for (size_t start = 0; start < edges.size(); start += kInitialBlock) {
      if (progress_.cancelled()) return CancelledError("segmentation cancelled");
      const size_t count = std::min<size_t>(kInitialBlock, edges.size() - start);
      EvaluateAndQueue(std::span(edges).subspan(start, count));
    }
    return Status::Ok();
  }

  // Pops the inexact candidates on top (up to kInexactBatch, stopping at an exact one), evaluates
  // them together and queues their exact costs. Which ones are evaluated together changes no
  // result (the collapse order is that of exact costs), only the time.
  void EvaluateInexactTop() {
    std::vector<std::pair<int32_t, int32_t>> pairs;
    while (pairs.size() < kInexactBatch && !queue_.empty()) {
      const CollapseCandidate& top = queue_.top();
      const EdgeState* edge = Find(top.a, top.b);
      if (edge == nullptr || edge->stamp != top.stamp) {
        queue_.Pop();
        continue;
      }
      if (IsExact(top.a, top.b, *edge)) break;
      pairs.emplace_back(top.a, top.b);
      queue_.Pop();
    }
    EvaluateAndQueue(pairs);
  }

  VertexSet SetOf(int32_t c) const { return {stats_[c], members_[c]}; }

  // E of an arbitrary small vertex set, from scratch.
  double VertexSetError(std::span<const int32_t> vertices) const {
    thread_local std::vector<double> b;
    b.assign(static_cast<size_t>(frames_) * 12, 0.0);
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    double s = 0;
    for (int32_t v : vertices) {
      const Eigen::Vector4d x = table_.x(v);
      m.noalias() += x * x.transpose();
      s += vertex_s_[v];
      AccumulateVertexB(table_, v, b);
    }
    return FitErrorFromMoments(m, s, GramOfB(b, frames_));
  }

  // a ∪ b plus whole vertex rings around it until it has min_fit_vertices vertices (3.2).
  std::vector<int32_t> VirtualCluster(int32_t a, int32_t b) const {
    std::vector<int32_t> cluster = members_[a];
    cluster.insert(cluster.end(), members_[b].begin(), members_[b].end());
    std::sort(cluster.begin(), cluster.end());
    std::vector<int32_t> frontier = cluster;
    while (static_cast<int32_t>(cluster.size()) < options_.min_fit_vertices) {
      std::vector<int32_t> ring;
      for (int32_t v : frontier)
        for (int32_t w : vertex_graph_.of(v))
          if (!std::binary_search(cluster.begin(), cluster.end(), w)) ring.push_back(w);
      std::sort(ring.begin(), ring.end());
      ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
      if (ring.empty()) break;
      std::vector<int32_t> grown;
      std::merge(cluster.begin(), cluster.end(), ring.begin(), ring.end(),
                 std::back_inserter(grown));
      cluster = std::move(grown);
      frontier = std::move(ring);
    }
    return cluster;
  }

  // G of a ∪ b from the parts' G and their cross term (cluster_stats.h).
  Eigen::Matrix4d UnionGram(int32_t a, int32_t b) const {
    const Eigen::Matrix4d cross = CrossGram(table_, SetOf(a), SetOf(b));
    return stats_[a].g + stats_[b].g + cross + cross.transpose();
  }

  // The cost of collapsing the edge between clusters a and b. Pure: reads only state that no
  // other thread writes during a batch.
  Cost Evaluate(int32_t a, int32_t b) const {
    const int32_t n = stats_[a].vertex_count + stats_[b].vertex_count;
    if (n < options_.min_fit_vertices) {
      if (!options_.neighbour_inclusion) return {0.0, n};
      const std::vector<int32_t> cluster = VirtualCluster(a, b);
      double energy = 0;
      for (int32_t v : cluster) energy += vertex_s_[v];
      const double e = VertexSetError(cluster) - error_[a] - error_[b];
      return Clamped({std::max(0.0, e), static_cast<int32_t>(cluster.size()), true}, energy);
    }
    const double energy = stats_[a].s + stats_[b].s;
    const double union_error =
        FitErrorFromMoments(stats_[a].m + stats_[b].m, energy, UnionGram(a, b));
    if (options_.cost == CollapseCost::kUnionError) return Clamped({union_error, n}, energy);
    return Clamped({union_error - error_[a] - error_[b], n}, energy);
  }

  // B of `keep` after `gone` joins it, when the union is big enough to store one.
  void MergeStoredB(int32_t keep, int32_t gone) {
    ClusterStats& kept = stats_[keep];
    const ClusterStats& other = stats_[gone];
    if (kept.vertex_count + other.vertex_count < kStoredStatsMinVertices) return;
    if (kept.b.empty()) {
      kept.b.assign(static_cast<size_t>(frames_) * 12, 0.0);
      for (int32_t v : members_[keep]) AccumulateVertexB(table_, v, kept.b);
    }
    if (!other.b.empty()) {
      for (size_t i = 0; i < kept.b.size(); ++i) kept.b[i] += other.b[i];
    } else {
      for (int32_t v : members_[gone]) AccumulateVertexB(table_, v, kept.b);
    }
  }

  void Merge(int32_t a, int32_t b) {
    // The bigger cluster survives (ties: the smaller id), so member lists move O(V log V) total.
    int32_t keep = a, gone = b;
    if (stats_[b].vertex_count > stats_[a].vertex_count) std::swap(keep, gone);
    const int32_t keep_size_before = stats_[keep].vertex_count;
    const double errors_before = error_[keep] + error_[gone];
    const Eigen::Matrix4d union_g = UnionGram(keep, gone);
    MergeStoredB(keep, gone);
    ClusterStats& kept = stats_[keep];
    kept.AddMoments(stats_[gone]);
    kept.g = union_g;
    error_[keep] = FitError(kept);
    // cost(K, G) of the bound above (not 3.2's virtual-cluster cost); E(K ∪ G) alone for
    // kUnionError, whose costs never fall as a cluster grows.
    double lowering = 0;
    if (options_.cost == CollapseCost::kErrorIncrease)
      lowering =
          std::max(0.0, Clamped({error_[keep] - errors_before, kept.vertex_count}, kept.s).value);

    // Edges of gone: those keep does not have move to keep (evaluated now); the others' bound is
    // the better of the two.
    const std::vector<int32_t>& keep_list = cluster_graph_.neighbours(keep);
    std::vector<std::pair<int32_t, int32_t>> evaluate;
    for (int32_t n : cluster_graph_.neighbours(gone)) {
      const auto it = edges_.find(PairKey(gone, n));
      const EdgeState gone_edge = it->second;
      edges_.erase(it);
      if (n == keep) continue;
      if (std::binary_search(keep_list.begin(), keep_list.end(), n)) {
        EdgeState* e = Find(keep, n);
        if (!gone_edge.virtual_cluster) e->key = std::max(e->key, gone_edge.key);
      } else {
        evaluate.emplace_back(keep, n);
      }
    }
    members_[keep].insert(members_[keep].end(), members_[gone].begin(), members_[gone].end());
    stats_[gone] = ClusterStats();
    std::vector<int32_t>().swap(members_[gone]);
    error_[gone] = 0;
    ++version_[keep];
    ++version_[gone];
    cluster_graph_.Merge(keep, gone);

    // Keep's other edges: lowered to the bound, or evaluated at once where 3.2 applies.
    const bool small = options_.neighbour_inclusion && keep_size_before < options_.min_fit_vertices;
    const size_t moved = evaluate.size();
    if (options_.recompute_every_cost) {
      evaluate.clear();
      for (int32_t n : cluster_graph_.neighbours(keep)) evaluate.emplace_back(keep, n);
    } else if (lowering > 0 || small) {
      for (int32_t n : cluster_graph_.neighbours(keep)) {
        if (std::find(evaluate.begin(), evaluate.begin() + moved, std::pair{keep, n}) !=
            evaluate.begin() + moved)
          continue;
        const EdgeState* e = Find(keep, n);
        if (small && (e->virtual_cluster ||
                      kept.vertex_count + stats_[n].vertex_count < options_.min_fit_vertices))
          evaluate.emplace_back(keep, n);
        else
          Queue(keep, n, {std::max(0.0, e->key - lowering), e->n}, /*exact=*/false);
      }
    }
    EvaluateAndQueue(evaluate);
    if (queue_.size() > 2 * edges_.size() + kCompactSlack)
      queue_.Compact([&](const CollapseCandidate& c) {
        const auto it = edges_.find(PairKey(c.a, c.b));
        return it == edges_.end() || it->second.stamp != c.stamp;
      });
  }

  Segmentation Result(int32_t collapses) const {
    Segmentation result;
    result.cluster_of_vertex.assign(vertex_count_, -1);
    result.collapses = collapses;
    result.cost_evaluations = evaluations_;
    // Number clusters by their smallest vertex.
    std::vector<std::pair<int32_t, int32_t>> first_vertex;  // (smallest vertex, cluster)
    for (int32_t c = 0; c < vertex_count_; ++c)
      if (!members_[c].empty())
        first_vertex.emplace_back(*std::min_element(members_[c].begin(), members_[c].end()), c);
    std::sort(first_vertex.begin(), first_vertex.end());
    for (size_t id = 0; id < first_vertex.size(); ++id) {
      const int32_t c = first_vertex[id].second;
      for (int32_t v : members_[c]) result.cluster_of_vertex[v] = static_cast<int32_t>(id);
      result.fit_error += error_[c];
    }
    result.cluster_count = static_cast<int32_t>(first_vertex.size());
    result.virtual_edges = virtual_edges_;
    return result;
  }

  const SegmentationOptions& options_;
  const ProgressContext& progress_;
  const TrajectoryTable table_;
  const int32_t frames_;
  const int32_t vertex_count_;
  const std::vector<std::array<int32_t, 2>> virtual_edges_;
  const VertexGraph vertex_graph_;
  ClusterGraph cluster_graph_;
  std::vector<ClusterStats> stats_;
  std::vector<std::vector<int32_t>> members_;
  std::vector<double> error_;
  std::vector<double> vertex_s_;   // S of each single vertex (for 3.2's virtual clusters)
  std::vector<uint32_t> version_;  // bumped whenever the cluster changes
  std::unordered_map<uint64_t, EdgeState> edges_;  // by PairKey: every edge of the cluster graph
  CollapseQueue queue_;
  int64_t evaluations_ = 0;
  double threshold_scale_ = 0;  // (threshold * D)² * F: cost limit per vertex of the union
};

bool AllFinite(std::span<const float> values) {
  return std::all_of(values.begin(), values.end(), [](float x) { return std::isfinite(x); });
}

Status ValidateInputs(const Animation& animation, std::span<const float> key_frame,
                      const SegmentationOptions& options) {
  FAMC_RETURN_IF_ERROR(animation.Validate().WithContext("segmentation"));
  if (animation.vertex_count > 0 && animation.frame_count < 1)
    return InvalidArgumentError("segmentation: the animation has no frames");
  const size_t expected = static_cast<size_t>(animation.vertex_count) * 3;
  if (key_frame.size() != expected)
    return InvalidArgumentError("segmentation: key_frame has " + std::to_string(key_frame.size()) +
                                " floats, expected 3 * vertex_count = " + std::to_string(expected));
  if (!AllFinite(key_frame))
    return InvalidArgumentError("segmentation: key_frame has a non-finite coordinate");
  if (!std::isfinite(options.threshold) || options.threshold < 0)
    return InvalidArgumentError("segmentation: threshold must be finite and >= 0, got " +
                                std::to_string(options.threshold));
  if (options.target_clusters < 0)
    return InvalidArgumentError("segmentation: target_clusters must be >= 0, got " +
                                std::to_string(options.target_clusters));
  if (options.min_fit_vertices < 0 || options.min_fit_vertices > kMaxMinFitVertices)
    return InvalidArgumentError("segmentation: min_fit_vertices must be in [0, " +
                                std::to_string(kMaxMinFitVertices) + "], got " +
                                std::to_string(options.min_fit_vertices));
  return Status::Ok();
}

}  // namespace

StatusOr<Segmentation> SegmentAnimation(const Animation& animation,
                                        std::span<const float> key_frame,
                                        const SegmentationOptions& options,
                                        const ProgressContext& progress) {
  FAMC_RETURN_IF_ERROR(ValidateInputs(animation, key_frame, options));
  if (progress.cancelled()) return CancelledError("segmentation cancelled before it started");
  Segmenter segmenter(animation, key_frame, options, progress);
  return segmenter.Run();
}

}  // namespace famc
