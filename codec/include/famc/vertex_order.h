// famc/vertex_order.h: the codec's vertex order (EncoderOptions::vertex_order = kCodec) and
// triangle order (EncoderOptions::triangle_order = kCodec, with the vertex order kept).
//
// In codec order the key frame is Draco's edgebreaker stream with no order side information: the
// decoder returns vertices in the order Draco's decoder produces them and Draco's triangle list.
// The stream says so (the key-frame chunk's variant, StreamInfo::codec_vertex_order), but does
// not carry the map back to the input: the encoder reports it (EncodeResult::input_of_coded),
// and a comparison with the original recomputes it from the original's frame 0, since Draco's
// traversal depends on the connectivity only and is deterministic (AlignToOriginal checks that
// the recomputed connectivity equals the decoded one, so a wrong map is never used silently).
//
// All functions are reentrant; results own their data.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "famc/animation.h"
#include "famc/decoder.h"
#include "famc/status.h"

namespace famc {

// `input` renumbered: vertex d of the result is input vertex input_of_coded[d] (a permutation
// of 0..V-1), with `coded_triangles` (over the new numbers) as its connectivity.
Animation ToCodecOrder(const Animation& input, std::span<const int32_t> input_of_coded,
                       std::span<const Triangle> coded_triangles);
// The inverse: `coded`'s positions back in the input's vertex order, with `input_triangles`.
Animation ToInputOrder(const Animation& coded, std::span<const int32_t> input_of_coded,
                       std::span<const Triangle> input_triangles);
// Per-vertex values and weights (CSR rows) back in the input's vertex order.
std::vector<int32_t> ToInputOrder(std::span<const int32_t> per_coded_vertex,
                                  std::span<const int32_t> input_of_coded);
VertexWeights ToInputOrder(const VertexWeights& weights, std::span<const int32_t> input_of_coded);

// The codec's order of `original` (its frame 0 and connectivity): what `--vertex-order codec`
// decodes to. kUnsupported when the codec would keep the order for this mesh (no triangles, a
// repeated or unused vertex, or edgebreaker splits a vertex).
struct CodecOrder {
  std::vector<int32_t> input_of_coded;
  std::vector<Triangle> triangles;  // over coded vertices
};
StatusOr<CodecOrder> ComputeCodecOrder(const Animation& original);

// True when `a` and `b` hold the same triangles with the same orientations, in any list order
// and rotation (what `--triangle-order codec` changes).
bool SameTriangleSet(std::span<const Triangle> a, std::span<const Triangle> b);

// `decoded` in `original`'s vertex order and with its triangle list: `decoded` itself when
// their connectivity is equal, with `original`'s list when it holds the same triangles in
// another order (`--triangle-order codec`), mapped back when it is `original`'s codec order.
// kInvalidArgument when the vertex counts differ or the connectivity is none of these.
StatusOr<Animation> AlignToOriginal(const Animation& original, const Animation& decoded);

}  // namespace famc
