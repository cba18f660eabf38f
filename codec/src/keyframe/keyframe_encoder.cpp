#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <utility>

#include "bitstream/byte_io.h"
#include "keyframe/draco_bridge.h"
#include "keyframe/keyframe_chunk.h"
#include "keyframe/keyframe_codec.h"
#include "keyframe/mesh_leftovers.h"
#include "keyframe/order_context_coding.h"
#include "keyframe/order_side_info.h"

namespace famc {
namespace {

// True when edgebreaker is worth trying: no repeated index inside a triangle (Draco drops such
// triangles) and every vertex used (Draco drops isolated points). Non-manifold edges and flipped
// orientations are allowed: Draco splits the vertices there, and the vertex map sends each split
// point back to its input vertex. The encoder still verifies the round trip.
bool IsEdgebreakerFriendly(int32_t vertex_count, std::span<const Triangle> triangles) {
  if (triangles.empty()) return false;
  std::vector<uint8_t> used(vertex_count, 0);
  for (const Triangle& t : triangles) {
    if (IsDegenerate(t)) return false;
    for (int32_t i : t) used[i] = 1;
  }
  return std::all_of(used.begin(), used.end(), [](uint8_t u) { return u != 0; });
}

// The edgebreaker decode with `tags` = the input vertex of each point; an error means "not exact
// here, use sequential".
StatusOr<DracoArrays> TaggedEdgebreakerDecode(int32_t vertex_count,
                                              std::span<const Triangle> triangles,
                                              std::span<const float> positions,
                                              const KeyFrameOptions& options,
                                              std::vector<uint8_t>* draco) {
  // The tagged stream tells which input vertex each decoded point is; the untagged stream (the
  // one we send) must decode to the same connectivity and positions, which we check.
  FAMC_ASSIGN_OR_RETURN(const std::vector<uint8_t> tagged_bytes,
                        EncodeDracoMesh(vertex_count, triangles, positions, /*with_tags=*/true,
                                        DracoMethod::kEdgebreaker, options));
  FAMC_ASSIGN_OR_RETURN(DracoArrays tagged, DecodeDracoMesh(tagged_bytes, -1, triangles.size()));
  if (tagged.tags.size() != static_cast<size_t>(tagged.point_count)) {
    return InternalError("key frame: edgebreaker lost the vertex tags");
  }
  FAMC_ASSIGN_OR_RETURN(*draco,
                        EncodeDracoMesh(vertex_count, triangles, positions,
                                        /*with_tags=*/false, DracoMethod::kEdgebreaker, options));
  FAMC_ASSIGN_OR_RETURN(DracoArrays plain, DecodeDracoMesh(*draco, -1, triangles.size()));
  // Draco numbers decoded points differently when extra attributes exist (by first corner
  // instead of by vertex), so relate the two decodes corner by corner and require consistency.
  if (plain.triangles.size() != tagged.triangles.size()) {
    return InternalError("key frame: edgebreaker decodes differ in triangle count");
  }
  std::vector<int32_t> original_of_plain(plain.point_count, -1);
  for (size_t j = 0; j < plain.triangles.size(); ++j) {
    for (int k = 0; k < 3; ++k) {
      const int32_t p = plain.triangles[j][k], q = tagged.triangles[j][k];
      const int32_t o = tagged.tags[q];
      if (o < 0 || o >= vertex_count || (original_of_plain[p] >= 0 && original_of_plain[p] != o) ||
          std::memcmp(&plain.positions[p * 3], &tagged.positions[q * 3], sizeof(float) * 3) != 0) {
        return InternalError("key frame: edgebreaker decodes with and without tags disagree");
      }
      original_of_plain[p] = o;
    }
  }
  plain.tags = std::move(original_of_plain);
  return plain;
}

// One edgebreaker chunk with the side information `extra`, kept only when the decoder
// reproduces `expected` (the input triangles, or in the codec's triangle order the relabelled
// Draco triangles) exactly.
StatusOr<std::vector<uint8_t>> EdgebreakerChunk(KeyFrameVariant variant, int32_t vertex_count,
                                                std::span<const Triangle> expected,
                                                std::span<const uint8_t> draco,
                                                std::span<const uint8_t> extra) {
  ByteWriter writer;
  PutKeyFrameChunkHeader(writer, variant, vertex_count, expected.size());
  PutCheckedBlock(writer, draco);
  PutCheckedBlock(writer, extra);
  std::vector<uint8_t> chunk = writer.Take();
  FAMC_ASSIGN_OR_RETURN(DecodedKeyFrame check, DecodeKeyFrame(chunk));
  if (!std::equal(check.triangles.begin(), check.triangles.end(), expected.begin(),
                  expected.end())) {
    return InternalError("key frame: edgebreaker round trip is not exact");
  }
  return chunk;
}

// The smaller exact edgebreaker chunk: the context-coded order (kEdgebreakerContext) when it
// applies, else or when larger the symbol-coded one (kEdgebreaker).
StatusOr<std::vector<uint8_t>> EncodeEdgebreakerChunk(int32_t vertex_count,
                                                      std::span<const Triangle> triangles,
                                                      std::span<const float> positions,
                                                      const KeyFrameOptions& options,
                                                      KeyFrameSizes* sizes) {
  std::vector<uint8_t> draco;
  FAMC_ASSIGN_OR_RETURN(
      const DracoArrays plain,
      TaggedEdgebreakerDecode(vertex_count, triangles, positions, options, &draco));
  std::vector<uint8_t> best;
  auto keep_if_smaller = [&](StatusOr<std::vector<uint8_t>> chunk, int64_t extra_bytes,
                             int64_t vertex_bytes, int64_t triangle_bytes) {
    if (!chunk.ok() || (!best.empty() && chunk->size() >= best.size())) return;
    best = std::move(chunk).value();
    sizes->permutation_bytes = extra_bytes;
    sizes->order_vertex_bytes = vertex_bytes;
    sizes->order_triangle_bytes = triangle_bytes;
  };
  if (options.keep_triangle_order && options.try_symbol_order) {
    int64_t vertex_bytes = 0;
    auto extra = EncodeOrderSideInfo(plain, vertex_count, triangles, &vertex_bytes);
    if (extra.ok()) {
      const auto extra_bytes = static_cast<int64_t>(extra->size());
      keep_if_smaller(
          EdgebreakerChunk(KeyFrameVariant::kEdgebreaker, vertex_count, triangles, draco, *extra),
          extra_bytes, vertex_bytes, extra_bytes - vertex_bytes);
    }
  }
  if (options.keep_triangle_order && options.try_context_order) {
    ContextOrderSizes parts;
    auto extra = EncodeContextOrder(plain, vertex_count, triangles, &parts);
    auto chunk = extra.ok() ? EdgebreakerChunk(KeyFrameVariant::kEdgebreakerContext, vertex_count,
                                               triangles, draco, *extra)
                            : StatusOr<std::vector<uint8_t>>(extra.status());
    if (chunk.ok()) sizes->context_total_bytes = static_cast<int64_t>(chunk->size());
    if (extra.ok()) {
      keep_if_smaller(std::move(chunk), static_cast<int64_t>(extra->size()), parts.vertex_bytes,
                      parts.triangle_bytes);
    }
  }
  if (options.try_vertex_order) {
    // Variant 4: the version-2 vertex coder, with the triangle stream only when it is kept.
    ContextOrderSizes parts;
    auto extra =
        EncodeVertexOrder(plain, vertex_count, triangles, options.keep_triangle_order, &parts);
    std::vector<Triangle> relabelled;
    if (!options.keep_triangle_order) relabelled = Relabelled(plain.triangles, plain.tags);
    const std::span<const Triangle> expected =
        options.keep_triangle_order ? triangles : std::span<const Triangle>(relabelled);
    if (extra.ok()) {
      keep_if_smaller(EdgebreakerChunk(KeyFrameVariant::kEdgebreakerVertexOrder, vertex_count,
                                       expected, draco, *extra),
                      static_cast<int64_t>(extra->size()), parts.vertex_bytes,
                      parts.triangle_bytes);
    }
  }
  if (best.empty()) return InternalError("key frame: no exact edgebreaker variant");
  sizes->draco_bytes = static_cast<int64_t>(draco.size());
  return best;
}

// kEdgebreakerCleaned: a mesh with unused vertices or degenerate triangles, its clean part
// coded as variant 4 and the rest in the leftovers block (mesh_leftovers.h). An error means
// "use sequential".
StatusOr<std::vector<uint8_t>> EncodeCleanedChunk(int32_t vertex_count,
                                                  std::span<const Triangle> triangles,
                                                  std::span<const float> positions,
                                                  const KeyFrameOptions& options,
                                                  KeyFrameSizes* sizes) {
  CleanMesh clean;
  MeshLeftovers leftovers;
  SplitLeftovers(vertex_count, triangles, positions, &clean, &leftovers);
  if (!IsEdgebreakerFriendly(clean.vertex_count, clean.triangles))
    return UnsupportedError("key frame: no clean triangles");
  if (!options.keep_triangle_order) {  // the degenerate triangles after the clean ones
    for (size_t k = 0; k < leftovers.degenerate_at.size(); ++k)
      leftovers.degenerate_at[k] = static_cast<int64_t>(clean.triangles.size() + k);
  }
  std::vector<uint8_t> draco;
  FAMC_ASSIGN_OR_RETURN(const DracoArrays plain,
                        TaggedEdgebreakerDecode(clean.vertex_count, clean.triangles,
                                                clean.positions, options, &draco));
  ContextOrderSizes parts;
  FAMC_ASSIGN_OR_RETURN(const std::vector<uint8_t> order,
                        EncodeVertexOrder(plain, clean.vertex_count, clean.triangles,
                                          options.keep_triangle_order, &parts));
  ByteWriter writer;
  PutKeyFrameChunkHeader(writer, KeyFrameVariant::kEdgebreakerCleaned, vertex_count,
                         triangles.size());
  PutCheckedBlock(writer, draco);
  PutCheckedBlock(writer, EncodeLeftovers(leftovers));
  PutCheckedBlock(writer, order);
  sizes->draco_bytes = static_cast<int64_t>(draco.size());
  sizes->permutation_bytes = static_cast<int64_t>(order.size());
  sizes->order_vertex_bytes = parts.vertex_bytes;
  sizes->order_triangle_bytes = parts.triangle_bytes;
  return writer.Take();  // ChooseVariant checks the round trip
}

// kCodecOrder: the edgebreaker stream alone, when edgebreaker splits no vertex; an error means
// "keep the order instead".
StatusOr<KeyFrameEncoding> EncodeCodecOrder(int32_t vertex_count,
                                            std::span<const Triangle> triangles,
                                            std::span<const float> positions,
                                            const KeyFrameOptions& options) {
  std::vector<uint8_t> draco;
  FAMC_ASSIGN_OR_RETURN(DracoArrays plain, TaggedEdgebreakerDecode(vertex_count, triangles,
                                                                   positions, options, &draco));
  if (plain.point_count != vertex_count)
    return UnsupportedError("key frame: edgebreaker split vertices");
  FAMC_RETURN_IF_ERROR(
      MatchInputTriangles(Relabelled(plain.triangles, plain.tags), triangles).status());
  KeyFrameEncoding result;
  ByteWriter writer;
  PutKeyFrameChunkHeader(writer, KeyFrameVariant::kCodecOrder, vertex_count, triangles.size());
  PutCheckedBlock(writer, draco);
  result.bytes = writer.Take();
  FAMC_ASSIGN_OR_RETURN(DecodedKeyFrame decoded, DecodeKeyFrame(result.bytes));
  if (!decoded.codec_order || decoded.triangles != plain.triangles)
    return InternalError("key frame: the codec-order round trip differs");
  result.variant = KeyFrameVariant::kCodecOrder;
  result.sizes.draco_bytes = static_cast<int64_t>(draco.size());
  result.sizes.total_bytes = static_cast<int64_t>(result.bytes.size());
  result.sizes.edgebreaker_total_bytes = result.sizes.total_bytes;
  result.decoded_positions = std::move(decoded.positions);
  result.input_of_coded = std::move(plain.tags);
  result.coded_triangles = std::move(plain.triangles);
  return result;
}

Status CheckEncoderInput(int32_t vertex_count, std::span<const Triangle> triangles,
                         std::span<const float> positions, const KeyFrameOptions& options) {
  if (vertex_count < 0) return InvalidArgumentError("key frame: negative vertex count");
  if (positions.size() != static_cast<size_t>(vertex_count) * 3) {
    return InvalidArgumentError("key frame: positions has " + std::to_string(positions.size()) +
                                " floats, expected vertex_count * 3 = " +
                                std::to_string(static_cast<int64_t>(vertex_count) * 3));
  }
  if (options.position_bits < 1 || options.position_bits > kMaxKeyFramePositionBits) {
    return InvalidArgumentError("key frame: position_bits must be in 1..24, got " +
                                std::to_string(options.position_bits));
  }
  if (options.compression_level < 0 || options.compression_level > 10) {
    return InvalidArgumentError("key frame: compression_level must be in 0..10, got " +
                                std::to_string(options.compression_level));
  }
  for (size_t i = 0; i < positions.size(); ++i) {
    if (!std::isfinite(positions[i])) {
      return InvalidArgumentError("key frame: vertex " + std::to_string(i / 3) +
                                  " has a non-finite coordinate");
    }
  }
  for (size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      if (triangles[t][k] < 0 || triangles[t][k] >= vertex_count) {
        return InvalidArgumentError("key frame: triangle " + std::to_string(t) + " has index " +
                                    std::to_string(triangles[t][k]) + " outside [0, " +
                                    std::to_string(vertex_count) + ")");
      }
    }
  }
  return Status::Ok();
}

// `bytes` (a chunk whose first byte is its variant) becomes the result, with its parts.
void AdoptChunk(KeyFrameEncoding& result, std::vector<uint8_t> bytes, const KeyFrameSizes& sizes) {
  result.bytes = std::move(bytes);
  result.variant = static_cast<KeyFrameVariant>(result.bytes[0]);
  result.sizes.draco_bytes = sizes.draco_bytes;
  result.sizes.permutation_bytes = sizes.permutation_bytes;
  result.sizes.order_vertex_bytes = sizes.order_vertex_bytes;
  result.sizes.order_triangle_bytes = sizes.order_triangle_bytes;
}

// The smaller of the exact variants (sequential always, edgebreaker when it applies and
// reproduces the input), checked by a full decode.
StatusOr<KeyFrameEncoding> ChooseVariant(int32_t vertex_count, std::span<const Triangle> triangles,
                                         std::span<const float> positions,
                                         const KeyFrameOptions& options) {
  KeyFrameEncoding result;
  ByteWriter sequential;
  PutKeyFrameChunkHeader(sequential, KeyFrameVariant::kSequential, vertex_count, triangles.size());
  int64_t sequential_draco = 0;
  if (vertex_count > 0) {
    FAMC_ASSIGN_OR_RETURN(const std::vector<uint8_t> draco,
                          EncodeDracoMesh(vertex_count, triangles, positions, /*with_tags=*/false,
                                          DracoMethod::kSequential, options));
    sequential_draco = static_cast<int64_t>(draco.size());
    PutCheckedBlock(sequential, draco);
  }
  result.sizes.sequential_total_bytes = static_cast<int64_t>(sequential.size());
  result.bytes = sequential.Take();
  result.sizes.draco_bytes = sequential_draco;

  const bool friendly = IsEdgebreakerFriendly(vertex_count, triangles);
  if (options.try_edgebreaker && options.try_vertex_order && !triangles.empty() && !friendly) {
    KeyFrameSizes sizes;
    auto cleaned = EncodeCleanedChunk(vertex_count, triangles, positions, options, &sizes);
    if (cleaned.ok() && cleaned->size() < result.bytes.size()) {
      result.sizes.edgebreaker_total_bytes = static_cast<int64_t>(cleaned->size());
      AdoptChunk(result, std::move(cleaned).value(), sizes);
    }
  }
  if (options.try_edgebreaker && friendly) {
    // Draco's position prediction at level 10 (constrained multi-parallelogram) is usually the
    // smaller, but not always (regular meshes): level 7's parallelogram is tried too.
    std::vector<int> levels = {options.compression_level};
    if (options.try_level_7 && options.compression_level != 7) levels.push_back(7);
    for (const int level : levels) {
      KeyFrameOptions at_level = options;
      at_level.compression_level = level;
      KeyFrameSizes sizes;
      auto edgebreaker =
          EncodeEdgebreakerChunk(vertex_count, triangles, positions, at_level, &sizes);
      if (!edgebreaker.ok()) continue;
      if (result.sizes.edgebreaker_total_bytes == 0 ||
          static_cast<int64_t>(edgebreaker->size()) < result.sizes.edgebreaker_total_bytes) {
        result.sizes.edgebreaker_total_bytes = static_cast<int64_t>(edgebreaker->size());
        result.sizes.context_total_bytes = sizes.context_total_bytes;
      }
      if (edgebreaker->size() < result.bytes.size())
        AdoptChunk(result, std::move(edgebreaker).value(), sizes);
    }
  }
  result.sizes.total_bytes = static_cast<int64_t>(result.bytes.size());

  // Closed loop: report exactly what the decoder will produce, and check exactness.
  FAMC_ASSIGN_OR_RETURN(DecodedKeyFrame decoded, DecodeKeyFrame(result.bytes));
  const bool same_list = std::equal(decoded.triangles.begin(), decoded.triangles.end(),
                                    triangles.begin(), triangles.end());
  if (decoded.vertex_count != vertex_count ||
      (!same_list &&
       (options.keep_triangle_order || !MatchInputTriangles(decoded.triangles, triangles).ok()))) {
    return InternalError("key frame: the round trip does not reproduce the triangles");
  }
  if (!same_list) result.coded_triangles = std::move(decoded.triangles);
  result.decoded_positions = std::move(decoded.positions);
  return result;
}

}  // namespace

StatusOr<KeyFrameEncoding> EncodeKeyFrame(int32_t vertex_count, std::span<const Triangle> triangles,
                                          std::span<const float> positions,
                                          const KeyFrameOptions& options) {
  try {
    FAMC_RETURN_IF_ERROR(CheckEncoderInput(vertex_count, triangles, positions, options));
    if (options.codec_order && IsEdgebreakerFriendly(vertex_count, triangles)) {
      auto codec = EncodeCodecOrder(vertex_count, triangles, positions, options);
      if (codec.ok()) return codec;  // else keep the order
    }
    return ChooseVariant(vertex_count, triangles, positions, options);
  } catch (const std::bad_alloc&) {
    return ResourceExhaustedError("key frame: out of memory while encoding");
  } catch (const std::exception& e) {
    return InternalError(std::string("key frame: encoder exception: ") + e.what());
  }
}

}  // namespace famc
