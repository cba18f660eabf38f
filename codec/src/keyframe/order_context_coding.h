// order_context_coding.h: the side information of the kEdgebreakerContext key-frame variant
// (internal header): the input's vertex order, triangle order and corner rotation relative to
// Draco's edgebreaker decode, coded with the project's CABAC (entropy/cabac.h).
//
// Applies when no vertex lies on more than kMaxContextIncidentTriangles triangles; the encoder
// falls back to kEdgebreaker (order_side_info.h) otherwise. Where edgebreaker split a vertex
// (more points than vertices), each point first says whether it is a copy of a vertex already
// named, and a copy names it by its rank among those.
//
// Vertices, in Draco's point order d: the candidates are orig(n) + 1 and orig(n) - 1 for the
// already visited neighbours n of d (latest first), skipping labels already taken; the coder
// sends the candidate's index, or an escape and then the signed rank, among the labels not yet
// taken, of orig(d) relative to orig(latest neighbour) + 1.
// Triangles, in input order: the candidates are the unused triangles sharing an edge with one of
// the last kRecentTriangles input triangles (latest first). A hit sends the index and the rank
// of its first corner in a predicted corner order (the previous triangle's first corner first,
// then its other corners, then by label); an escape sends the first corner as the index of a
// corner of the recent triangles (latest first) or as a signed rank among the vertices that
// still have unused triangles, relative to the previous first corner, and then the triangle's
// index among the unused triangles around that corner.
//
// Ranks are sent by magnitude class (bit width, context coded) and mantissa (the bit after the
// leading one context coded, the rest in bypass).
//
// Block layout: varint point_count (as in order_side_info.h: V <= point_count <= 3 T), varint
// size of the vertex stream, the vertex stream, the triangle stream (two CABAC streams).
// Reentrant.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "famc/animation.h"
#include "famc/status.h"
#include "keyframe/draco_bridge.h"
#include "keyframe/keyframe_codec.h"

namespace famc {

// Bounds the decoder's candidate scans (each a few hundred steps at most).
inline constexpr int64_t kMaxContextIncidentTriangles = 64;

struct ContextOrderSizes {
  int64_t vertex_bytes = 0;    // the vertex-map stream (and the point count and size varints)
  int64_t triangle_bytes = 0;  // the triangle-order stream
  bool triangle_order = true;  // the block carries the triangle order
};

// Encoder. `decoded`: the edgebreaker decode with `tags` = the input vertex of each point.
// kUnsupported when the variant does not apply (too many incident triangles);
// kInternal when `decoded` is not a relabelling of `input`.
StatusOr<std::vector<uint8_t>> EncodeContextOrder(const DracoArrays& decoded, int32_t vertex_count,
                                                  std::span<const Triangle> input,
                                                  ContextOrderSizes* sizes);

// Decoder: the input's vertex order and triangle list from the untagged decode into `out`
// (out.vertex_count set by the caller). `block`: the order block after its point count (which
// the caller has read with ParseOrderSideInfo and Draco's decode matches). kCorruptData for any
// inconsistent value; the work is bounded by the counts (never by the bytes' values).
Status DecodeContextOrder(std::span<const uint8_t> block, const DracoArrays& decoded,
                          DecodedKeyFrame& out);

// Byte sizes of the two streams of a block, read without decoding (for read-outs).
StatusOr<ContextOrderSizes> PeekContextOrderSizes(std::span<const uint8_t> block);

// The kEdgebreakerVertexOrder variant's block: varint point_count, u8 flags (bit 0: the triangle
// stream follows; bit 1: label parallelograms first; bits 2-3: the escape base; bits 4-7 zero),
// for escape base 3 three little-endian float32 (the label gradient), varint vertex stream size,
// the vertex stream, then the triangle stream as above when bit 0 is set. Without it the decoder
// returns Draco's triangle list, relabelled to input vertices (orientation kept).
// Version 2 of the vertex coder: a hit flag, then the candidates above, optionally preceded by
// the label parallelograms orig(a) + orig(b) - orig(c) of the triangles (d, a, b) whose
// neighbour across (a, b) has a visited c; escapes rank against the latest neighbour + 1 (base
// 0), the first parallelogram (1), the lower median of the visited neighbours' labels (2) or of
// orig(n) + g . (p(d) - p(n)) (3). The encoder tries every choice and keeps the smallest.
StatusOr<std::vector<uint8_t>> EncodeVertexOrder(const DracoArrays& decoded, int32_t vertex_count,
                                                 std::span<const Triangle> input,
                                                 bool keep_triangle_order,
                                                 ContextOrderSizes* sizes);
Status DecodeVertexOrder(std::span<const uint8_t> block, const DracoArrays& decoded,
                         DecodedKeyFrame& out);
StatusOr<ContextOrderSizes> PeekVertexOrderSizes(std::span<const uint8_t> block);

}  // namespace famc
