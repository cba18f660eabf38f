// draco_bridge.h: our vertex and triangle arrays to and from Draco streams, and Draco's symbol
// coder (internal header; the only place of the key-frame codec that includes Draco).
//
// Encoding builds a draco::Mesh in our vertex order (point i = vertex i, identity attribute
// mapping, no deduplication); decoding returns Draco's point order, which the edgebreaker method
// changes (keyframe/order_side_info.h maps it back). Errors: kInternal when Draco fails to
// encode (never expected), kCorruptData for a stream Draco cannot decode or one that disagrees
// with the expected counts. Reentrant.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "famc/animation.h"
#include "famc/status.h"
#include "keyframe/keyframe_codec.h"

namespace famc {

enum class DracoMethod { kSequential, kEdgebreaker };

// `positions`: vertex_count * 3 floats. `with_tags` adds a lossless int32 GENERIC attribute,
// tag[i] = i, that tells the decoder which input vertex each decoded point is. A mesh without
// triangles is sent as a point cloud in sequential order (Draco cannot decode a mesh without
// faces, and its k-d tree method would reorder the points); `method` applies to meshes only.
StatusOr<std::vector<uint8_t>> EncodeDracoMesh(int32_t vertex_count,
                                               std::span<const Triangle> triangles,
                                               std::span<const float> positions, bool with_tags,
                                               DracoMethod method, const KeyFrameOptions& options);

// A decoded Draco stream as plain arrays, in Draco's point order.
struct DracoArrays {
  int64_t point_count = 0;
  std::vector<Triangle> triangles;  // point indices, each < point_count
  std::vector<float> positions;     // point_count * 3
  std::vector<int32_t> tags;        // point_count, or empty without the GENERIC tag attribute
};

// Decodes a stream of EncodeDracoMesh; `expected_triangles` == 0 reads a point cloud.
// `expected_points` < 0 accepts any point count.
StatusOr<DracoArrays> DecodeDracoMesh(std::span<const uint8_t> bytes, int64_t expected_points,
                                      int64_t expected_triangles);

// Appends `symbols` coded with Draco's symbol coder (nothing for an empty list). False when
// Draco fails.
bool AppendDracoSymbols(std::span<const uint32_t> symbols, std::vector<uint8_t>& out);

// One of several consecutive symbol streams to decode.
struct DracoSymbolStream {
  const char* name;                // for the error message
  size_t count;                    // symbols in the stream (0: the stream was not written)
  std::vector<uint32_t>* symbols;  // receives them
};
// Decodes consecutive streams written by AppendDracoSymbols, in order.
Status ReadDracoSymbolStreams(std::span<const uint8_t> bytes,
                              std::span<const DracoSymbolStream> streams);

}  // namespace famc
