// Layered decomposition (residuals/ld_layers.h): a partition of the vertices into layers, a
// coding order in which every context is decoded before it is used, deterministic, robust to
// boundaries, several components, non-manifold faces and isolated vertices.
#include "residuals/ld_layers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "synthetic.h"

namespace famc {
namespace {

std::vector<std::set<int32_t>> Neighbours(int32_t n, const std::vector<Triangle>& triangles) {
  std::vector<std::set<int32_t>> out(n);
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) {
      out[t[k]].insert(t[(k + 1) % 3]);
      out[t[(k + 1) % 3]].insert(t[k]);
    }
  return out;
}

void ExpectValid(const LayerDecomposition& d, int32_t n) {
  ASSERT_EQ(d.layer_of_vertex.size(), static_cast<size_t>(n));
  ASSERT_EQ(d.order.size(), static_cast<size_t>(n));
  ASSERT_EQ(d.context_offset.size(), static_cast<size_t>(n) + 1);
  std::vector<int> position(n, -1);
  for (size_t i = 0; i < d.order.size(); ++i) {
    ASSERT_GE(d.order[i], 0);
    ASSERT_LT(d.order[i], n);
    EXPECT_EQ(position[d.order[i]], -1) << "vertex " << d.order[i] << " ordered twice";
    position[d.order[i]] = static_cast<int>(i);
  }
  for (size_t i = 1; i < d.order.size(); ++i)
    EXPECT_LE(d.layer_of_vertex[d.order[i - 1]], d.layer_of_vertex[d.order[i]])
        << "the order is by layer";
  for (int32_t v = 0; v < n; ++v) {
    EXPECT_LT(d.layer_of_vertex[v], d.layer_count);
    for (int32_t u : d.ContextOf(v)) {
      ASSERT_GE(u, 0);
      ASSERT_LT(u, n);
      EXPECT_LT(position[u], position[v])
          << "context vertex " << u << " of " << v << " is decoded after it";
      EXPECT_LE(d.layer_of_vertex[u], d.layer_of_vertex[v]);
    }
  }
}

TEST(LdLayers, EveryVertexIsInExactlyOneLayerAndContextsComeFirst) {
  const Animation a = testing::WavySheet(16, 2, true);
  const LayerDecomposition d = BuildLayerDecomposition(a.vertex_count, a.triangles, 8);
  ExpectValid(d, a.vertex_count);
  EXPECT_GT(d.layer_count, 3);
}

TEST(LdLayers, IsDeterministic) {
  const Animation a = testing::WavySheet(14, 2, true);
  const LayerDecomposition x = BuildLayerDecomposition(a.vertex_count, a.triangles, 8);
  const LayerDecomposition y = BuildLayerDecomposition(a.vertex_count, a.triangles, 8);
  EXPECT_EQ(x.layer_count, y.layer_count);
  EXPECT_EQ(x.layer_of_vertex, y.layer_of_vertex);
  EXPECT_EQ(x.order, y.order);
  EXPECT_EQ(x.context_offset, y.context_offset);
  EXPECT_EQ(x.context, y.context);
}

TEST(LdLayers, FinestLayerContextIsTheFullRingAndCentresAreNotAdjacent) {
  const Animation a = testing::WavySheet(16, 2, false);
  const LayerDecomposition d = BuildLayerDecomposition(a.vertex_count, a.triangles, 4);
  const auto ring = Neighbours(a.vertex_count, a.triangles);
  const uint8_t finest = static_cast<uint8_t>(d.layer_count - 1);
  int removed = 0;
  for (int32_t v = 0; v < a.vertex_count; ++v) {
    if (d.layer_of_vertex[v] != finest) continue;
    ++removed;
    const auto c = d.ContextOf(v);
    EXPECT_EQ(std::set<int32_t>(c.begin(), c.end()), ring[v]) << "vertex " << v;
    EXPECT_TRUE(d.HasRing(v));
    for (int32_t u : ring[v]) EXPECT_NE(d.layer_of_vertex[u], finest) << v << " and " << u;
  }
  // The first pass removes an independent set of interior vertices: on a 16 x 16 grid
  // (196 interior vertices) a good share of them.
  EXPECT_GT(removed, 30);
}

TEST(LdLayers, BoundaryVerticesStayInTheBaseLayer) {
  const int n = 12;
  const Animation a = testing::WavySheet(n, 2, false);
  const LayerDecomposition d = BuildLayerDecomposition(a.vertex_count, a.triangles, 8);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i == 0 || j == 0 || i == n - 1 || j == n - 1)
        EXPECT_EQ(d.layer_of_vertex[i * n + j], 0) << "boundary vertex " << i * n + j;
}

TEST(LdLayers, NonManifoldFacesAndIsolatedVerticesFallBackToTheBaseLayer) {
  Animation a = testing::WavySheet(10, 2, false);
  // Two more triangles on the interior edge (11, 22) make it non-manifold; vertex V is isolated.
  const int32_t extra = a.vertex_count;
  a.vertex_count += 3;
  a.triangles.push_back({11, 22, extra});
  a.triangles.push_back({22, 11, extra + 1});
  const LayerDecomposition d = BuildLayerDecomposition(a.vertex_count, a.triangles, 8);
  ExpectValid(d, a.vertex_count);
  for (int32_t v : {11, 22, extra, extra + 1, extra + 2})
    EXPECT_EQ(d.layer_of_vertex[v], 0) << "vertex " << v;
  EXPECT_TRUE(d.ContextOf(extra + 2).empty()) << "an isolated vertex has no context";
}

TEST(LdLayers, OneLayerIsABreadthFirstOrderWithPreviouslyOrderedNeighbours) {
  const Animation a = testing::WavySheet(8, 2, true);
  const LayerDecomposition d = BuildLayerDecomposition(a.vertex_count, a.triangles, 1);
  ExpectValid(d, a.vertex_count);
  EXPECT_EQ(d.layer_count, 1);
  const auto ring = Neighbours(a.vertex_count, a.triangles);
  int without_context = 0;
  for (int32_t v = 0; v < a.vertex_count; ++v) {
    if (d.ContextOf(v).empty()) ++without_context;
    for (int32_t u : d.ContextOf(v)) EXPECT_TRUE(ring[v].count(u)) << u << " is not next to " << v;
  }
  EXPECT_EQ(without_context, 2) << "one vertex per connected component starts without context";
}

TEST(LdLayers, IgnoresMalformedTrianglesAndHandlesAnEmptyMesh) {
  const std::vector<Triangle> triangles = {{0, 1, 2}, {0, 0, 1}, {1, 2, 99}, {-4, 1, 2}};
  const LayerDecomposition d = BuildLayerDecomposition(3, triangles, 8);
  ExpectValid(d, 3);
  const LayerDecomposition empty = BuildLayerDecomposition(0, {}, 8);
  EXPECT_TRUE(empty.order.empty());
  EXPECT_EQ(empty.context_offset.size(), 1u);
}

}  // namespace
}  // namespace famc
