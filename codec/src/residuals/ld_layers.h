// Layered decomposition of a triangle mesh (DESIGN.md 4.5; Stefanoski et al. 2007, the layers of
// the MPEG-4 FAMC reference): vertex layers by successive decimation of the connectivity, and
// for every vertex its context, the already decoded neighbours its residual is predicted from.
//
// Connectivity only and deterministic: the decoder rebuilds exactly what the encoder used from
// the decoded triangles, nothing is sent. Any input works: vertices of faces that do not fit a
// manifold half-edge mesh, boundary vertices and isolated vertices are never removed (they stay
// in the base layer).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "famc/animation.h"

namespace famc {

struct LayerDecomposition {
  int32_t layer_count = 1;  // layers 0 (base, coarsest) .. layer_count - 1 (finest)
  std::vector<uint8_t> layer_of_vertex;
  // Coding order: every vertex once, by layer (0 first); a vertex's context vertices always
  // come earlier in this order.
  std::vector<int32_t> order;
  // Context of vertex v: context[context_offset[v] .. context_offset[v + 1]), in cyclic ring
  // order for removed vertices (their 1-ring at removal), in traversal order for base vertices
  // (their already ordered neighbours in the coarsest mesh; empty for the first of a component).
  std::vector<int32_t> context_offset;
  std::vector<int32_t> context;

  std::span<const int32_t> ContextOf(int32_t v) const {
    return {context.data() + context_offset[v],
            static_cast<size_t>(context_offset[v + 1] - context_offset[v])};
  }
  // True for a removed vertex whose context is its complete 1-ring (cyclic order).
  bool HasRing(int32_t v) const { return layer_of_vertex[v] > 0; }
};

// At most kMaxLayerCount layers (so layer indices fit contexts and a byte).
inline constexpr int kMaxLayerCount = 16;

// Runs up to max_layers - 1 simplification passes (clamped to [1, kMaxLayerCount] layers). Each
// pass walks the current mesh breadth first from the lowest-numbered unvisited vertex; a vertex
// becomes a patch centre (patch = the vertex and its 1-ring) when it lies in no patch taken
// earlier in this pass (so centres are never adjacent and patches share no triangle), it is
// interior, and its degree is 3..6. Every centre is removed by the
// cheapest operation (half-edge collapse onto one of its ring vertices; for degree 6 also the two
// regular retriangulations of the hexagon), cost = sum of |degree - 6| over the ring afterwards.
// Passes stop early when one removes nothing. V may be 0.
LayerDecomposition BuildLayerDecomposition(int32_t vertex_count,
                                           std::span<const Triangle> triangles, int max_layers);

}  // namespace famc
