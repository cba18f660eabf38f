// order_side_info.h: the edgebreaker variant's side information (internal header): which input
// vertex each decoded Draco point is, and the input's triangle order and rotation.
//
// Vertices: for each decoded point d (in Draco's order), its original index o(d), predicted from
// the original index of its latest already-visited neighbour (the largest decoded neighbour
// index < d, else d - 1): edgebreaker visits neighbours in sequence and input orders are mostly
// spatially coherent, so the zigzag residual o(d) - pred - 1 is small. Triangles: for each input
// triangle in order, its first corner a as a zigzag delta from the previous triangle's first
// corner (input files list triangles roughly by vertex index), then which of the not yet used
// decoded triangles around a it is (a small index: the valence bounds it). The first corner also
// fixes the rotation, since Draco keeps orientation.
//
// Block layout: varint point_count (Draco's points: edgebreaker splits non-manifold vertices, so
// V <= point_count <= 3 T), then the vertex-map, first-corner and triangle-order streams, coded
// with Draco's symbol coder. Reentrant.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "famc/animation.h"
#include "famc/status.h"
#include "keyframe/draco_bridge.h"
#include "keyframe/keyframe_codec.h"

namespace famc {

// Encoder. `decoded`: the edgebreaker stream as the decoder will see it, with `tags` = the input
// vertex of each decoded point. kInternal when the decoded mesh is not a relabelling of `input`
// (the caller then keeps the sequential variant).
// `vertex_bytes`, when not null, receives the bytes of the point count and the vertex-map stream
// (the rest is the triangle order).
StatusOr<std::vector<uint8_t>> EncodeOrderSideInfo(const DracoArrays& decoded, int32_t vertex_count,
                                                   std::span<const Triangle> input,
                                                   int64_t* vertex_bytes = nullptr);

// Decoder, first step: the point count (checked against the chunk's counts and `max_points`)
// and the symbol streams after it, which point into `block`.
struct OrderSideInfo {
  int64_t point_count = 0;
  std::span<const uint8_t> symbols;
};
StatusOr<OrderSideInfo> ParseOrderSideInfo(std::span<const uint8_t> block, int64_t vertex_count,
                                           int64_t triangle_count, int64_t max_points);

// Decoder, second step: maps the untagged edgebreaker decode back to the input's vertex order
// and triangle list in `out` (out.vertex_count set by the caller). Every decoded value is
// validated (kCorruptData).
Status ApplyOrderSideInfo(const OrderSideInfo& info, const DracoArrays& decoded,
                          DecodedKeyFrame& out);

// Helpers shared with order_context_coding.cpp.

// Triangles around each vertex (CSR: ids of triangles[j] touching v are
// list[offset[v]..offset[v+1]), ascending j). False when some vertex has more than
// `max_per_vertex`.
struct IncidentTriangles {
  std::vector<int64_t> offset;
  std::vector<int32_t> list;
};
bool BuildIncidentTriangles(int64_t vertex_count, std::span<const Triangle> triangles,
                            IncidentTriangles* out, int64_t max_per_vertex);

// `t` rotated so that it starts with vertex a (precondition: a is a corner of t).
Triangle StartingAt(const Triangle& t, int32_t a);

// `triangles` with every point replaced by its input vertex `orig[point]`.
std::vector<Triangle> Relabelled(std::span<const Triangle> triangles,
                                 std::span<const int32_t> orig);

// Encoder: the decoded triangle of each input triangle, matched through the canonical forms
// (equal forms are handed out in input order). `mapped`: the decoded triangles relabelled.
// kInternal when the triangle sets differ.
StatusOr<std::vector<int32_t>> MatchInputTriangles(std::span<const Triangle> mapped,
                                                   std::span<const Triangle> input);

}  // namespace famc
