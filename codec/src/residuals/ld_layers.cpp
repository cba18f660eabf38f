#include "residuals/ld_layers.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <algorithm>
#include <cstdlib>
#include <deque>

namespace famc {

namespace {

using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;
using VertexHandle = OpenMesh::VertexHandle;

// The connectivity as an OpenMesh half-edge mesh with vertex handle i = vertex i. Faces that
// would make it non-manifold (an edge used twice in one direction, a vertex already closed)
// are left out and their vertices locked (their mesh 1-ring is not their real one).
Mesh BuildMesh(int32_t vertex_count, std::span<const Triangle> triangles,
               std::vector<uint8_t>& locked) {
  Mesh mesh;
  mesh.request_vertex_status();
  mesh.request_edge_status();
  mesh.request_halfedge_status();
  mesh.request_face_status();
  for (int32_t v = 0; v < vertex_count; ++v) mesh.add_vertex(Mesh::Point(0, 0, 0));
  auto lock = [&](const Triangle& t) {
    for (int32_t i : t)
      if (i >= 0 && i < vertex_count) locked[i] = 1;
  };
  for (const Triangle& t : triangles) {
    bool ok = t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
    for (int32_t i : t) ok = ok && i >= 0 && i < vertex_count;
    if (ok) {
      const VertexHandle h[3] = {VertexHandle(t[0]), VertexHandle(t[1]), VertexHandle(t[2])};
      for (int k = 0; k < 3 && ok; ++k) {
        if (!mesh.is_isolated(h[k]) && !mesh.is_boundary(h[k])) ok = false;  // closed vertex
        const auto he = mesh.find_halfedge(h[k], h[(k + 1) % 3]);
        if (he.is_valid() && !mesh.is_boundary(he)) ok = false;  // edge already used this way
      }
      if (ok) ok = mesh.add_face(h[0], h[1], h[2]).is_valid();
    }
    if (!ok) lock(t);
  }
  return mesh;
}

// One removal of a patch centre: collapse onto ring vertex `target` (index into the ring), and
// for the regular hexagon retriangulations also flip the edge target -- ring[target + 3].
struct Removal {
  int target = -1;
  bool flip = false;
  int cost = 0;
};

// The cheapest legal removal of `v` whose ring (cyclic) is `ring`, or target -1 when none is.
Removal CheapestRemoval(Mesh& mesh, VertexHandle v, const std::vector<VertexHandle>& ring) {
  const int d = static_cast<int>(ring.size());
  std::vector<int> valence(d);
  for (int k = 0; k < d; ++k) valence[k] = static_cast<int>(mesh.valence(ring[k]));
  Removal best;
  auto consider = [&](int target, bool flip, const std::vector<int>& after) {
    int cost = 0;
    for (int k = 0; k < d; ++k) cost += std::abs(after[k] - 6);
    if (best.target < 0 || cost < best.cost) best = {target, flip, cost};
  };
  std::vector<int> after(d);
  for (int k = 0; k < d; ++k) {
    if (!mesh.is_collapse_ok(mesh.find_halfedge(v, ring[k]))) continue;
    for (int j = 0; j < d; ++j) after[j] = valence[j];
    after[k] += d - 4;  // loses v, gains the ring vertices it was not adjacent to
    after[(k + 1) % d] -= 1;
    after[(k + d - 1) % d] -= 1;
    consider(k, false, after);
  }
  if (d == 6) {
    // Hexagon -> triangle (c_s, c_s+2, c_s+4) and three ears: collapse onto c_s, flip
    // c_s -- c_s+3 into c_s+2 -- c_s+4.
    for (int s = 0; s < 2; ++s) {
      if (!mesh.is_collapse_ok(mesh.find_halfedge(v, ring[s]))) continue;
      if (mesh.find_halfedge(ring[s + 2], ring[s + 4]).is_valid()) continue;
      for (int j = 0; j < d; ++j) after[j] = valence[j] + ((j - s) % 2 == 0 ? 1 : -1);
      consider(s, true, after);
    }
  }
  return best;
}

void ApplyRemoval(Mesh& mesh, VertexHandle v, const std::vector<VertexHandle>& ring,
                  const Removal& r) {
  const VertexHandle target = ring[r.target];
  mesh.collapse(mesh.find_halfedge(v, target));
  if (!r.flip) return;
  const auto he = mesh.find_halfedge(target, ring[(r.target + 3) % ring.size()]);
  if (he.is_valid() && mesh.is_flip_ok(mesh.edge_handle(he))) mesh.flip(mesh.edge_handle(he));
}

std::vector<VertexHandle> RingOf(const Mesh& mesh, VertexHandle v) {
  std::vector<VertexHandle> ring;
  for (auto it = mesh.cvv_ccwiter(v); it.is_valid(); ++it) ring.push_back(*it);
  return ring;
}

// Breadth-first walk of the current mesh from the lowest-numbered unvisited live vertex,
// calling visit(v) for each vertex once.
template <typename Visit>
void WalkBreadthFirst(const Mesh& mesh, const std::vector<uint8_t>& removed, Visit&& visit) {
  const int32_t n = static_cast<int32_t>(mesh.n_vertices());
  std::vector<uint8_t> seen(n, 0);
  std::deque<int32_t> queue;
  for (int32_t seed = 0; seed < n; ++seed) {
    if (removed[seed] || seen[seed]) continue;
    seen[seed] = 1;
    queue.push_back(seed);
    while (!queue.empty()) {
      const int32_t u = queue.front();
      queue.pop_front();
      visit(u);
      if (mesh.is_isolated(VertexHandle(u))) continue;  // (its circulator is not valid)
      for (auto it = mesh.cvv_ccwiter(VertexHandle(u)); it.is_valid(); ++it) {
        const int32_t w = it->idx();
        if (!seen[w] && !removed[w]) {
          seen[w] = 1;
          queue.push_back(w);
        }
      }
    }
  }
}

}  // namespace

LayerDecomposition BuildLayerDecomposition(int32_t vertex_count,
                                           std::span<const Triangle> triangles, int max_layers) {
  max_layers = std::clamp(max_layers, 1, kMaxLayerCount);
  const int32_t n = std::max(vertex_count, 0);
  std::vector<uint8_t> locked(n, 0), removed(n, 0);
  Mesh mesh = BuildMesh(n, triangles, locked);

  // Simplification passes; passes[p] = the vertices removed by pass p, in removal order.
  std::vector<std::vector<int32_t>> passes;
  std::vector<std::vector<int32_t>> ring_of(n);
  std::vector<uint8_t> in_patch(n);
  for (int pass = 0; pass + 1 < max_layers; ++pass) {
    std::fill(in_patch.begin(), in_patch.end(), 0);
    std::vector<int32_t> centres;
    WalkBreadthFirst(mesh, removed, [&](int32_t u) {
      const VertexHandle h(u);
      if (in_patch[u] || locked[u] || mesh.is_isolated(h) || mesh.is_boundary(h)) return;
      const size_t degree = mesh.valence(h);
      if (degree < 3 || degree > 6) return;
      in_patch[u] = 1;
      for (auto it = mesh.cvv_ccwiter(h); it.is_valid(); ++it) in_patch[it->idx()] = 1;
      centres.push_back(u);
    });
    std::vector<int32_t> done;
    for (int32_t u : centres) {
      const VertexHandle h(u);
      const std::vector<VertexHandle> ring = RingOf(mesh, h);
      const Removal r = CheapestRemoval(mesh, h, ring);
      if (r.target < 0) continue;
      ring_of[u].clear();
      for (VertexHandle w : ring) ring_of[u].push_back(w.idx());
      ApplyRemoval(mesh, h, ring, r);
      removed[u] = 1;
      done.push_back(u);
    }
    if (done.empty()) break;
    passes.push_back(std::move(done));
  }

  LayerDecomposition out;
  out.layer_count = 1 + static_cast<int32_t>(passes.size());
  out.layer_of_vertex.assign(n, 0);
  out.order.reserve(n);
  std::vector<std::vector<int32_t>> context_of(n);
  // Base layer: breadth-first over the coarsest mesh; context = neighbours already ordered.
  std::vector<uint8_t> ordered(n, 0);
  WalkBreadthFirst(mesh, removed, [&](int32_t u) {
    if (!mesh.is_isolated(VertexHandle(u)))
      for (auto it = mesh.cvv_ccwiter(VertexHandle(u)); it.is_valid(); ++it)
        if (ordered[it->idx()]) context_of[u].push_back(it->idx());
    ordered[u] = 1;
    out.order.push_back(u);
  });
  // Then the removed vertices, the last pass (coarsest) first.
  for (size_t p = passes.size(); p-- > 0;) {
    const uint8_t layer = static_cast<uint8_t>(passes.size() - p);
    for (int32_t u : passes[p]) {
      out.layer_of_vertex[u] = layer;
      context_of[u] = std::move(ring_of[u]);
      out.order.push_back(u);
    }
  }
  out.context_offset.assign(n + 1, 0);
  for (int32_t v = 0; v < n; ++v)
    out.context_offset[v + 1] = out.context_offset[v] + static_cast<int32_t>(context_of[v].size());
  out.context.reserve(out.context_offset[n]);
  for (int32_t v = 0; v < n; ++v)
    out.context.insert(out.context.end(), context_of[v].begin(), context_of[v].end());
  return out;
}

}  // namespace famc
