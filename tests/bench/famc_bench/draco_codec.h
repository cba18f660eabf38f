// draco_codec.h: a whole sequence through Draco, one independent mesh file per frame, and the
// exact map from Draco's decoded points back to the input's vertices.
#pragma once

#include <cstdint>
#include <vector>

#include "famc/animation.h"
#include "famc/status.h"

namespace famc::bench {

// kSequential keeps the vertex order; kEdgebreaker (speed 0, i.e. draco_encoder -cl 10) reorders
// vertices and may split non-manifold ones.
enum class DracoMethod { kSequential, kEdgebreaker };

// Which input vertex each decoded edgebreaker point is, and the decoded triangles (3 point
// indices each) of the stream without ids. Learnt from two encodes of frame 0, one with an extra
// GENERIC attribute holding the input vertex id: the id attribute renumbers Draco's points but
// not the triangles' order, so corner c of one stream is corner c of the other.
struct DracoPointMap {
  std::vector<int32_t> vertex_of_point;
  std::vector<uint32_t> point_triangles;
};

// Learns the edgebreaker point map and checks it: every id in range, one id per point at all its
// corners, every input vertex covered, and the decoded triangles equal (up to rotation) to the
// input's, each once. Errors say what does not map back.
StatusOr<DracoPointMap> LearnDracoPointMap(const Animation& animation);

// Encodes frame 0 without the id attribute at `bits` and checks that Draco decodes the same point
// count and the same triangles (in point indices) as the map was learnt from and every point lies
// at its mapped input vertex, i.e. that the map holds for the measured stream.
Status CheckDracoPointMap(const Animation& animation, const DracoPointMap& map, int bits);

// One .drc per frame (positions quantised to `bits`), points per input vertex, no deduplication.
StatusOr<std::vector<std::vector<uint8_t>>> EncodeDracoFrames(const Animation& animation,
                                                              DracoMethod method, int bits);

// Decodes every frame to float positions in the input's vertex order (`map` only for
// kEdgebreaker; `positions` is resized to V * F * 3).
Status DecodeDracoFrames(const std::vector<std::vector<uint8_t>>& frames, int32_t vertex_count,
                         const DracoPointMap* map, std::vector<float>& positions);

}  // namespace famc::bench
