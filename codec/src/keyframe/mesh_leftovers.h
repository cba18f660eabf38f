// mesh_leftovers.h: what edgebreaker cannot code (internal header): vertices no triangle uses
// and triangles that repeat an index. The key frame codes the rest (the "clean" mesh, its
// vertices renumbered in increasing order) with edgebreaker and the version-2 vertex order
// (variant kEdgebreakerCleaned), and this block restores the input around it, so that meshes
// with stray vertices or collapsed triangles keep a mesh position predictor instead of falling
// back to Draco's sequential coding.
//
// Block layout (varints unless noted): unused count U, U gaps between the sorted unused vertex
// ids (the first from -1, each >= 1), their positions as 3U little-endian float32 (exact);
// degenerate count D, D gaps between their sorted indices in the output triangle list (the
// first from -1), then each triangle's three vertex ids. Reentrant.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "famc/animation.h"
#include "famc/status.h"
#include "keyframe/keyframe_codec.h"

namespace famc {

// A triangle that repeats a vertex (Draco's edgebreaker drops it).
inline bool IsDegenerate(const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }

struct CleanMesh {
  int32_t vertex_count = 0;             // vertices used by a non-degenerate triangle
  std::vector<Triangle> triangles;      // the non-degenerate triangles, over clean ids, input order
  std::vector<float> positions;         // vertex_count * 3
  std::vector<int32_t> input_of_clean;  // the input vertex of each clean vertex (increasing)
};

struct MeshLeftovers {
  std::vector<int32_t> unused;          // sorted input ids of vertices no clean triangle uses
  std::vector<float> unused_positions;  // unused.size() * 3
  std::vector<int64_t> degenerate_at;   // sorted indices in the output triangle list
  std::vector<Triangle> degenerate;     // over input ids
};

// Splits the input; the leftovers' degenerate triangles sit at their input indices.
void SplitLeftovers(int32_t vertex_count, std::span<const Triangle> triangles,
                    std::span<const float> positions, CleanMesh* clean, MeshLeftovers* leftovers);

std::vector<uint8_t> EncodeLeftovers(const MeshLeftovers& leftovers);

// Reads a block for a chunk of `vertex_count` vertices and `triangle_count` triangles;
// kCorruptData for any inconsistent count, id, gap or non-finite position.
StatusOr<MeshLeftovers> DecodeLeftovers(std::span<const uint8_t> block, int64_t vertex_count,
                                        int64_t triangle_count);

// `decoded` (the clean mesh's decode: clean ids, clean triangles) back to input ids with the
// unused vertices and the degenerate triangles put back, in place.
Status RestoreLeftovers(const MeshLeftovers& leftovers, int32_t vertex_count,
                        DecodedKeyFrame& decoded);

}  // namespace famc
