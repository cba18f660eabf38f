// keyframe_codec.h: the key-frame chunk (connectivity + frame-0 positions), coded with Draco.
//
// The decoder gives back the input's vertex order and the triangle list exactly (same triangle
// order, same corner order); only the positions are quantised. The exact variants are tried and
// the smallest one is kept (a tag byte in the chunk says which):
//   - kSequential: Draco's sequential mesh coding, which keeps vertex and triangle order itself;
//   - kEdgebreaker: Draco's edgebreaker (smaller connectivity, but it renumbers vertices, splits
//     non-manifold ones and reorders triangles), followed by the map from decoded points to input
//     vertices and the input triangle order (first corner + index among incident triangles),
//     entropy coded with Draco's symbol coder;
//   - kEdgebreakerContext: the same Draco stream, with the order predicted from the decoded
//     mesh (neighbours' input indices, triangles adjacent to the previous ones) and coded with
//     the project's CABAC (order_context_coding.h). Needs edgebreaker to split no vertex.
//   - kEdgebreakerVertexOrder: the same Draco stream with the vertex order coded by version 2 of
//     that coder (order_context_coding.h), and the triangle order only with
//     KeyFrameOptions::keep_triangle_order; without it the decoder returns Draco's triangle
//     list over input vertices (the same triangles, orientation kept, in another order and
//     rotation), which the encoder reports (coded_triangles).
//   - kEdgebreakerCleaned: a mesh with vertices no triangle uses or triangles that repeat an
//     index (where edgebreaker does not apply): its clean part as kEdgebreakerVertexOrder over
//     the used vertices, and the rest (mesh_leftovers.h) restored around it.
// With KeyFrameOptions::codec_order the order is not kept (as Draco does):
//   - kCodecOrder: the edgebreaker stream alone; the decoder returns Draco's vertex order and
//     triangle list, and the encoder reports the map to the input (input_of_coded). Needs
//     edgebreaker to apply and to split no vertex; otherwise the encoder keeps the order as above.
// Edgebreaker is tried directly when there are triangles, none repeats an index and every vertex
// is used (else through kEdgebreakerCleaned), and it is only kept when a full decode reproduces
// the input exactly. A mesh without
// triangles uses kSequential with a Draco point cloud (sequential order); an empty mesh has no
// Draco block.
//
// Chunk layout (all integers little-endian varints unless noted):
//   u8 variant, varint V, varint T, varint draco_size, u32 crc32(draco bytes), draco bytes,
//   [kEdgebreaker only: varint extra_size, u32 crc32(extra bytes), extra bytes: varint
//    point_count (Draco's points, >= V), then the vertex-map, first-corner and triangle-order
//    symbol streams; kEdgebreakerContext: varint order_size, u32 crc32, the order block of
//    order_context_coding.h; kEdgebreakerVertexOrder: the same with the block of
//    EncodeVertexOrder; kEdgebreakerCleaned: the leftovers block (mesh_leftovers.h) and then
//    EncodeVertexOrder's block over the clean mesh, both checked blocks; kCodecOrder: nothing]. A
//    chunk of an empty mesh (V = 0) has no Draco block.
//
// Files: keyframe_encoder.cpp (input checks, the variant choice) and keyframe_decoder.cpp,
// keyframe_chunk.h (the chunk's framing, byte_io varints), draco_bridge.h (arrays to and from
// Draco), order_side_info.h (kEdgebreaker's vertex map and triangle order),
// order_context_coding.h (kEdgebreakerContext's).
//
// Thread safety: all functions are reentrant (no shared state).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "famc/animation.h"
#include "famc/limits.h"
#include "famc/status.h"

namespace famc {

// Upper limit of KeyFrameOptions::position_bits. Float coordinates carry 24 significant bits, so
// more buys nothing; and Debian's Draco 1.5.5 takes about 2 s at 24 bits and over 2 minutes at
// 30 bits even on a 200-vertex mesh (its entropy coder's tables grow with the value range).
inline constexpr int kMaxKeyFramePositionBits = 24;

struct KeyFrameOptions {
  // Draco position quantisation bits, 1..kMaxKeyFramePositionBits (24). Draco quantises each axis
  // on a uniform grid of 2^bits - 1 steps spanning L, the largest side of frame 0's bounding box,
  // so the decoded error per coordinate is at most 0.5 * L / (2^bits - 1) (plus float rounding).
  int position_bits = 14;
  // Draco speed trade-off, 0..10: Draco's encoder and decoder speed = 10 - compression_level.
  int compression_level = 10;
  // The edgebreaker variants also try level 7 and keep the smaller chunk (kCodecOrder always
  // uses compression_level: its order must be reproducible from the input alone).
  bool try_level_7 = true;
  // When false only kSequential is used (for measurements and tests).
  bool try_edgebreaker = true;
  // Which edgebreaker side informations are tried (for measurements and tests).
  bool try_symbol_order = true;
  bool try_context_order = true;
  bool try_vertex_order = true;
  // Keep the input's triangle order and corner rotation (else only the triangle set and each
  // triangle's orientation: kEdgebreakerVertexOrder or kSequential).
  bool keep_triangle_order = true;
  // Let the codec choose the vertex and triangle order (kCodecOrder) where it can.
  bool codec_order = false;
};

// Which Draco method a key-frame chunk uses (the chunk's first byte).
enum class KeyFrameVariant : uint8_t {
  kSequential = 0,
  kEdgebreaker = 1,
  kEdgebreakerContext = 2,
  kCodecOrder = 3,
  kEdgebreakerVertexOrder = 4,
  kEdgebreakerCleaned = 5,
};
inline constexpr KeyFrameVariant kLastKeyFrameVariant = KeyFrameVariant::kEdgebreakerCleaned;

// Byte counts of one encoding, for read-outs and measurements.
struct KeyFrameSizes {
  int64_t draco_bytes = 0;           // the Draco stream
  int64_t permutation_bytes = 0;     // vertex + triangle permutations and rotations (edgebreaker)
  int64_t order_vertex_bytes = 0;    // the vertex-order part of the above
  int64_t order_triangle_bytes = 0;  // the triangle-order (and corner) part
  int64_t total_bytes = 0;           // the whole chunk payload, headers and CRCs included
  // Sizes of each variant that was tried (0 when not tried or not exact).
  int64_t sequential_total_bytes = 0;
  int64_t edgebreaker_total_bytes = 0;  // the smaller edgebreaker chunk
  int64_t context_total_bytes = 0;      // the kEdgebreakerContext chunk
};

struct KeyFrameEncoding {
  std::vector<uint8_t> bytes;            // the key-frame chunk payload
  std::vector<float> decoded_positions;  // V*3: bit for bit what DecodeKeyFrame returns
  KeyFrameVariant variant = KeyFrameVariant::kSequential;
  KeyFrameSizes sizes;
  // kCodecOrder only (else empty): the input vertex of each decoded vertex (a permutation of
  // 0..V-1) and the decoded triangle list, over decoded vertices. When only the triangle order
  // is the codec's (input_of_coded empty): the decoded triangle list, over input vertices.
  std::vector<int32_t> input_of_coded;
  std::vector<Triangle> coded_triangles;
};

// Encodes frame 0. `positions` holds vertex_count * 3 finite floats; every triangle index lies
// in [0, vertex_count). Errors: kInvalidArgument for bad sizes, indices, options or non-finite
// coordinates; kInternal when Draco fails or a round trip is not exact (never expected).
StatusOr<KeyFrameEncoding> EncodeKeyFrame(int32_t vertex_count, std::span<const Triangle> triangles,
                                          std::span<const float> positions,
                                          const KeyFrameOptions& options);

struct DecodedKeyFrame {
  int32_t vertex_count = 0;
  // Exactly the encoder's input triangles, and positions (vertex_count * 3) in the input's
  // vertex order; for kCodecOrder, both in the codec's order instead (codec_order true); for
  // kEdgebreakerVertexOrder without the triangle order, the input's triangles in Draco's order.
  std::vector<Triangle> triangles;
  std::vector<float> positions;
  bool codec_order = false;
};

// The vertex and triangle counts a key-frame chunk declares (its first bytes), read without
// decoding anything: lets a caller cross-check them before Draco parses the chunk.
struct KeyFrameCounts {
  uint64_t vertex_count = 0;
  uint64_t triangle_count = 0;
};
StatusOr<KeyFrameCounts> PeekKeyFrameCounts(std::span<const uint8_t> bytes);

// The parts of a chunk in bytes, read from its framing without decoding (for read-outs).
// kCorruptData when the framing is broken, kUnsupported for an unknown variant.
struct KeyFrameParts {
  KeyFrameVariant variant = KeyFrameVariant::kSequential;
  int64_t draco_bytes = 0;            // connectivity + positions (Draco)
  int64_t order_bytes = 0;            // order side information, framing included
  int64_t order_vertex_bytes = 0;     // kEdgebreakerContext, -VertexOrder: the vertex stream
  int64_t order_triangle_bytes = 0;   // the same: the triangle-order stream (0 when not kept)
  int64_t leftover_bytes = 0;         // kEdgebreakerCleaned: unused vertices, degenerate triangles
  int64_t framing_bytes = 0;          // variant, counts, sizes and CRCs
  bool codec_triangle_order = false;  // kCodecOrder, or kEdgebreakerVertexOrder without it
};
StatusOr<KeyFrameParts> PeekKeyFrameParts(std::span<const uint8_t> bytes);

// Decodes a chunk written by EncodeKeyFrame. Safe on untrusted bytes: truncated, corrupted or
// random input gives kCorruptData (or kResourceExhausted when a count exceeds `limits`, or
// kUnsupported for an unknown variant), never a crash, hang or oversized allocation.
// Uses limits.max_vertices and max_triangles.
StatusOr<DecodedKeyFrame> DecodeKeyFrame(std::span<const uint8_t> bytes, const Limits& limits = {});

}  // namespace famc
